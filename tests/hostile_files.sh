#!/usr/bin/env bash
# Issue 13: files an attacker or a careless user plants around vbi's inputs
# and outputs. Each check names the defect it guards against.
# Usage: hostile_files.sh path/to/vbi
set -u
vbi=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0 passes=0
ok() { passes=$((passes + 1)); }
bad() { fails=$((fails + 1)); echo "FAIL: $*"; }
good=cases/paper.ini

# ---- 1. links planted at the temporary and the final names ----------------
echo "victim" >"$work/victim.txt"
mkdir -p "$work/run1"
ln -s ../victim.txt "$work/run1/history.csv.partial"
ln -s ../victim.txt "$work/run1/summary.json"
"$vbi" run $good -o "$work/run1" -q --set motion.t_end=0.5 2>"$work/err"
rc=$?
[ "$(cat "$work/victim.txt")" = "victim" ] && ok || bad "vbi run wrote through a planted link (rc $rc)"
[ -L "$work/run1/history.csv" ] && bad "history.csv is a link" || ok
[ -f "$work/run1/summary.json" ] && [ ! -L "$work/run1/summary.json" ] && ok ||
    bad "summary.json: the link at the final name was not replaced by the file (rc $rc)"
ls "$work/run1" | grep -q '\.partial' && [ "$(ls "$work/run1" | grep '\.partial')" != "history.csv.partial" ] &&
    bad "a temporary file was left: $(ls "$work/run1")" || ok

# imgdiff --diff through a planted link
printf 'x' >"$work/victim.png.txt"
"$vbi" render $good -o "$work/img" -q --at 0.1 --set render.width=96 --set render.height=64 2>/dev/null
frame="$work/img/still.png"
if [ -f "$frame" ]; then
    ln -s victim.png.txt "$work/d.png.partial"
    "$vbi" imgdiff "$frame" "$frame" --diff "$work/d.png" >/dev/null 2>&1
    [ "$(tr -d '\0' <"$work/victim.png.txt")" = "x" ] && ok || bad "imgdiff --diff wrote through a planted link"
fi

# ffmpeg's file: a link at the old crossing.mp4.partial is not followed
if command -v ffmpeg >/dev/null; then
    mkdir -p "$work/vid"
    ln -s ../victim.txt "$work/vid/crossing.mp4.partial"
    "$vbi" render $good -o "$work/vid" -q --video --set motion.t_end=0.2 --set render.width=96 \
        --set render.height=64 >/dev/null 2>&1
    [ "$(cat "$work/victim.txt")" = "victim" ] && [ -s "$work/vid/crossing.mp4" ] &&
        [ -z "$(ls -A "$work/vid" | grep -v -e '^frames$' -e '^crossing.mp4' -e '^summary.json$' -e '^history.csv$' -e '^wheels.csv$')" ] && ok ||
        bad "--video: victim $(head -c 20 "$work/victim.txt" | tr -d '\0'), folder: $(ls -A "$work/vid")"
fi

# a FIFO at an output's old temporary name does not hang the run
mkdir -p "$work/fifo"
mkfifo "$work/fifo/history.csv.partial"
timeout 20 "$vbi" run $good -o "$work/fifo" -q --set motion.t_end=0.5 2>"$work/err"
rc=$?
[ $rc -eq 0 ] && [ -f "$work/fifo/history.csv" ] && ok || bad "a FIFO at history.csv.partial: rc $rc $(cat "$work/err")"

# the sweep journal (appended, not renamed) is never followed through a link
mkdir -p "$work/sw"
printf '[motion]\nt_end = 0.3\n[sweep]\nmotion.v0 = 10, 12\n' >"$work/sw.ini"
ln -s ../victim.txt "$work/sw/sweep.journal"
"$vbi" sweep "$work/sw.ini" -o "$work/sw" -q >/dev/null 2>"$work/err"
[ "$(cat "$work/victim.txt")" = "victim" ] && ok || bad "vbi sweep appended through a link at sweep.journal"

# expect_run CODE NEEDLE... -- CMD ARGS: exit CODE within 60 s, every NEEDLE in stderr
expect_run() {
    local code=$1; shift
    local needles=()
    while [ "$1" != "--" ]; do needles+=("$1"); shift; done
    shift
    timeout 20 "$vbi" "$@" >"$work/stdout" 2>"$work/stderr"
    local rc=$? good=1
    [ $rc -eq "$code" ] || good=0
    for n in "${needles[@]}"; do grep -qF -- "$n" "$work/stderr" || good=0; done
    [ $good -eq 1 ] && ok || bad "vbi $* -> exit $rc: $(head -c 300 "$work/stderr") (wanted $code ${needles[*]})"
}

# a report's figures folder: a link planted at out/figures is replaced, not written through
mkdir -p "$work/victim_dir" "$work/rep"
ln -s ../victim_dir "$work/rep/figures"
"$vbi" report $good -o "$work/rep" -q >/dev/null 2>"$work/err"
rc=$?
[ -z "$(ls -A "$work/victim_dir")" ] && ok || bad "vbi report moved its figures through a planted link (rc $rc): $(ls -A "$work/victim_dir" | head -3)"
[ $rc -eq 0 ] && [ -d "$work/rep/figures" ] && [ ! -L "$work/rep/figures" ] && ok ||
    bad "vbi report: figures/ is not a folder of its own (rc $rc): $(cat "$work/err")"

# ---- 2. NUL bytes never cut a value short ------------------------------------
printf '[bridge]\nspan = 1\0000\n' >"$work/nul.ini"
expect_run 1 "nul.ini:2" "NUL" -- run "$work/nul.ini" -o "$work/o2a" -q
printf '[bridge]\nspan = 1\0000' >"$work/nul_last.ini"
expect_run 1 "nul_last.ini:2" "NUL" -- run "$work/nul_last.ini" -o "$work/o2b" -q
printf '[bridge]\nspan = 25\n[sweep]\nmotion.v0 = 10, 1\0002\n' >"$work/nul_sweep.ini"
expect_run 1 "nul_sweep.ini:4" "NUL" -- sweep "$work/nul_sweep.ini" -o "$work/o2c" -q
mkdir -p "$work/ref"
printf '[motion]\nt_end = 0.3\n[report]\nreference = r.csv\n' >"$work/ref/c.ini"
printf 't,theirs\n0,0\n0.1,1\0002e-3\n' >"$work/ref/r.csv"
expect_run 1 "r.csv:3" "NUL" -- report "$work/ref/c.ini" -o "$work/o2d" -q
# merge inputs: a shard's sweep.csv with a NUL in a row
printf '[motion]\nt_end = 0.3\n[sweep]\nmotion.v0 = 10, 12, 14\n' >"$work/sw3.ini"
"$vbi" sweep "$work/sw3.ini" -o "$work/sh0" --shard 0/2 -q >/dev/null 2>&1
"$vbi" sweep "$work/sw3.ini" -o "$work/sh1" --shard 1/2 -q >/dev/null 2>&1
cp -r "$work/sh1" "$work/sh1nul"
printf '\0' | dd of="$work/sh1nul/sweep.csv" bs=1 seek=$(( $(head -1 "$work/sh1nul/sweep.csv" | wc -c) + 3 )) conv=notrunc 2>/dev/null
expect_run 1 "sweep.csv:2" "NUL" -- sweep-merge "$work/sh0" "$work/sh1nul" -o "$work/o2e"
expect_run 0 -- sweep-merge "$work/sh0" "$work/sh1" -o "$work/o2f"

printf 'x,z\n0,0\n10,0.001\n20,0\0tail' >"$work/road_last.csv"
expect_run 1 "road_last.csv:4" "NUL" -- run $good -o "$work/o2g" -q --set road.profile=file --set "road.file=$work/road_last.csv"

# ---- 3. a folder, FIFO or device where a file is meant -----------------------
mkdir -p "$work/d.ini"
expect_run 1 "d.ini" "folder" -- run "$work/d.ini" -o "$work/o3a" -q
expect_run 1 "/dev/zero" "device" -- run /dev/zero -o "$work/o3b" -q
mkfifo "$work/fifo.ini"
expect_run 1 "fifo.ini" "FIFO" -- run "$work/fifo.ini" -o "$work/o3c" -q
printf '[motion]\nt_end = 0.3\n[report]\nreference = /dev/zero\n' >"$work/ref/z.ini"
expect_run 1 "/dev/zero" "device" -- report "$work/ref/z.ini" -o "$work/o3d" -q
mkfifo "$work/road.fifo"
expect_run 1 "road.fifo" "FIFO" -- run $good -o "$work/o3f" -q --set road.profile=file --set "road.file=$work/road.fifo"
mkdir -p "$work/sh0dir"; cp -r "$work/sh0/." "$work/sh0dir/"; rm "$work/sh0dir/sweep.csv"; mkdir "$work/sh0dir/sweep.csv"
expect_run 1 "sweep.csv" "folder" -- sweep-merge "$work/sh0dir" "$work/sh1" -o "$work/o3e"

# ---- 6. physical inputs bounded where the model means something, the key named --
for kv in bridge.EI=1e308 physics.gravity=1e308 bridge.span=1e-300 motion.v0=1e308 bridge.span=1e308; do
    expect_run 1 "${kv%%=*}" "must be" -- run $good -o "$work/o6" -q --set "$kv"
done
expect_run 1 "bridge.mass" "too small for a double" -- run $good -o "$work/o6" -q --set bridge.mass=1e-310
expect_run 1 "--at" "decimal number" -- render $good -o "$work/o6r" --at nan
grep -q "unknown option" "$work/stderr" && bad "--at nan is called an unknown option" || ok

# ---- 8. messages never quote a file vbi has not recognised -------------------
printf 'root:$6$SECRETHASH:19000:0:99999:7:::\ndaemon:*:19000:0:99999:7:::\n' >"$work/shadow"
printf '[motion]\nt_end = 0.3\n[report]\nreference = %s\n' "$work/shadow" >"$work/ref/s.ini"
expect_run 1 "shadow:1" -- report "$work/ref/s.ini" -o "$work/o8a" -q
grep -q -e SECRET -e root "$work/stderr" && bad "the reference message quotes the file: $(cat "$work/stderr")" || ok
expect_run 1 "shadow:1" -- run "$work/shadow" -o "$work/o8b" -q
grep -q -e SECRET -e root "$work/stderr" && bad "the case message quotes the file: $(cat "$work/stderr")" || ok
# a recognised reference: a bad field is quoted short and escaped
printf 't,theirs\n0,0\n0.1,\033[2J%s\n' "$(printf 'x%.0s' $(seq 1 300))" >"$work/ref/e.csv"
printf '[motion]\nt_end = 0.3\n[report]\nreference = e.csv\n' >"$work/ref/e.ini"
expect_run 1 "e.csv:3" '\x1b[2J' -- report "$work/ref/e.ini" -o "$work/o8c" -q
[ "$(wc -c <"$work/stderr")" -lt 300 ] && ! grep -q $'\033' "$work/stderr" && ok ||
    bad "the excerpt is not short and escaped: $(cat -v "$work/stderr")"

# ---- 4. the bytes a run will write are bounded before it starts ---------------
expect_run 1 "output.max_bytes" "GB" -- run $good -o "$work/o4a" -q --set bridge.modes=500 \
    --set output.step=1e-6 --set motion.t_end=49
[ -e "$work/o4a/history.csv" ] && bad "a refused run left history.csv" || ok
expect_run 1 "output.max_bytes" -- run $good -o "$work/o4b" -q --set output.max_bytes=1000
expect_run 0 -- run $good -o "$work/o4c" -q --set output.max_bytes=1e6 --set motion.t_end=0.2

# ---- 5. sweep-merge never writes over one of its inputs ----------------------
cp "$work/sh0/sweep.csv" "$work/sh0.before"
expect_run 1 "is one of the shards" -- sweep-merge "$work/sh0" "$work/sh1" -o "$work/sh0"
expect_run 1 "is one of the shards" -- sweep-merge "$work/sh0" "$work/sh1" -o "$work/sh1/../sh0/."
ln -s sh1 "$work/sh1link"
expect_run 1 "is one of the shards" -- sweep-merge "$work/sh0" "$work/sh1" -o "$work/sh1link"
cmp -s "$work/sh0/sweep.csv" "$work/sh0.before" && ok || bad "sweep-merge changed an input shard"

echo "hostile_files: $passes passed, $fails failed"
[ $fails -eq 0 ]
