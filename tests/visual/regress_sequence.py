#!/usr/bin/env python3
"""vbi regress on a sequence whose frames from K on differ (issue 12):
   regress_sequence.py VBI OUTDIR
the page lists the failures worst first, its plot has a step at K, it stays
within --max-mb (the worst failures in full, the rest as thumbnails linked to
files that exist beside the page), the terminal gets one line, and the JUnit
file and exit status are as before. Exits non-zero with a message."""
import os, random, re, shutil, struct, subprocess, sys, urllib.parse, zlib

vbi, out = sys.argv[1], sys.argv[2]
N, K, W, H = 24, 9, 200, 120
BUDGET_MB = 1.0
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)


def write_png(path, rgb):
    raw = b''.join(b'\0' + rgb[y * W * 3:(y + 1) * W * 3] for y in range(H))
    def chunk(kind, data):
        return struct.pack('>I', len(data)) + kind + data + struct.pack('>I', zlib.crc32(kind + data))
    with open(path, 'wb') as f:
        f.write(b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', W, H, 8, 2, 0, 0, 0))
                + chunk(b'IDAT', zlib.compress(raw, 6)) + chunk(b'IEND', b''))


def changed(i):
    """Pixels changed in frame i: a 10-px-high band, a different width for
    every frame from K on, so that worst-first is not name order."""
    return 0 if i < K else 10 * (4 + (i * 7) % 17 * 2)


shutil.rmtree(out, ignore_errors=True)
base, act = os.path.join(out, 'base'), os.path.join(out, 'act')
os.makedirs(base)
os.makedirs(act)
rnd = random.Random(12)
names = [f'frame_{i + 1:04d}.png' for i in range(N)]
for i, name in enumerate(names):
    # noise: PNGs that do not compress, so the budget has to choose
    px = bytearray(rnd.randbytes(W * H * 3))
    write_png(os.path.join(base, name), bytes(px))
    w = changed(i) // 10
    for y in range(20, 30):
        for x in range(w):
            o = (y * W + x) * 3
            px[o:o + 3] = bytes(255 - v for v in px[o:o + 3])
    write_png(os.path.join(act, name), bytes(px))

# threshold 0 and --count-aa: every inverted pixel counts, nothing else
rule = ['--threshold', '0', '--count-aa']
report = os.path.join(out, 'r')
r = subprocess.run([vbi, 'regress', base, act, '-o', report, '--max-mb', str(BUDGET_MB)] + rule,
                   capture_output=True, text=True)
check(r.returncode == 1, f'exit {r.returncode}, want 1: {r.stderr}')
lines = r.stdout.splitlines()
check(len(lines) == 1, f'want one line on the terminal, got {len(lines)}:\n{r.stdout}')
worst = max(range(N), key=lambda i: (changed(i), -i))
check(f'worst fail {names[worst]}' in r.stdout, f'the line does not name the worst image {names[worst]}: {r.stdout}')

page_path = os.path.join(report, 'index.html')
if not os.path.isfile(page_path):
    sys.exit(f'FAIL no {page_path}: {r.stdout}{r.stderr}')
size = os.path.getsize(page_path)
check(size <= BUDGET_MB * 1e6, f'index.html is {size} bytes, over --max-mb {BUDGET_MB}')
page = open(page_path, encoding='utf-8').read()

# the table: failures worst first (most changed pixels; names break ties), then the passes
want = sorted(range(K, N), key=lambda i: (-changed(i), names[i])) + list(range(K))
rows = [int(m) for m in re.findall(r'<tr id="row-(\d+)">', page)]
check(rows == want, f'table order {rows}, want {want}')

# the sections: the failures in the same order, the worst in full, then thumbnails
sections = re.findall(r'<section id="img-(\d+)" class="item">(.*?)</section>', page, re.S)
check([int(i) for i, _ in sections] == want[:N - K], f'section order {[i for i, _ in sections]}')
kinds = []
for _, body in sections:
    full = len(re.findall(r'<img class="full"[^>]*src="data:image/png;base64,', body))
    thumb = len(re.findall(r'<img class="thumb"[^>]*src="data:image/png;base64,', body))
    kinds.append('full' if full == 3 else 'thumb' if thumb == 1 else 'link')
check(kinds and kinds[0] == 'full', f'the worst failure is not shown in full: {kinds}')
check('thumb' in kinds, f'a 1 MB budget for {N - K} failures of ~290 kB each must leave thumbnails: {kinds}')
check(kinds == sorted(kinds, key=['full', 'thumb', 'link'].index), f'full before thumbnails before links: {kinds}')
note = re.search(r'(\d+) failing images shown in full, (\d+) as thumbnails, (\d+) only linked', page)
check(note and [int(g) for g in note.groups()] == [kinds.count(k) for k in ('full', 'thumb', 'link')],
      f'the budget note disagrees with the sections: {note and note.group(0)} vs {kinds}')
# every swipe / onion-skin view has its two pictures and its mode buttons
check(page.count('class="cmp"') == N - K, 'not one compare view per failure')
check(page.count('value="onion"') == N - K and page.count('type="range"') == N - K, 'compare views lack controls')

# every relative link and lazy source is a file beside the page
for ref in re.findall(r'(?:href|src|data-src)="([^"#][^"]*)"', page):
    if ref.startswith('data:'):
        continue
    path = os.path.join(report, urllib.parse.unquote(ref))
    check(os.path.isfile(path), f'the page links {ref}, which is not beside it')

# the plot: one bar per image in name order, height proportional to the share changed: a step at K
bars = re.findall(r'<rect class="b (\w+)" data-ratio="([^"]+)" x="[^"]+" y="[^"]+" width="[^"]+" height="([^"]+)"', page)
check(len(bars) == N, f'{len(bars)} bars, want {N}')
heights = [float(h) for _, _, h in bars]
check(all(h == 0 for h in heights[:K]), f'bars before frame {K + 1} must be empty: {heights[:K]}')
check(all(h > 0 for h in heights[K:]), f'bars from frame {K + 1} on must show: {heights[K:]}')
scale = [heights[i] / (changed(i) / (W * H)) for i in range(K, N)]
check(max(scale) - min(scale) < 1e-3 * max(scale), f'bar heights not proportional to the changed share: {scale}')
check([c for c, _, _ in bars] == ['pass'] * K + ['fail'] * (N - K), 'bar classes are not pass before K, fail after')
check(f'first failure: {names[K]} (image {K + 1} of {N})' in page, 'the plot does not mark the first failure')
check('The rule.' in page and 'exceeds <b>0</b>' in page and 'no pixel' in page, 'the rule is not stated')

# JUnit as before: one testcase per image, the failures counted
junit = open(os.path.join(report, 'junit.xml')).read()
check(f'<testsuites tests="{N}" failures="{N - K}" errors="0">' in junit, 'junit.xml counts')
check(junit.count('<testcase ') == N and junit.count('<failure type="fail"') == N - K, 'junit.xml testcases')

# --verbose: a line per image; a generous budget: everything in full, no thumbnail
r = subprocess.run([vbi, 'regress', base, act, '-o', report, '--max-mb', '50', '--verbose'] + rule,
                   capture_output=True, text=True)
check(r.returncode == 1 and len(r.stdout.splitlines()) == N + 2, f'--verbose: exit {r.returncode}\n{r.stdout}')
page = open(page_path, encoding='utf-8').read()
check('class="thumb"' not in page and page.count('<img class="full"') == 3 * (N - K) + K,
      'with room for everything, every failure and every pass is embedded in full')

# the whole budget: 0 embeds no picture, and the page still links them all
r = subprocess.run([vbi, 'regress', base, act, '-o', report, '--max-mb', '0'] + rule, capture_output=True, text=True)
page = open(page_path, encoding='utf-8').read()
check(r.returncode == 1 and 'data:image' not in page and page.count('class="cmp"') == N - K, '--max-mb 0')

for f in failures:
    print('FAIL', f)
print(f'regress_sequence: {len(failures)} problem(s); page {size} bytes')
sys.exit(1 if failures else 0)
