/* vbi sweep CASE -o DIR and vbi sweep-merge DIR... -o OUT: parameter sweeps. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "cli/commands.h"
#include "vbi/clock.h"
#include "vbi/sweep.h"

static const char usage[] =
    "usage: vbi sweep CASE -o DIR [--set section.key=value]... [--threads N] [--shard i/n]\n"
    "                 [--keep-histories] [--max-runs K] [--quiet]\n"
    "  Runs one crossing per point of the [sweep] section of CASE (ranges start:stop:step\n"
    "  and lists a, b, c; their cartesian product) and writes DIR/sweep.csv (one row per\n"
    "  run, in run order) and DIR/summary.json (count, worst DAF, wall time, rate).\n"
    "  A rerun with the same definition resumes where the last one stopped.\n"
    "  --threads N       worker threads (default: every core)\n"
    "  --shard i/n       only runs k with k mod n = i (job arrays; merge with sweep-merge)\n"
    "  --keep-histories  also DIR/histories/run-K.csv for every run\n"
    "  --max-runs K      compute at most K runs, then stop (resumable)\n"
    "  Under mpirun -n R (built with -DVBI_MPI=ON) the ranks share the runs.\n"
    "  Exit status: 0 ok, 1 bad input, 3 file error.\n";

static const char merge_usage[] =
    "usage: vbi sweep-merge DIR... -o OUT\n"
    "  Merges the outputs of every shard of one sweep (vbi sweep --shard i/n) into\n"
    "  OUT/sweep.csv and OUT/summary.json, the same sweep.csv as an unsharded run.\n"
    "  Exit status: 0 ok, 1 shards missing, duplicated or of different sweeps, 3 file error.\n";

typedef struct sweep_args {
    vbi_sweep_options opts;
    bool sharded;
    bool bad; /* an option's value was wrong (already said) */
} sweep_args;

static bool parse_long(const char *text, long lo, long hi, long *v)
{
    char *end;
    errno = 0;
    *v = strtol(text, &end, 10);
    return end != text && *end == '\0' && errno == 0 && *v >= lo && *v <= hi;
}

static bool parse_shard(const char *text, int *index, int *count)
{
    const char *slash = strchr(text, '/');
    char left[32];
    long i, n;
    if (!slash || (size_t)(slash - text) >= sizeof left) return false;
    memcpy(left, text, (size_t)(slash - text));
    left[slash - text] = '\0';
    if (!parse_long(left, 0, 1000000, &i) || !parse_long(slash + 1, 1, 1000000, &n) || i >= n)
        return false;
    *index = (int)i;
    *count = (int)n;
    return true;
}

static int sweep_option(void *user, int argc, char **argv, int i)
{
    sweep_args *a = user;
    const char *arg = argv[i];
    long v;
    if (strcmp(arg, "--keep-histories") == 0) { a->opts.keep_histories = true; return 1; }
    bool takes = strcmp(arg, "--threads") == 0 || strcmp(arg, "--shard") == 0 ||
                 strcmp(arg, "--max-runs") == 0;
    if (!takes) return 0;
    /* a bad value is reported here, once; the option still counts as known */
    if (i + 1 >= argc) { fprintf(stderr, "vbi sweep: %s needs a value\n", arg); a->bad = true; return 1; }
    const char *val = argv[i + 1];
    if (strcmp(arg, "--threads") == 0 && parse_long(val, 1, 256, &v)) a->opts.threads = (int)v;
    else if (strcmp(arg, "--max-runs") == 0 && parse_long(val, 1, VBI_SWEEP_MAX_RUNS, &v))
        a->opts.max_runs = v;
    else if (strcmp(arg, "--shard") == 0 && parse_shard(val, &a->opts.shard_index, &a->opts.shard_count))
        a->sharded = true;
    else {
        fprintf(stderr, "vbi sweep: %s '%s': expected %s\n", arg, val,
                strcmp(arg, "--shard") == 0 ? "i/n with 0 <= i < n"
                : strcmp(arg, "--threads") == 0 ? "an integer 1..256" : "a positive integer");
        a->bad = true;
    }
    return 2;
}

/* ---- the progress bar (a terminal only) -------------------------------- */

typedef struct progress {
    double last;
    bool shown;
} progress;

static void show_progress(void *user, long done, long total, long computed, double elapsed)
{
    progress *p = user;
    double t = vbi_wall_seconds();
    if (done < total && t - p->last < 0.2) return;
    p->last = t;
    p->shown = true;
    double rate = elapsed > 0 ? (double)computed / elapsed : 0.0;
    double eta = rate > 0 ? (double)(total - done) / rate : 0.0;
    int width = 30, filled = total > 0 ? (int)((double)width * (double)done / (double)total) : 0;
    char bar[64];
    for (int i = 0; i < width; i++) bar[i] = i < filled ? '#' : '.';
    bar[width] = '\0';
    fprintf(stderr, "\r  [%s] %ld/%ld runs  %.0f/s  ETA %ld:%02ld ", bar, done, total, rate,
            (long)eta / 60, (long)eta % 60);
    fflush(stderr);
}

/* ---- reporting ------------------------------------------------------------ */

static void print_worst(const vbi_sweep *s, const vbi_sweep_stats *st)
{
    if (st->worst_run < 0) { printf("  no run succeeded\n"); return; }
    long idx[VBI_SWEEP_MAX_AXES];
    vbi_sweep_run_indices(s, st->worst_run, idx);
    printf("  worst DAF %.6g at run %ld:", st->worst_daf, st->worst_run);
    for (int a = 0; a < s->n_axes; a++) {
        char value[VBI_SWEEP_VALUE_SIZE];
        vbi_sweep_axis_value(&s->axes[a], idx[a], value, sizeof value);
        printf(" %s = %s", s->axes[a].key, value);
    }
    printf("\n");
}

static void print_result(const vbi_sweep *s, const vbi_sweep_stats *st, const char *dir)
{
    printf("%s: %ld runs", s->base.title, st->runs);
    if (st->shard_runs != st->runs) printf(" (%ld in this shard)", st->shard_runs);
    printf(": %ld done (%ld resumed, %ld computed in %.3g s, %.0f runs/s), %ld failed\n",
           st->done, st->resumed, st->computed, st->wall_time, st->rate, st->failed);
    print_worst(s, st);
    if (st->failure[0]) printf("  first failure: %s\n", st->failure);
    if (st->complete) printf("  wrote %s/sweep.csv, %s/summary.json\n", dir, dir);
    else printf("  stopped early with %ld of %ld rows done; rerun the same command to resume\n",
                st->done, st->shard_runs);
}

static vbi_status run_sweep(const vbi_sweep *s, const cli_case_args *args, sweep_args *sa,
                            vbi_sweep_stats *st, bool *is_root, char *err, size_t errsz)
{
    *is_root = true;
    if (!vbi_sweep_mpi_launched()) return vbi_sweep_execute(s, args->out_dir, &sa->opts, st, err, errsz);
    if (sa->sharded)
        return vbi_fail(err, errsz, VBI_ERR_INPUT, "--shard and mpirun exclude each other: "
                        "the ranks are the shards");
    return vbi_sweep_execute_mpi(s, args->out_dir, &sa->opts, st, is_root, err, errsz);
}

int cmd_sweep(int argc, char **argv)
{
    cli_case_args args;
    sweep_args sa = {0};
    vbi_sweep_options_defaults(&sa.opts);
    int rc = cli_parse_case_args(argc, argv, &args, usage, sweep_option, &sa);
    if (rc) return rc < 0 ? 0 : 1;
    if (sa.bad) return 1;
    progress prog = {0};
    if (!args.quiet && isatty(STDERR_FILENO)) {
        sa.opts.progress = show_progress;
        sa.opts.progress_user = &prog;
    }
    char err[VBI_ERRMSG_SIZE];
    vbi_sweep *s = malloc(sizeof *s);
    if (!s) { fputs("vbi sweep: out of memory\n", stderr); return cli_exit_code(VBI_ERR_MEMORY); }
    vbi_sweep_stats st;
    bool is_root = true;
    vbi_status status = vbi_sweep_load(s, args.case_path, args.sets, args.n_sets, err, sizeof err);
    if (status == VBI_OK) status = run_sweep(s, &args, &sa, &st, &is_root, err, sizeof err);
    if (prog.shown) fputc('\n', stderr);
    if (status != VBI_OK) fprintf(stderr, "vbi sweep: %s\n", err);
    else if (!args.quiet && is_root) print_result(s, &st, args.out_dir);
    free(s);
    return cli_exit_code(status);
}

int cmd_sweep_merge(int argc, char **argv)
{
    const char *out = NULL;
    const char **dirs = calloc((size_t)argc, sizeof *dirs);
    int n = 0;
    if (!dirs) return cli_exit_code(VBI_ERR_MEMORY);
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "-h") == 0 || strcmp(argv[i], "--help") == 0) {
            fputs(merge_usage, stdout);
            free(dirs);
            return 0;
        }
        if (strcmp(argv[i], "-o") == 0 || strcmp(argv[i], "--out") == 0) {
            if (i + 1 >= argc) break;
            out = argv[++i];
        } else if (argv[i][0] == '-') {
            fprintf(stderr, "vbi sweep-merge: unknown option '%s'\n%s", argv[i], merge_usage);
            free(dirs);
            return 1;
        } else {
            dirs[n++] = argv[i];
        }
    }
    if (!out || n == 0) {
        fprintf(stderr, "vbi sweep-merge: %s\n%s", out ? "no shard directories given"
                                                      : "no output directory given (-o OUT)",
                merge_usage);
        free(dirs);
        return 1;
    }
    char err[VBI_ERRMSG_SIZE];
    vbi_sweep_stats st;
    vbi_status status = vbi_sweep_merge(dirs, n, out, &st, err, sizeof err);
    free(dirs);
    if (status != VBI_OK) {
        fprintf(stderr, "vbi sweep-merge: %s\n", err);
        return cli_exit_code(status);
    }
    printf("merged %d shard%s: %ld runs, %ld failed", n, n == 1 ? "" : "s", st.runs, st.failed);
    if (st.worst_run >= 0) printf(", worst DAF %.6g at run %ld", st.worst_daf, st.worst_run);
    printf("\n  wrote %s/sweep.csv, %s/summary.json\n", out, out);
    return 0;
}
