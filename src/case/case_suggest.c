/* "did you mean motion.v0?": the key of the table nearest to a key that is
 * not in it, for the unknown-key messages of case files and --set. */
#include <ctype.h>
#include <stdio.h>
#include <string.h>

#include "case/case_keys.h"

/* Edit distance of a and b ignoring case, with a swapped pair of
 * neighbours one edit (optimal string alignment); anything past 63
 * characters is too far from every key to matter and counts as far. */
static int distance(const char *a, const char *b)
{
    enum { MAX = 64 };
    size_t n = strlen(a), m = strlen(b);
    if (n >= MAX || m >= MAX) return MAX;
    int d[MAX + 1][MAX + 1];
    for (size_t i = 0; i <= n; i++) d[i][0] = (int)i;
    for (size_t j = 0; j <= m; j++) d[0][j] = (int)j;
    for (size_t i = 1; i <= n; i++)
        for (size_t j = 1; j <= m; j++) {
            int cost = tolower((unsigned char)a[i - 1]) != tolower((unsigned char)b[j - 1]);
            int best = d[i - 1][j - 1] + cost;
            if (d[i - 1][j] + 1 < best) best = d[i - 1][j] + 1;
            if (d[i][j - 1] + 1 < best) best = d[i][j - 1] + 1;
            if (i > 1 && j > 1 && tolower((unsigned char)a[i - 1]) == tolower((unsigned char)b[j - 2]) &&
                tolower((unsigned char)a[i - 2]) == tolower((unsigned char)b[j - 1]) && d[i - 2][j - 2] + 1 < best)
                best = d[i - 2][j - 2] + 1;
            d[i][j] = best;
        }
    return d[n][m];
}

/* How far a candidate is from section.name: the name's distance within the
 * same section (or any, when no section was given); the whole key's across
 * sections, where the right name in the wrong section is one edit. */
static int score(const key_def *k, const char *section, const char *name)
{
    if (!section[0] || strcmp(section, k->section) == 0) return distance(name, k->name);
    if (strcmp(name, k->name) == 0) return 1;
    char given[160], cand[160];
    snprintf(given, sizeof given, "%s.%s", section, name);
    snprintf(cand, sizeof cand, "%s.%s", k->section, k->name);
    return distance(given, cand);
}

bool case_key_suggest(const char *section, const char *name, bool per_vehicle, char *out, size_t outsz)
{
    int n, best = -1, best_d = 0;
    const key_def *table = case_key_table(&n);
    for (int i = 0; i < n; i++) {
        if (per_vehicle && !case_key_per_vehicle(i)) continue;
        int d = score(&table[i], per_vehicle ? "" : section, name);
        /* near enough to be a slip: one edit for short names, a third of
         * the name's letters for long ones (body_mas, rear_tyre_stifness) */
        int limit = (int)strlen(table[i].name) / 3;
        if (limit < 1) limit = 1;
        /* and something of the name kept: "x" is not a slip of "a" */
        size_t len = strlen(name) > strlen(table[i].name) ? strlen(name) : strlen(table[i].name);
        if (d <= limit && (size_t)d < len && (best < 0 || d < best_d)) {
            best = i;
            best_d = d;
        }
    }
    if (best < 0) return false;
    if (per_vehicle) snprintf(out, outsz, "%s", table[best].name);
    else snprintf(out, outsz, "%s.%s", table[best].section, table[best].name);
    return true;
}

void case_key_suggest_append(const char *section, const char *name, bool per_vehicle, char *msg,
                             size_t msgsz)
{
    char near[160];
    size_t used = strlen(msg);
    if (used < msgsz && case_key_suggest(section, name, per_vehicle, near, sizeof near))
        snprintf(msg + used, msgsz - used, "; did you mean %s?", near);
}
