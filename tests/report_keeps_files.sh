#!/usr/bin/env bash
# vbi report writes its files into DIR/figures and DIR/data without deleting
# anything already there, and never deletes or writes through a symbolic link:
# a link planted at DIR/figures is replaced by a folder of its own (issue 13.1),
# and what it pointed to is left as it was.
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
for f in out/data/precious.txt elsewhere/thesis.txt elsewhere/sub out/report.html out/data/paper.csv out/figures/paper.png; do
    [ -e "$work/$f" ] || { echo "FAIL: $f is missing"; fails=$((fails + 1)); }
done
[ -L "$work/out/figures" ] && { echo "FAIL: the figures link was kept (written through)"; fails=$((fails + 1)); }
[ -e "$work/elsewhere/paper.png" ] && { echo "FAIL: a figure was written through the link"; fails=$((fails + 1)); }
echo "report_keeps_files: $((6 + 2 - fails)) passed, $fails failed"
[ $fails -eq 0 ]
