#!/usr/bin/env python3
"""Progress of long commands (issue 12): on a terminal one line on stderr
redrawn with \\r at most ~10 times a second and ended by a newline before the
summary; nothing when stderr is not a terminal or with --quiet; stdout as
before.   cli_progress.py VBI WORKDIR   (run from the project root)"""
import os, pty, re, select, subprocess, sys, time

vbi, work = sys.argv[1], sys.argv[2]
os.makedirs(work, exist_ok=True)
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)


def on_pty(args):
    """Runs args with stdin/stdout/stderr on a pseudo-terminal: (text, exit, seconds)."""
    start = time.monotonic()
    pid, fd = pty.fork()
    if pid == 0:
        os.execv(args[0], args)
    out = b''
    while True:
        try:
            ready, _, _ = select.select([fd], [], [], 300)
            chunk = os.read(fd, 65536) if ready else b''
        except OSError:  # the child closed the terminal
            chunk = b''
        if not chunk:
            break
        out += chunk
    _, status = os.waitpid(pid, 0)
    return out.decode(errors='replace'), os.waitstatus_to_exitcode(status), time.monotonic() - start


# a render of ~620 small frames: several seconds, so well past the 1 s before progress shows
render = [vbi, 'render', 'cases/paper.ini', '-o', os.path.join(work, 'render'), '--set', 'render.width=320',
          '--set', 'render.height=180', '--set', 'render.fps=120']
text, rc, seconds = on_pty(render)
check(rc == 0, f'render on a terminal: exit {rc}\n{text}')
updates = re.findall(r'\rvbi render: (simulating t =|frames) [0-9.]+/[0-9.]+ \(\d+ %\)', text)
print(f'render: {seconds:.1f} s, {len(updates)} progress updates')
if seconds > 1.5:
    check(any(u == 'frames' for u in updates), f'no frame progress on a terminal after {seconds:.1f} s:\n{text!r}')
    n = re.search(r'(\d+) frames 320x180', text)
    check(n and f'frames {n.group(1)}/{n.group(1)} (100 %)' in text, 'the progress does not reach the last frame')
# at most ten a second (plus the final one)
check(len(updates) <= 10 * seconds + 2, f'{len(updates)} updates in {seconds:.1f} s: more than ten a second')
# the line is finished before the summary: the title begins a line of its own
check(re.search(r'\(\d+ %\), \d+ s *\r?\n', text) or not updates, 'the progress line does not end with a newline')
check(re.search(r'(^|\n)Li et al\. 2016[^\r\n]*\d+ frames 320x180', text), f'no summary line of its own:\n{text!r}')

# stderr not a terminal: nothing on it, stdout as before
r = subprocess.run(render, capture_output=True, text=True)
check(r.returncode == 0 and r.stderr == '', f'render to a pipe wrote to stderr: {r.stderr!r}')
check('\r' not in r.stdout and re.match(r'Li et al\. 2016.*\d+ frames 320x180', r.stdout),
      f'render stdout changed: {r.stdout!r}')

# --quiet on a terminal: no progress and no summary
text, rc, _ = on_pty(render + ['--quiet'])
check(rc == 0 and text.strip() == '', f'--quiet on a terminal printed: {text!r}')

# vbi run: the same on a long run (100 modes), silent when piped
run = [vbi, 'run', 'cases/paper.ini', '-o', os.path.join(work, 'run'), '--set', 'bridge.modes=100']
text, rc, seconds = on_pty(run)
check(rc == 0, f'run on a terminal: exit {rc}\n{text}')
print(f'run: {seconds:.1f} s')
if seconds > 1.5:
    check('\rvbi run: simulating t = ' in text and '5.181/5.181 (100 %)' in text,
          f'no simulation progress on a terminal after {seconds:.1f} s:\n{text!r}')
r = subprocess.run(run, capture_output=True, text=True)
check(r.returncode == 0 and r.stderr == '' and r.stdout.startswith('Li et al. 2016'), f'run piped: {r.stderr!r}')
with open(os.path.join(work, 'run', 'summary.json')) as f:
    check('"daf"' in f.read(), 'the run wrote no summary.json')

for f in failures:
    print('FAIL', f)
print(f'cli_progress: {len(failures)} problem(s)')
sys.exit(1 if failures else 0)
