#!/usr/bin/env bash
# vbi report --set overrides a key of every case it reads, is shown in the
# report, and a bad override exits 1 leaving no report.
# Usage: report_set.sh path/to/vbi   (from the project root)
set -u
vbi=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0 passes=0
check() { if "$@"; then passes=$((passes + 1)); else fails=$((fails + 1)); echo "FAIL: $*"; fi; }
"$vbi" report cases/li2016/fig06_deceleration_v20.ini -o "$work/ok" -q --set bridge.damping_ratio=0.02
check test $? -eq 0
check grep -q "bridge.damping_ratio</code></td><td>0.02<" "$work/ok/report.html"
check grep -q -- "--set bridge.damping_ratio=0.02" "$work/ok/report.html"
"$vbi" report cases/li2016/fig06_deceleration_v20.ini -o "$work/bad" -q --set bridge.nope=1 2>"$work/err"
check test $? -eq 1
check grep -q "nope" "$work/err"
check test ! -e "$work/bad/report.html"
echo "report_set: $passes passed, $fails failed"
[ $fails -eq 0 ]
