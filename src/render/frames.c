/* The frame loop: draw and read back on this thread (it owns the GL
 * context), encode and write PNGs on worker threads meanwhile. Each frame's
 * file depends only on its pixels, so the threads do not affect the bytes. */
#include <ctype.h>
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "render/renderer.h"
#include "vbi/clock.h"
#include "vbi/image.h"
#include "vbi/io.h"

#define MAX_WORKERS 16

typedef struct slot {
    unsigned char *pixels;
    long frame; /* -1: free */
} slot;

typedef struct pool {
    pthread_mutex_t lock;
    pthread_cond_t changed;
    slot *slots;
    int n_slots;
    long *queue; /* slot indices ready to encode, FIFO */
    int q_head, q_count;
    bool closing;
    const char *dir;
    vbi_frame_sink sink;
    void *sink_user;
    int width, height;
    vbi_status status; /* first failure */
    char err[VBI_ERRMSG_SIZE];
    double encode_seconds;
} pool;

static vbi_status encode(pool *p, const slot *s, char *err, size_t errsz)
{
    if (p->sink) return p->sink(p->sink_user, s->frame, s->pixels, p->width, p->height, err, errsz);
    char name[64], path[VBI_PATH_SIZE + 64];
    snprintf(name, sizeof name, "frame_%05ld.png", s->frame + 1);
    vbi_status st = vbi_join_path(path, sizeof path, p->dir, name, err, errsz);
    if (!st)
        st = vbi_png_write_rgba(path, s->pixels, p->width, p->height, true, err, errsz);
    return st;
}

static void *worker(void *arg)
{
    pool *p = arg;
    pthread_mutex_lock(&p->lock);
    for (;;) {
        while (p->q_count == 0 && !p->closing) pthread_cond_wait(&p->changed, &p->lock);
        if (p->q_count == 0) break;
        int i = (int)p->queue[p->q_head];
        p->q_head = (p->q_head + 1) % p->n_slots;
        p->q_count--;
        bool failed = p->status != VBI_OK; /* read under the lock: workers write it */
        pthread_mutex_unlock(&p->lock);
        char err[VBI_ERRMSG_SIZE];
        double t0 = vbi_wall_seconds();
        vbi_status st = failed ? VBI_OK : encode(p, &p->slots[i], err, sizeof err);
        double dt = vbi_wall_seconds() - t0;
        pthread_mutex_lock(&p->lock);
        p->encode_seconds += dt;
        if (st && !p->status) {
            p->status = st;
            snprintf(p->err, sizeof p->err, "%s", err);
        }
        p->slots[i].frame = -1;
        pthread_cond_broadcast(&p->changed);
    }
    pthread_mutex_unlock(&p->lock);
    return NULL;
}

static int free_slot(pool *p)
{
    pthread_mutex_lock(&p->lock);
    for (;;) {
        for (int i = 0; i < p->n_slots; i++)
            if (p->slots[i].frame < 0) { pthread_mutex_unlock(&p->lock); return i; }
        pthread_cond_wait(&p->changed, &p->lock);
    }
}

static void submit(pool *p, int i, long frame)
{
    pthread_mutex_lock(&p->lock);
    p->slots[i].frame = frame;
    p->queue[(p->q_head + p->q_count) % p->n_slots] = i;
    p->q_count++;
    pthread_cond_broadcast(&p->changed);
    pthread_mutex_unlock(&p->lock);
}

static int cpu_count(void)
{
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    return n < 1 ? 1 : n > MAX_WORKERS ? MAX_WORKERS : (int)n;
}

/* ---- ffmpeg ---------------------------------------------------------------- */

bool vbi_render_have_ffmpeg(void)
{
    const char *path = getenv("PATH");
    if (!path) return false;
    char dir[4096];
    for (const char *p = path; *p;) {
        size_t n = strcspn(p, ":");
        if (n > 0 && n < sizeof dir - 8) {
            memcpy(dir, p, n);
            memcpy(dir + n, "/ffmpeg", 8);
            if (access(dir, X_OK) == 0) return true;
        }
        p += n;
        if (*p == ':') p++;
    }
    return false;
}

/* ffmpeg writes into a fresh folder of its own (mkdtemp: created here, mode
 * 0700), so no link planted beside the output can take its file; the file
 * is renamed into place when ffmpeg succeeds. */
typedef struct video {
    FILE *pipe;
    char path[VBI_PATH_SIZE], dir[VBI_PATH_SIZE + 32], partial[2 * VBI_PATH_SIZE + 48];
} video;

static void video_discard(video *v)
{
    remove(v->partial);
    rmdir(v->dir);
}

static vbi_status video_open(video *v, const char *path, const vbi_render_settings *rs, char *err,
                             size_t errsz)
{
    memset(v, 0, sizeof *v);
    if (!vbi_render_have_ffmpeg())
        return vbi_fail(err, errsz, VBI_ERR_RENDER,
                        "--video needs the ffmpeg command, which is not installed (apt-get install ffmpeg); "
                        "the PNG frames are written without it");
    if (strchr(path, '\'') || strlen(path) >= sizeof v->path)
        return vbi_fail(err, errsz, VBI_ERR_INPUT, "unusable video path '%s'", path);
    snprintf(v->path, sizeof v->path, "%s", path);
    const char *slash = strrchr(path, '/');
    int dir_len = slash ? (int)(slash - path) : 1;
    snprintf(v->dir, sizeof v->dir, "%.*s/.vbi-video.XXXXXX", dir_len, slash ? path : ".");
    if (!mkdtemp(v->dir))
        return vbi_fail(err, errsz, VBI_ERR_IO, "cannot create a folder beside %s: %s", path,
                        strerror(errno));
    snprintf(v->partial, sizeof v->partial, "%s/%s.partial", v->dir, slash ? slash + 1 : path);
    char cmd[2 * VBI_PATH_SIZE + 512];
    /* raw RGBA comes bottom-up from GL: vflip; yuv420p needs even sizes: pad */
    snprintf(cmd, sizeof cmd,
             "ffmpeg -hide_banner -loglevel error -y -f rawvideo -pix_fmt rgba -s %dx%d -r %.6g -i - "
             "-vf 'vflip,pad=ceil(iw/2)*2:ceil(ih/2)*2' -c:v libx264 -preset veryfast -crf 18 "
             "-pix_fmt yuv420p -movflags +faststart -f mp4 '%s'",
             rs->width, rs->height, rs->fps, v->partial);
    v->pipe = popen(cmd, "w");
    if (!v->pipe) {
        int e = errno;
        video_discard(v);
        return vbi_fail(err, errsz, VBI_ERR_IO, "cannot start ffmpeg: %s", strerror(e));
    }
    return VBI_OK;
}

static vbi_status video_close(video *v, bool commit, char *err, size_t errsz)
{
    if (!v->pipe) return VBI_OK;
    int rc = pclose(v->pipe);
    v->pipe = NULL;
    if (!commit) { video_discard(v); return VBI_OK; }
    if (rc != 0) {
        video_discard(v);
        return vbi_fail(err, errsz, VBI_ERR_IO, "ffmpeg failed writing %s (status %d)", v->path, rc);
    }
    if (rename(v->partial, v->path) != 0) {
        int e = errno;
        video_discard(v);
        return vbi_fail(err, errsz, VBI_ERR_IO, "cannot rename %s: %s", v->partial, strerror(e));
    }
    rmdir(v->dir);
    return VBI_OK;
}

/* ---- stale frames ---------------------------------------------------------- */

/* True for exactly frame_<digits>.png. */
static bool is_frame_name(const char *name)
{
    if (strncmp(name, "frame_", 6) != 0) return false;
    const char *d = name + 6, *q = d;
    while (isdigit((unsigned char)*q)) q++;
    return q > d && strcmp(q, ".png") == 0;
}

/* Removes the regular files named frame_<digits>.png in dir (lstat: links and
 * anything else are left alone), so that no frame of an earlier, longer run
 * survives and a failed run leaves no partial set. */
static vbi_status remove_frames(const char *dir, char *err, size_t errsz)
{
    DIR *d = opendir(dir);
    if (!d) {
        if (errno == ENOENT) return VBI_OK;
        return vbi_fail(err, errsz, VBI_ERR_IO, "cannot read %s: %s", dir, strerror(errno));
    }
    vbi_status st = VBI_OK;
    struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        if (!is_frame_name(e->d_name)) continue;
        char path[VBI_PATH_SIZE + 300];
        int n = snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        if (n < 0 || (size_t)n >= sizeof path) continue;
        struct stat sb;
        if (lstat(path, &sb) != 0 || !S_ISREG(sb.st_mode)) continue;
        if (unlink(path) != 0 && errno != ENOENT && !st)
            st = vbi_fail(err, errsz, VBI_ERR_IO, "cannot remove the old frame %s: %s", path,
                          strerror(errno));
    }
    closedir(d);
    return st;
}

/* ---- the loop -------------------------------------------------------------- */

static vbi_status pool_start(pool *p, const vbi_renderer *r, const vbi_render_output *out,
                             int workers, pthread_t *threads, int *started, char *err, size_t errsz)
{
    memset(p, 0, sizeof *p);
    pthread_mutex_init(&p->lock, NULL);
    pthread_cond_init(&p->changed, NULL);
    p->dir = out->dir;
    p->sink = out->sink;
    p->sink_user = out->sink_user;
    p->width = r->rs.width;
    p->height = r->rs.height;
    p->n_slots = workers + 2;
    p->slots = calloc((size_t)p->n_slots, sizeof *p->slots);
    p->queue = calloc((size_t)p->n_slots, sizeof *p->queue);
    if (!p->slots || !p->queue) return vbi_fail(err, errsz, VBI_ERR_MEMORY, "out of memory");
    size_t bytes = (size_t)r->rs.width * (size_t)r->rs.height * 4;
    for (int i = 0; i < p->n_slots; i++) {
        p->slots[i].frame = -1;
        p->slots[i].pixels = malloc(bytes);
        if (!p->slots[i].pixels) return vbi_fail(err, errsz, VBI_ERR_MEMORY, "out of memory for frames");
    }
    *started = 0;
    for (int i = 0; (out->write_png || out->sink) && i < workers; i++) {
        if (pthread_create(&threads[i], NULL, worker, p) != 0)
            return vbi_fail(err, errsz, VBI_ERR_RENDER, "cannot start an encoding thread");
        ++*started;
    }
    return VBI_OK;
}

static void pool_stop(pool *p, pthread_t *threads, int started)
{
    pthread_mutex_lock(&p->lock);
    p->closing = true;
    pthread_cond_broadcast(&p->changed);
    pthread_mutex_unlock(&p->lock);
    for (int i = 0; i < started; i++) pthread_join(threads[i], NULL);
    for (int i = 0; p->slots && i < p->n_slots; i++) free(p->slots[i].pixels);
    free(p->slots);
    free(p->queue);
    pthread_mutex_destroy(&p->lock);
    pthread_cond_destroy(&p->changed);
}

static vbi_status pool_failure(pool *p, char *err, size_t errsz)
{
    pthread_mutex_lock(&p->lock);
    vbi_status st = p->status;
    if (st) vbi_fail(err, errsz, st, "%s", p->err);
    pthread_mutex_unlock(&p->lock);
    return st;
}

static vbi_status render_all(vbi_renderer *r, const vbi_render_track *tr, const vbi_render_output *out,
                             pool *p, video *vid, vbi_render_stats *stats, char *err, size_t errsz)
{
    long n = vbi_render_track_frames(tr);
    size_t bytes = (size_t)r->rs.width * (size_t)r->rs.height * 4;
    for (long i = 0; i < n; i++) {
        double t0 = vbi_wall_seconds();
        bool encode_it = out->write_png || out->sink;
        int s = encode_it ? free_slot(p) : 0;
        double t1 = vbi_wall_seconds();
        vbi_status st = pool_failure(p, err, errsz);
        if (st) return st;
        double t2 = vbi_wall_seconds();
        st = renderer_draw_prepared(r, tr, vbi_render_track_frame(tr, i), p->slots[s].pixels, err, errsz);
        double t3 = vbi_wall_seconds();
        if (st) return st;
        if (vid->pipe && fwrite(p->slots[s].pixels, 1, bytes, vid->pipe) != bytes)
            return vbi_fail(err, errsz, VBI_ERR_IO, "writing frames to ffmpeg failed");
        double t4 = vbi_wall_seconds();
        if (encode_it) submit(p, s, i);
        stats->wait += t1 - t0;
        stats->draw += t3 - t2;
        stats->video += t4 - t3;
        stats->frames++;
        vbi_progress_tell(&out->progress, "frames", (double)(i + 1), (double)n);
    }
    return VBI_OK;
}

vbi_status vbi_render_frames(vbi_renderer *r, const vbi_render_track *tr,
                             const vbi_render_output *out, vbi_render_stats *stats, char *err,
                             size_t errsz)
{
    vbi_render_stats local;
    if (!stats) stats = &local;
    memset(stats, 0, sizeof *stats);
    double start = vbi_wall_seconds();
    vbi_status st = VBI_OK;
    bool to_dir = out->write_png && !out->sink;
    if (to_dir) st = vbi_make_dirs(out->dir, err, errsz);
    if (!st && to_dir) st = remove_frames(out->dir, err, errsz);
    if (st) return st;
    video vid;
    memset(&vid, 0, sizeof vid);
    if (out->video_path) st = video_open(&vid, out->video_path, &r->rs, err, errsz);
    if (st) return st;
    int workers = out->threads > 0 ? out->threads : cpu_count();
    if (workers > MAX_WORKERS) workers = MAX_WORKERS;
    pool p;
    pthread_t threads[MAX_WORKERS];
    int started = 0;
    st = pool_start(&p, r, out, workers, threads, &started, err, errsz);
    if (!st) renderer_prepare(r, tr);
    if (!st) st = render_all(r, tr, out, &p, &vid, stats, err, errsz);
    pool_stop(&p, threads, started);
    if (!st) st = pool_failure(&p, err, errsz);
    stats->encode = p.encode_seconds;
    char verr[VBI_ERRMSG_SIZE];
    vbi_status vst = video_close(&vid, st == VBI_OK, verr, sizeof verr);
    if (!st && vst) st = vbi_fail(err, errsz, vst, "%s", verr);
    if (st && to_dir) {
        /* the old frames went before this run began: what is left is this run's */
        char rerr[VBI_ERRMSG_SIZE];
        (void)remove_frames(out->dir, rerr, sizeof rerr);
    }
    stats->total = vbi_wall_seconds() - start;
    return st;
}

vbi_status vbi_render_still(vbi_renderer *r, const vbi_render_track *tr, const vbi_frame_state *f,
                            const char *path, char *err, size_t errsz)
{
    size_t bytes = (size_t)r->rs.width * (size_t)r->rs.height * 4;
    unsigned char *px = malloc(bytes);
    if (!px) return vbi_fail(err, errsz, VBI_ERR_MEMORY, "out of memory");
    vbi_status st = vbi_renderer_draw(r, tr, f, px, err, errsz);
    if (!st) st = vbi_png_write_rgba(path, px, r->rs.width, r->rs.height, true, err, errsz);
    free(px);
    return st;
}
