/* vbi keys [--markdown]: every case-file key, its unit, default and meaning. */
#include <stdio.h>
#include <string.h>

#include "cli/commands.h"

static const char usage[] =
    "usage: vbi keys [--markdown]\n"
    "  Lists every case-file key with its unit, default and meaning\n"
    "  (--markdown: as a table, as in README.md).\n";

int cmd_keys(int argc, char **argv)
{
    bool markdown = false;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--markdown") == 0) markdown = true;
        else if (strcmp(argv[i], "-h") == 0 || strcmp(argv[i], "--help") == 0) { fputs(usage, stdout); return 0; }
        else { fprintf(stderr, "vbi keys: unknown option '%s'\n%s", argv[i], usage); return 1; }
    }
    vbi_case c;
    vbi_case_defaults(&c);
    const char *section, *name, *unit, *help;
    if (markdown) puts("| key | unit | default | meaning |\n|---|---|---|---|");
    for (int i = 0; vbi_case_key_info(i, &section, &name, &unit, &help); i++) {
        char full[96], value[256];
        snprintf(full, sizeof full, "%s.%s", section, name);
        vbi_case_get(&c, full, value, sizeof value);
        if (markdown)
            printf("| `%s` | %s | %s%s%s | %s |\n", full, *unit ? unit : "", *value ? "`" : "",
                   value, *value ? "`" : "", help);
        else
            printf("%-34s %-8s %-12s %s\n", full, *unit ? unit : "-", *value ? value : "\"\"", help);
    }
    return 0;
}
