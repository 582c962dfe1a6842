#!/usr/bin/env bash
# vbi report writes its files into DIR/figures and DIR/data without deleting
# anything already there, and never deletes through a symbolic link.
# Usage: report_keeps_files.sh path/to/vbi   (from the project root)
set -u
vbi=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0
mkdir -p "$work/out/data" "$work/elsewhere/sub"
echo keep >"$work/out/data/precious.txt"
echo keep >"$work/elsewhere/thesis.txt"
ln -s "$work/elsewhere" "$work/out/figures"
"$vbi" report cases/paper.ini -o "$work/out" -q || { echo "FAIL: report exited $?"; fails=$((fails + 1)); }
for f in out/data/precious.txt elsewhere/thesis.txt elsewhere/sub out/report.html out/data/paper.csv elsewhere/paper.png; do
    [ -e "$work/$f" ] || { echo "FAIL: $f is missing"; fails=$((fails + 1)); }
done
[ -L "$work/out/figures" ] || { echo "FAIL: the figures link was replaced"; fails=$((fails + 1)); }
echo "report_keeps_files: $((6 + 1 - fails)) passed, $fails failed"
[ $fails -eq 0 ]
