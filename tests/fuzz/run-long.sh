#!/usr/bin/env bash
# The harnesses for longer: configure and build the fuzz build, then run each
# for SECONDS (default 600), keeping the corpora under out/fuzz.
set -euo pipefail
cd "$(dirname "$0")/../.."
cmake -S . -B build-fuzz -DCMAKE_C_COMPILER=clang -DVBI_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target fuzzers
exec tests/fuzz/run.sh build-fuzz "${1:-600}" out/fuzz
