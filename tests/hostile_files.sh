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
timeout 60 "$vbi" run $good -o "$work/fifo" -q --set motion.t_end=0.5 2>"$work/err"
rc=$?
[ $rc -eq 0 ] && [ -f "$work/fifo/history.csv" ] && ok || bad "a FIFO at history.csv.partial: rc $rc $(cat "$work/err")"

# the sweep journal (appended, not renamed) is never followed through a link
mkdir -p "$work/sw"
printf '[motion]\nt_end = 0.3\n[sweep]\nmotion.v0 = 10, 12\n' >"$work/sw.ini"
ln -s ../victim.txt "$work/sw/sweep.journal"
"$vbi" sweep "$work/sw.ini" -o "$work/sw" -q >/dev/null 2>"$work/err"
[ "$(cat "$work/victim.txt")" = "victim" ] && ok || bad "vbi sweep appended through a link at sweep.journal"

echo "hostile_files: $passes passed, $fails failed"
[ $fails -eq 0 ]
