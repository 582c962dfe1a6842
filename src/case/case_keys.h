/* The table of case keys: one row per documented key, shared by the parser,
 * the validator and the help text so the three cannot drift apart. */
#ifndef VBI_CASE_KEYS_H
#define VBI_CASE_KEYS_H

#include <stddef.h>

#include "vbi/case.h"

typedef enum key_type {
    KEY_DOUBLE,      /* a finite number */
    KEY_AUTO_DOUBLE, /* a finite number or "auto" (stored as NAN) */
    KEY_INT,
    KEY_LONG,
    KEY_BOOL,        /* true/false, yes/no, on/off, 1/0 */
    KEY_ENUM,        /* one of names[] (stored as int) */
    KEY_LIST,        /* comma-separated numbers: output.probes */
    KEY_PAIRS,       /* comma-separated "a:b" pairs: motion.points */
    KEY_STRING
} key_type;

/* Range flags: which bounds apply and whether they are open. */
enum {
    RANGE_NONE = 0,
    RANGE_LO = 1,      /* value >= lo */
    RANGE_LO_OPEN = 2, /* value > lo */
    RANGE_HI = 4,      /* value <= hi */
    RANGE_HI_OPEN = 8  /* value < hi */
};

typedef struct key_def {
    const char *section, *name;
    key_type type;
    size_t offset;            /* into vbi_case */
    const char *const *names; /* KEY_ENUM: NULL-terminated */
    unsigned range;
    double lo, hi;
    const char *unit;
    const char *help;
} key_def;

/* The table and its length. */
const key_def *case_key_table(int *count);

/* Index of "section" + "name" in the table, or -1. */
int case_key_find(const char *section, const char *name);

#endif
