/* Argument handling shared by the case-driven commands. */
#include <stdio.h>
#include <string.h>

#include "cli/commands.h"

int cli_parse_case_args(int argc, char **argv, cli_case_args *a, const char *usage,
                        cli_extra_option_fn extra, void *user)
{
    memset(a, 0, sizeof *a);
    for (int i = 1; i < argc; i++) {
        const char *arg = argv[i];
        if (strcmp(arg, "-o") == 0 || strcmp(arg, "--out") == 0) {
            if (i + 1 >= argc) { fprintf(stderr, "vbi: %s needs a directory\n%s", arg, usage); return 1; }
            a->out_dir = argv[++i];
        } else if (strcmp(arg, "--set") == 0 || strcmp(arg, "-s") == 0) {
            if (i + 1 >= argc) { fprintf(stderr, "vbi: %s needs section.key=value\n%s", arg, usage); return 1; }
            if (a->n_sets == CLI_MAX_SETS) { fprintf(stderr, "vbi: more than %d --set options\n", CLI_MAX_SETS); return 1; }
            a->sets[a->n_sets++] = argv[++i];
        } else if (strncmp(arg, "--set=", 6) == 0) {
            if (a->n_sets == CLI_MAX_SETS) { fprintf(stderr, "vbi: more than %d --set options\n", CLI_MAX_SETS); return 1; }
            a->sets[a->n_sets++] = arg + 6;
        } else if (strcmp(arg, "-q") == 0 || strcmp(arg, "--quiet") == 0) {
            a->quiet = true;
        } else if (strcmp(arg, "-h") == 0 || strcmp(arg, "--help") == 0) {
            fputs(usage, stdout);
            return -1;
        } else if (arg[0] == '-' && arg[1] != '\0') {
            int used = extra ? extra(user, argc, argv, i) : 0;
            if (used <= 0) { fprintf(stderr, "vbi: unknown option '%s'\n%s", arg, usage); return 1; }
            i += used - 1;
        } else if (!a->case_path) {
            a->case_path = arg;
        } else {
            fprintf(stderr, "vbi: unexpected argument '%s'\n%s", arg, usage);
            return 1;
        }
    }
    if (!a->case_path) { fprintf(stderr, "vbi: no case file given\n%s", usage); return 1; }
    if (!a->out_dir) { fprintf(stderr, "vbi: no output directory given (-o DIR)\n%s", usage); return 1; }
    return 0;
}

/* A [sweep] section describes many runs for `vbi sweep`; the other commands
 * run the file's base case and leave it to the sweep command to check. */
static int skip_sweep_section(void *user, const char *section, const char *key, const char *value,
                              int line, char *err, size_t errsz)
{
    (void)user; (void)key; (void)value; (void)line; (void)err; (void)errsz;
    return strcmp(section, "sweep") == 0 ? 1 : 0;
}

vbi_status cli_load_case(const cli_case_args *a, vbi_case *c, char *err, size_t errsz)
{
    vbi_case_defaults(c);
    vbi_status st = vbi_case_load_with(c, a->case_path, skip_sweep_section, NULL, err, errsz);
    for (int i = 0; st == VBI_OK && i < a->n_sets; i++) st = vbi_case_set(c, a->sets[i], err, errsz);
    if (st == VBI_OK) st = vbi_case_validate(c, err, errsz);
    return st;
}

int cli_exit_code(vbi_status st)
{
    return vbi_status_exit_code(st);
}
