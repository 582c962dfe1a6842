#!/bin/sh
# Headless Chromium opens the small report from file://: no console
# message, the player stays put unless played, and the screenshot is not blank.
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

# playing (#autoplay, buttons, keys) is checked by browser_check.js over the
# DevTools protocol, which waits in real time: a virtual-time budget ran out
# before the first tick on a loaded machine.
run_chromium "$OUT/p1" --virtual-time-budget=2000 --dump-dom "$URL" >"$OUT/dom.html" 2>"$OUT/dom.log"
if ! grep -q 'id="player-anim"' "$OUT/dom.html"; then echo "no player in the DOM"; cat "$OUT/dom.log"; exit 1; fi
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
