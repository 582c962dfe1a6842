#!/usr/bin/env bash
# Runs every libFuzzer harness of a VBI_FUZZ build for SECONDS each (ASan and
# UBSan are built in), seeded from the repository's own inputs: case files,
# road and reference CSVs, PNG baselines and sweep definitions. Any crash,
# sanitizer report, leak or 10 s input fails the run; the input is kept
# under OUT (default: a temporary folder, printed).
#   tests/fuzz/run.sh build-fuzz 15          # the CI smoke
#   tests/fuzz/run.sh build-fuzz 1800 out/fuzz  # a long run, corpora kept
set -uo pipefail
cd "$(dirname "$0")/../.."
build=${1:?usage: run.sh BUILD_DIR [SECONDS] [OUT]}
seconds=${2:-15}
out=${3:-$(mktemp -d)}
mkdir -p "$out"
export TMPDIR="$out" ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1} UBSAN_OPTIONS=print_stacktrace=1

# seeds NAME FILE...: the corpus of harness NAME starts from these files
seeds() {
    local dir="$out/corpus-$1"; shift
    mkdir -p "$dir"
    for f in "$@"; do [ -f "$f" ] && cp "$f" "$dir/$(echo "$f" | tr '/' '_')"; done
}
seeds fuzz_case $(find cases tests -name '*.ini' | sort | head -200)
seeds fuzz_sweep $(grep -l '^\[sweep\]' $(find cases tests -name '*.ini') | sort)
seeds fuzz_road $(find cases tests -name '*.csv' -size -64k | grep -iv reference | sort | head -50)
seeds fuzz_reference $(find cases tests -name '*reference*.csv' -size -256k | sort)
seeds fuzz_png $(find cases tests -name '*.png' -size -300k | sort | head -5)
# merge: a summary.json and a sweep.csv, joined in halves as the harness splits them
sm='{"sweep_hash":"00000000000000ff","runs":2,"shard":{"index":0,"count":1},"complete":true}'
csv=$'run,motion.v0,motion.a,daf,status\n0,10,0,1.1,ok\n1,12,0,1.2,ok\n'
mkdir -p "$out/corpus-fuzz_merge"
printf '%s%*s%s' "$sm" $(( ${#csv} - ${#sm} > 0 ? ${#csv} - ${#sm} : 0 )) '' "$csv" >"$out/corpus-fuzz_merge/seed"

fails=0
for h in fuzz_case fuzz_road fuzz_reference fuzz_png fuzz_sweep fuzz_merge; do
    bin="$build/tests/fuzz/$h"
    [ -x "$bin" ] || { echo "fuzz: $bin missing (configure with -DVBI_FUZZ=ON)"; fails=$((fails + 1)); continue; }
    mkdir -p "$out/crash-$h"
    if "$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
        -artifact_prefix="$out/crash-$h/" -print_final_stats=1 "$out/corpus-$h" >"$out/$h.log" 2>&1; then
        echo "fuzz: $h ok ($(grep -o 'stat::number_of_executed_units: *[0-9]*' "$out/$h.log" | grep -o '[0-9]*$') inputs in ${seconds} s)"
    else
        fails=$((fails + 1))
        echo "fuzz: $h FAILED; log $out/$h.log, input in $out/crash-$h/"
        grep -m5 -E 'ERROR|SUMMARY|runtime error' "$out/$h.log"
    fi
done
echo "fuzz: output in $out"
[ $fails -eq 0 ]
