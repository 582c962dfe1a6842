#!/usr/bin/env bash
# README.md documents every case key that `vbi keys` lists, so the two cannot drift.
# Usage: readme_keys.sh path/to/vbi   (from the project root)
set -u
missing=0
while read -r key _; do
    grep -qF "\`$key\`" README.md || { echo "README.md does not document $key"; missing=$((missing + 1)); }
done < <("$1" keys)
total=$("$1" keys | wc -l)
echo "readme_keys: $((total - missing)) passed, $missing failed"
[ "$missing" -eq 0 ]
