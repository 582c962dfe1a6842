/* junit.xml of a regression run: the format CI systems (GitLab, Jenkins,
 * GitHub test reporters) read, one testcase per image. */
#include "regress/regress_write.h"
#include "vbi/io.h"

static void put_case(FILE *f, const vbi_regress_item *it)
{
    fputs("    <testcase classname=\"vbi.regress\" name=\"", f);
    regress_put_escaped(f, it->name);
    fputs("\"", f);
    if (it->outcome == VBI_REGRESS_PASS) {
        fputs("/>\n", f);
        return;
    }
    /* JUnit's distinction: a failure is a wrong result, an error could not run */
    const char *tag = it->outcome == VBI_REGRESS_ERROR ? "error" : "failure";
    fprintf(f, ">\n      <%s type=\"%s\" message=\"", tag, vbi_regress_outcome_name(it->outcome));
    regress_put_escaped(f, it->message);
    fputs("\">", f);
    regress_put_escaped(f, it->name);
    fputs(": ", f);
    regress_put_escaped(f, it->message);
    fprintf(f, "</%s>\n    </testcase>\n", tag);
}

vbi_status regress_write_junit(const vbi_regress_options *o, const vbi_regress_report *rep,
                               char *err, size_t errsz)
{
    (void)o;
    vbi_atomic_file af;
    vbi_status st = vbi_atomic_open(&af, rep->junit_path, err, errsz);
    if (st) return st;
    FILE *f = af.f;
    long failures = rep->failed + rep->missing + rep->extra;
    fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
               "<testsuites tests=\"%ld\" failures=\"%ld\" errors=\"%ld\">\n"
               "  <testsuite name=\"vbi regress\" tests=\"%ld\" failures=\"%ld\" errors=\"%ld\" skipped=\"0\">\n",
            rep->n, failures, rep->errors, rep->n, failures, rep->errors);
    for (long i = 0; i < rep->n; i++) put_case(f, &rep->items[i]);
    fputs("  </testsuite>\n</testsuites>\n", f);
    return vbi_atomic_commit(&af, err, errsz);
}
