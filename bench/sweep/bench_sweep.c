/* Sweep benchmark: crossings per second of a 10,000-run sweep of the paper
 * vehicle (100 initial speeds x 100 accelerations, no histories), on 1 and
 * on every core, and the scaling between them. Reported, not asserted.
 *     build/bench/sweep/bench_sweep [runs] [max_threads]
 * Across MPI ranks (a -DVBI_MPI=ON build), time the command line instead:
 *     bench/sweep/bench_mpi.sh build-sweep-mpi/vbi                        */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "vbi/sweep.h"

static int write_case(const char *path, int runs)
{
    int na = runs / 100 > 0 ? runs / 100 : 1;
    FILE *f = fopen(path, "w");
    if (!f) return 1;
    /* v0 5.5 .. 55 m/s; a symmetric about 0 in na steps of 0.1 m/s^2 */
    fprintf(f, "[case]\ntitle = bench sweep\n[sweep]\nmotion.v0 = 5.5:55:0.5\n"
               "motion.a = %.10g:%.10g:0.1\noutputs = w_mid_max, daf, t_at_max, P_min, lift_off\n",
            -0.05 * (na - 1), 0.05 * (na - 1));
    return fclose(f) != 0;
}

static int run(const vbi_sweep *s, int threads, const char *dir, vbi_sweep_stats *st)
{
    char err[VBI_ERRMSG_SIZE], cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0) return 1;
    vbi_sweep_options o;
    vbi_sweep_options_defaults(&o);
    o.threads = threads;
    if (vbi_sweep_execute(s, dir, &o, st, err, sizeof err)) { fprintf(stderr, "%s\n", err); return 1; }
    printf("%2d thread%s  %6ld runs  %8.3f s  %8.1f crossings/s  (worst DAF %.5f at run %ld, %ld failed)\n",
           threads, threads == 1 ? " " : "s", st->computed, st->wall_time, st->rate,
           st->worst_daf, st->worst_run, st->failed);
    return 0;
}

int main(int argc, char **argv)
{
    int runs = argc > 1 ? atoi(argv[1]) : 10000;
    int max_threads = argc > 2 ? atoi(argv[2]) : (int)sysconf(_SC_NPROCESSORS_ONLN);
    if (runs < 100) runs = 100;
    if (max_threads < 1) max_threads = 1;
    char dir[] = "/tmp/vbi_bench_sweep_XXXXXX", path[600], out[600];
    if (!mkdtemp(dir)) return 1;
    snprintf(path, sizeof path, "%s/sweep.ini", dir);
    snprintf(out, sizeof out, "%s/out", dir);
    if (write_case(path, runs)) return 1;
    vbi_sweep *s = malloc(sizeof *s);
    char err[VBI_ERRMSG_SIZE];
    if (!s || vbi_sweep_load(s, path, NULL, 0, err, sizeof err)) { fprintf(stderr, "%s\n", err); return 1; }
    printf("paper vehicle sweep: %ld crossings (%ld speeds x %ld accelerations), %ld cores online\n",
           s->runs, s->axes[0].count, s->axes[1].count, sysconf(_SC_NPROCESSORS_ONLN));
    vbi_sweep_stats one, st;
    if (run(s, 1, out, &one)) return 1;
    for (int t = 2; t <= max_threads; t *= 2) {
        if (run(s, t, out, &st)) return 1;
        printf("   speed-up %.2f on %d threads (efficiency %.0f %%)\n", st.rate / one.rate, t,
               100.0 * st.rate / one.rate / t);
    }
    snprintf(path, sizeof path, "rm -rf '%s'", dir);
    free(s);
    return system(path) != 0;
}
