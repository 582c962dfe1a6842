#!/usr/bin/env bash
# Crossings per second of the bench sweep on 1 and 2 MPI ranks (one thread each),
# with a vbi built with -DVBI_MPI=ON.   Usage: bench/sweep/bench_mpi.sh path/to/vbi [runs]
set -eu
vbi=$1 runs=${2:-10000}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
na=$((runs / 100))
lo=$(awk "BEGIN{print -0.05*($na-1)}") hi=$(awk "BEGIN{print 0.05*($na-1)}")
printf '[sweep]\nmotion.v0 = 5.5:55:0.5\nmotion.a = %s:%s:0.1\n' "$lo" "$hi" >"$work/sweep.ini"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
for n in 1 2; do
    start=$(date +%s.%N)
    mpirun -n $n --oversubscribe "$vbi" sweep "$work/sweep.ini" -o "$work/out$n" --threads 1 --quiet
    end=$(date +%s.%N)
    awk -v n=$n -v r=$((na * 100)) -v s="$start" -v e="$end" \
        'BEGIN{printf "%d rank%s  %d runs  %.3f s  %.1f crossings/s (including mpirun start-up)\n", n, n==1?" ":"s", r, e-s, r/(e-s)}'
done
cmp "$work/out1/sweep.csv" "$work/out2/sweep.csv" && echo "sweep.csv identical on 1 and 2 ranks"
