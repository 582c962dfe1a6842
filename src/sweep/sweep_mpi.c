/* vbi_sweep_execute_mpi: the shards of a sweep as the ranks of one MPI job.
 *
 * Each rank is a shard (rank r of size: runs r, r + size, ...) run by
 * vbi_sweep_execute on its own threads into DIR/ranks/r, and rank 0 merges
 * them as vbi sweep-merge does, so the result is the same sweep.csv as on one
 * machine and every rank resumes from its own journal. Without -DVBI_MPI=ON
 * the function only says so. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "sweep/sweep_internal.h"

bool vbi_sweep_mpi_launched(void)
{
    /* Open MPI, MPICH/Hydra and Intel MPI put the world size here */
    static const char *const vars[] = {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "MPI_LOCALNRANKS"};
    for (size_t i = 0; i < sizeof vars / sizeof vars[0]; i++) {
        const char *v = getenv(vars[i]);
        if (v && atoi(v) > 1) return true;
    }
    return false;
}

#ifndef VBI_HAVE_MPI

bool vbi_sweep_mpi_built(void) { return false; }

vbi_status vbi_sweep_execute_mpi(const vbi_sweep *s, const char *out_dir,
                                 const vbi_sweep_options *o, vbi_sweep_stats *stats,
                                 bool *is_root, char *err, size_t errsz)
{
    (void)s; (void)out_dir; (void)o; (void)stats;
    *is_root = true;
    return vbi_fail(err, errsz, VBI_ERR_INPUT,
                    "vbi was built without MPI (configure with -DVBI_MPI=ON); use --shard i/n "
                    "and vbi sweep-merge instead");
}

#else

#include <mpi.h>

bool vbi_sweep_mpi_built(void) { return true; }

/* This rank's share of its node's cores, so ranks on one node do not oversubscribe it. */
static int threads_per_rank(void)
{
    MPI_Comm node;
    int local = 1;
    if (MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node) ==
        MPI_SUCCESS) {
        MPI_Comm_size(node, &local);
        MPI_Comm_free(&node);
    }
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    long n = cores / (local > 0 ? local : 1);
    return n < 1 ? 1 : (int)n;
}

static vbi_status merge_ranks(const char *out_dir, int size, double wall, vbi_sweep_stats *stats,
                              char *err, size_t errsz)
{
    char (*dirs)[1024] = calloc((size_t)size, sizeof *dirs);
    const char **list = calloc((size_t)size, sizeof *list);
    vbi_status st = VBI_OK;
    if (!dirs || !list) st = vbi_fail(err, errsz, VBI_ERR_MEMORY, "out of memory");
    for (int r = 0; st == VBI_OK && r < size; r++) {
        snprintf(dirs[r], sizeof dirs[r], "%s/ranks/%d", out_dir, r);
        list[r] = dirs[r];
    }
    if (st == VBI_OK) st = sweep_merge_timed(list, size, out_dir, wall, stats, err, errsz);
    free(dirs);
    free(list);
    return st;
}

vbi_status vbi_sweep_execute_mpi(const vbi_sweep *s, const char *out_dir,
                                 const vbi_sweep_options *o, vbi_sweep_stats *stats,
                                 bool *is_root, char *err, size_t errsz)
{
    int provided, rank = 0, size = 1;
    /* only this thread calls MPI; the pool's threads never do */
    if (MPI_Init_thread(NULL, NULL, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
        return vbi_fail(err, errsz, VBI_ERR_IO, "MPI_Init failed");
    double t0 = MPI_Wtime();
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    *is_root = rank == 0;

    vbi_sweep_options mine = *o;
    mine.shard_index = rank;
    mine.shard_count = size;
    if (mine.threads <= 0) mine.threads = threads_per_rank();
    if (rank != 0) mine.progress = NULL;
    char dir[1024];
    snprintf(dir, sizeof dir, "%s/ranks/%d", out_dir, rank);
    vbi_status st = vbi_sweep_execute(s, dir, &mine, stats, err, errsz);
    if (st != VBI_OK) {
        char msg[VBI_ERRMSG_SIZE];
        snprintf(msg, sizeof msg, "rank %d: %s", rank, err);
        snprintf(err, errsz, "%s", msg);
    }
    /* 1 complete, 0 stopped early (resumable), -1 failed */
    int mine_ok = st != VBI_OK ? -1 : stats->complete ? 1 : 0, all_ok = 0;
    MPI_Allreduce(&mine_ok, &all_ok, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    long mine_counts[3] = {stats->computed, stats->resumed, stats->done}, counts[3] = {0, 0, 0};
    MPI_Reduce(mine_counts, counts, 3, MPI_LONG, MPI_SUM, 0, MPI_COMM_WORLD);
    double wall = MPI_Wtime() - t0;
    if (rank == 0 && all_ok == 1) {
        st = merge_ranks(out_dir, size, wall, stats, err, errsz);
        stats->computed = counts[0];
        stats->resumed = counts[1];
        stats->wall_time = wall;
        stats->rate = wall > 0 ? (double)counts[0] / wall : 0.0;
    } else if (rank == 0 && all_ok < 0 && st == VBI_OK) {
        st = vbi_fail(err, errsz, VBI_ERR_IO, "another rank failed (see its message)");
    } else if (rank == 0 && all_ok == 0) {
        /* stopped early somewhere: report the whole job's progress */
        stats->complete = false;
        stats->computed = counts[0];
        stats->resumed = counts[1];
        stats->done = counts[2];
        stats->shard_runs = s->runs;
        stats->wall_time = wall;
        stats->rate = wall > 0 ? (double)counts[0] / wall : 0.0;
    }
    MPI_Finalize();
    return st;
}

#endif
