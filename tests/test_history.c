/* history.csv and summary.json: the file holds the samples to ten digits,
 * the documented columns, and appears only when complete. */
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cjson/cJSON.h>

#include "test_util.h"
#include "vbi/output.h"

#define MAX_ROWS 4000
#define MAX_COLS 40

typedef struct both {
    vbi_history_writer *writer;
    const vbi_model *m;
    int n, cols;
    double values[MAX_ROWS][MAX_COLS];
} both;

/* The history.csv.<8 hex>.partial files in dir. */
static int count_partials(const char *dir)
{
    DIR *d = opendir(dir);
    int n = 0;
    for (struct dirent *e; d && (e = readdir(d));) {
        size_t len = strlen(e->d_name);
        n += strncmp(e->d_name, "history.csv.", 12) == 0 && len > 8 &&
             strcmp(e->d_name + len - 8, ".partial") == 0;
    }
    if (d) closedir(d);
    return n;
}

static int write_and_keep(void *user, const vbi_sample *s, char *msg, size_t msgsz)
{
    both *b = user;
    if (b->n < MAX_ROWS) {
        double *row = b->values[b->n++];
        /* the paper's half car: wheels "rear" and "front", 20 m/s braking at
         * 3 m/s^2 to a stop after 20/3 s (MODEL.md's motion, written out) */
        const vbi_model_vehicle *car = &b->m->vehicle[0];
        const vbi_wheel_state *rear = &s->wheels[0], *front = &s->wheels[1];
        double t = s->t, t_stop = 20.0 / 3.0, tau = fmin(t, t_stop);
        double x_front = 20.0 * tau - 1.5 * tau * tau;
        double fixed[] = {t, x_front - 3.624, x_front, t < t_stop ? 20.0 - 3.0 * t : 0.0,
                          t < t_stop ? -3.0 : 0.0, s->w_mid, rear->mass_displacement,
                          front->mass_displacement, s->state[car->body], s->state[car->pitch],
                          rear->contact_force, front->contact_force};
        int k = 0;
        for (int i = 0; i < 12; i++) row[k++] = fixed[i];
        for (int n = 0; n < s->modes; n++) row[k++] = s->q[n];
        for (int p = 0; p < s->n_probes; p++) row[k++] = s->w_probe[p];
        b->cols = k;
    }
    return vbi_history_row(b->writer, s, msg, msgsz);
}

int main(void)
{
    const char *sets[] = {"motion.a=-3", "output.probes=0.25,0.5", "bridge.modes=4", NULL};
    vbi_case c;
    vbi_model m;
    test_case(&c, sets);
    test_model(&m, &c);
    char dir[] = "/tmp/vbi_test_history_XXXXXX";
    CHECK(mkdtemp(dir) != NULL, "mkdtemp");
    char path[256];
    snprintf(path, sizeof path, "%s/history.csv", dir);
    char err[VBI_ERRMSG_SIZE];
    both *b = calloc(1, sizeof *b);
    CHECK(vbi_history_open(&b->writer, path, &m, err, sizeof err) == VBI_OK, "%s", err);
    b->m = &m;
    CHECK(m.n_wheels == 2 && strcmp(m.wheel[0].name, "rear") == 0 && strcmp(m.wheel[1].name, "front") == 0,
          "the paper's half car: rear and front wheel");
    CHECK(access(path, F_OK) != 0 && count_partials(dir) == 1, "written under a .partial name");
    vbi_sampler s = {.t0 = 0.0, .step = c.output.step, .fn = write_and_keep, .user = b};
    vbi_run_result r;
    CHECK(vbi_simulate_case(&c, &m, &s, 1, &r, err, sizeof err) == VBI_OK, "%s", err);
    CHECK(vbi_history_close(b->writer, true, err, sizeof err) == VBI_OK, "%s", err);
    CHECK(access(path, F_OK) == 0 && count_partials(dir) == 0, "renamed when complete");

    FILE *f = fopen(path, "r");
    char line[4096];
    CHECK(fgets(line, sizeof line, f) != NULL, "header");
    CHECK(strcmp(line, "t,x_rear,x_front,v,a,w_mid,u_rear,u_front,u_body,theta,P_rear,P_front,"
                       "q1,q2,q3,q4,w_0.25,w_0.5\n") == 0, "header row: %s", line);
    int row = 0;
    double worst = 0.0;
    while (fgets(line, sizeof line, f) && row < b->n) {
        char *p = line;
        for (int k = 0; k < b->cols; k++) {
            double v = strtod(p, &p);
            double want = b->values[row][k];
            double scale = fabs(want) > 1e-300 ? fabs(want) : 1.0;
            worst = fmax(worst, fabs(v - want) / scale);
            if (*p == ',') p++;
        }
        row++;
    }
    fclose(f);
    CHECK(row == b->n, "rows in file %d, samples %d", row, b->n);
    CHECK(worst <= 5.1e-10, "numbers hold ten significant digits: worst relative error %.3g", worst);
    /* the mid-span probe equals w_mid */
    CHECK(fabs(b->values[10][b->cols - 1] - b->values[10][5]) <= 1e-15, "probe at 0.5 is w_mid");

    snprintf(path, sizeof path, "%s/summary.json", dir);
    CHECK(vbi_summary_write(path, &c, &m, &r, err, sizeof err) == VBI_OK, "%s", err);
    f = fopen(path, "r");
    static char text[1 << 16];
    size_t n = fread(text, 1, sizeof text - 1, f);
    text[n] = '\0';
    fclose(f);
    cJSON *j = cJSON_Parse(text);
    CHECK(j != NULL, "summary.json parses");
    const char *keys[] = {"w_mid_max", "t_at_max", "w_mid_min", "t_end", "t_stop", "omega",
                          "w_static_max", "daf", "P_min", "lift_off", "solver", "wall_time_s"};
    for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++)
        CHECK(cJSON_GetObjectItem(j, keys[i]) != NULL, "summary.json lacks %s", keys[i]);
    CHECK(cJSON_GetArraySize(cJSON_GetObjectItem(j, "omega")) == 4, "omega for all modes");
    CHECK_CLOSE(cJSON_GetObjectItem(j, "t_stop")->valuedouble, 20.0 / 3.0, 1e-14, "t_stop");
    cJSON_Delete(j);
    free(b);
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    CHECK(system(cmd) == 0, "clean up");
    return test_report("test_history");
}
