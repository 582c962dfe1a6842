/* vbi keys: every case-file key, its unit and its meaning. */
#include <stdio.h>
#include <string.h>

#include "cli/commands.h"

int cmd_keys(int argc, char **argv)
{
    (void)argv;
    if (argc > 1) {
        fputs("usage: vbi keys\n  Lists every case-file key with its default unit and meaning.\n",
              argc == 2 && (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) ? stdout : stderr);
        return argc == 2 && (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) ? 0 : 1;
    }
    vbi_case c;
    vbi_case_defaults(&c);
    const char *section, *name, *unit, *help;
    for (int i = 0; vbi_case_key_info(i, &section, &name, &unit, &help); i++) {
        char full[96], value[256];
        snprintf(full, sizeof full, "%s.%s", section, name);
        vbi_case_get(&c, full, value, sizeof value);
        printf("%-36s %-10s default %-14s %s\n", full, *unit ? unit : "-", value, help);
    }
    return 0;
}
