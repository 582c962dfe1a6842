/* Progress on the terminal for runs longer than a second: one line on
 * stderr redrawn with \r at most ten times a second, finished by a newline;
 * nothing when stderr is not a terminal (a log, a pipe) or with --quiet.
 * The library only reports how far it is (vbi/progress.h). */
#include <stdio.h>
#include <unistd.h>

#include "cli/commands.h"
#include "vbi/clock.h"

enum { LINE = 72 };

void cli_progress_init(cli_progress *p, const char *cmd, bool quiet)
{
    *p = (cli_progress){.cmd = cmd, .on = !quiet && isatty(STDERR_FILENO), .start = vbi_wall_seconds()};
    p->last = p->start - 1;
}

static void show(void *user, const char *stage, double done, double total)
{
    cli_progress *p = user;
    double now = vbi_wall_seconds();
    /* a short run stays silent; a long one redraws ten times a second */
    bool last = total > 0 && done >= total;
    if (!p->on || now - p->start < 1.0 || (now - p->last < 0.1 && !(last && p->shown))) return;
    p->last = now;
    int n;
    if (total > 0)
        n = fprintf(stderr, "\r%s: %s %.4g/%.4g (%.0f %%), %.0f s", p->cmd, stage, done, total,
                    100 * done / total, now - p->start);
    else
        n = fprintf(stderr, "\r%s: %s, %.0f s", p->cmd, stage, now - p->start);
    /* blank what a longer line before left */
    for (; n < p->width; n++) fputc(' ', stderr);
    p->width = n < LINE ? n : LINE;
    fflush(stderr);
    p->shown = true;
}

vbi_progress cli_progress_hook(cli_progress *p)
{
    return (vbi_progress){show, p};
}

void cli_progress_end(cli_progress *p)
{
    if (p->shown) fputc('\n', stderr);
    p->shown = false;
}
