#!/bin/sh
# Headless Chromium opens the small report from file://: no console
# message, the player advances when played, and the screenshot is not blank.
#   browser.sh VBI CHECK_PNG SRC OUT
# Exits 77 (skipped) when chromium is not installed.
set -u
VBI=$1 CHECK_PNG=$2 SRC=$3 OUT=$4
CHROMIUM=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$CHROMIUM" ]; then echo "chromium is not installed (apt-get install chromium): skipped"; exit 77; fi
rm -rf "$OUT"
mkdir -p "$OUT"
"$VBI" report "$SRC/cases/small" -o "$OUT/report" --quiet || { echo "vbi report failed"; exit 1; }
URL="file://$(cd "$OUT/report" && pwd)/report.html"

run_chromium() { # profile, then chromium's own arguments
    profile=$1; shift
    mkdir -p "$profile"
    timeout 120 "$CHROMIUM" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
        --disable-background-networking --disable-component-update --disable-sync \
        --user-data-dir="$profile" --enable-logging=stderr --v=0 "$@"
}

# played for 8 s of virtual time (it runs slow while frames decode): the player's data-frame must have moved on
run_chromium "$OUT/p1" --virtual-time-budget=8000 --dump-dom "$URL#autoplay" >"$OUT/dom.html" 2>"$OUT/dom.log"
if ! grep -q 'id="player-anim"' "$OUT/dom.html"; then echo "no player in the DOM"; cat "$OUT/dom.log"; exit 1; fi
frame=$(sed -n 's/.*id="player-anim"[^>]*data-frame="\([0-9]*\)".*/\1/p;s/.*data-frame="\([0-9]*\)"[^>]*id="player-anim".*/\1/p' "$OUT/dom.html" | head -n 1)
echo "player shows frame ${frame:-none} after 8 s of virtual play"
if [ -z "$frame" ] || [ "$frame" -lt 2 ]; then echo "the player did not advance when played"; exit 1; fi
if grep -q 'data-js-error="' "$OUT/dom.html"; then echo "a script error:"; grep -o 'data-js-error="[^"]*"' "$OUT/dom.html"; exit 1; fi
# not played: it stays on the first frame
run_chromium "$OUT/p2" --virtual-time-budget=2000 --dump-dom "$URL" >"$OUT/dom0.html" 2>>"$OUT/dom.log"
if ! grep -q 'data-frame="0"' "$OUT/dom0.html"; then echo "the player moved without being played"; exit 1; fi

run_chromium "$OUT/p3" --window-size=1200,1600 --virtual-time-budget=2000 --screenshot="$OUT/shot.png" "$URL" \
    >/dev/null 2>"$OUT/shot.log"
if [ ! -s "$OUT/shot.png" ]; then echo "no screenshot"; cat "$OUT/shot.log"; exit 1; fi
"$CHECK_PNG" "$OUT/shot.png" || { echo "the screenshot is blank"; exit 1; }

# the page logs nothing: any console line is an error or a warning of ours
if grep -h 'CONSOLE' "$OUT/dom.log" "$OUT/shot.log"; then echo "console messages (above)"; exit 1; fi
if grep -hiE 'ERR_(FILE|NAME|CONNECTION|ACCESS)|net::' "$OUT/dom.log" "$OUT/shot.log"; then echo "a request failed (above)"; exit 1; fi
echo "browser checks ok"
