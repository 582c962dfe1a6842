/* The page budget of a regression run: which pictures are embedded, from
 * the sizes of their files; and the page's CSS and script. A page of every
 * baseline, actual and diff of a 271-frame render was 103 MB, too heavy for
 * a browser or a CI artifact viewer, hence a budget. */
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "regress/regress_page.h"
#include "vbi/io.h"

/* Bytes of a file embedded as base64; 0 for a file that is not there. */
static double embedded(const char *dir, const char *name)
{
    char path[1400];
    struct stat sb;
    if (vbi_join_path(path, sizeof path, dir, name, NULL, 0) || stat(path, &sb) != 0) return 0;
    return 4.0 * (((double)sb.st_size + 2) / 3) + 64;
}

/* Markup bytes of the text that repeats a string: escaping makes a
 * character up to 6 bytes ("&quot;"), percent-encoding 3. */
static double text_bytes(const char *s)
{
    return 6.0 * (double)strlen(s);
}

/* An upper bound of a section's markup without its pictures. */
static double section_bytes(const vbi_regress_item *it)
{
    return 1800 + 8 * text_bytes(it->name) + 3 * text_bytes(it->baseline) + text_bytes(it->message);
}

static double full_bytes(const vbi_regress_options *o, const vbi_regress_item *it, const char *diff_dir)
{
    double b = 0;
    if (regress_has_baseline(it)) b += embedded(o->baseline_dir, it->baseline);
    if (regress_has_actual(it)) b += embedded(o->actual_dir, it->name);
    if (it->has_diff_image) b += embedded(diff_dir, it->name);
    return b;
}

vbi_status regress_plan_page(const vbi_regress_options *o, vbi_regress_report *rep, long used,
                             regress_show **show_out, char *err, size_t errsz)
{
    char diff_dir[1100], thumb_dir[1100];
    vbi_status st = vbi_join_path(diff_dir, sizeof diff_dir, o->out_dir, "diff", err, errsz);
    if (!st) st = vbi_join_path(thumb_dir, sizeof thumb_dir, o->out_dir, "thumbs", err, errsz);
    if (st) return st;
    regress_show *show = calloc((size_t)rep->n + 1, sizeof *show);
    double *thumb = calloc((size_t)rep->n + 1, sizeof *thumb);
    if (!show || !thumb) {
        free(show);
        free(thumb);
        return vbi_fail(err, errsz, VBI_ERR_MEMORY, "out of memory planning the report");
    }
    long bad = rep->n - rep->passed;
    double left = o->max_page_mb * 1e6 - (double)used - (double)strlen(regress_page_js) - 2000;
    for (long k = 0; k < bad; k++) left -= section_bytes(&rep->items[rep->worst_first[k]]);
    /* thumbnails of the failures, worst first, while they fit */
    for (long k = 0; k < bad; k++) {
        long i = rep->worst_first[k];
        if (!rep->items[i].has_thumbnail) continue;
        thumb[i] = embedded(thumb_dir, rep->items[i].name);
        if (thumb[i] > left) break;
        left -= thumb[i];
        show[i] = REGRESS_SHOW_THUMBNAIL;
    }
    /* the worst in full instead, while they fit */
    for (long k = 0; k < bad; k++) {
        long i = rep->worst_first[k];
        double more = full_bytes(o, &rep->items[i], diff_dir) - (show[i] == REGRESS_SHOW_THUMBNAIL ? thumb[i] : 0);
        if (more > left) break;
        left -= more;
        show[i] = REGRESS_SHOW_FULL;
    }
    /* passes in full with what is left: a small run shows every picture */
    for (long k = bad; k < rep->n; k++) {
        long i = rep->worst_first[k];
        double cost = embedded(o->actual_dir, rep->items[i].name) + section_bytes(&rep->items[i]);
        if (cost > left) break;
        left -= cost;
        show[i] = REGRESS_SHOW_FULL;
    }
    rep->shown_full = rep->shown_thumbnail = rep->shown_linked = 0;
    for (long k = 0; k < bad; k++) {
        regress_show s = show[rep->worst_first[k]];
        if (s == REGRESS_SHOW_FULL) rep->shown_full++;
        else if (s == REGRESS_SHOW_THUMBNAIL) rep->shown_thumbnail++;
        else rep->shown_linked++;
    }
    free(thumb);
    *show_out = show;
    return VBI_OK;
}

const char regress_page_css[] =
    "body{font:14px/1.4 system-ui,sans-serif;margin:24px;color:#222;max-width:1400px}\n"
    "h1{font-size:20px;margin:0 0 4px}h2{font-size:17px;margin:24px 0 6px}h3{font-size:15px;margin:0;display:inline}\n"
    ".scroll{overflow-x:auto;max-height:60vh;overflow-y:auto;border:1px solid #ddd}\n"
    "table{border-collapse:collapse}\n"
    "th,td{border:1px solid #ccc;padding:3px 8px;text-align:left;vertical-align:top}\n"
    "th{background:#f3f3f3;position:sticky;top:0}td.n{text-align:right;font-variant-numeric:tabular-nums}\n"
    "tr:target{background:#fff3b0}\n"
    ".pass{color:#17702d}.fail,.missing,.extra,.error{color:#b3141e;font-weight:600}\n"
    ".rule{background:#f6f8fa;border-left:3px solid #888;padding:6px 10px}\n"
    ".item{border-top:1px solid #ddd;padding:10px 0}summary{cursor:pointer}\n"
    ":focus-visible{outline:2px solid #1a5fb4;outline-offset:2px}\n"
    ".row{display:flex;flex-wrap:wrap;gap:12px;margin:10px 0}.row figure{margin:0;flex:1 1 300px;min-width:0}\n"
    "figure img.full{width:100%;border:1px solid #ccc;display:block}\n"
    "figcaption{font-size:12px;color:#555}\n"
    ".brief{display:flex;gap:12px;align-items:flex-start;margin:8px 0}\n"
    "img.thumb{display:block;border:1px solid #ccc;max-width:240px}\n"
    ".plot{margin:12px 0}.plot svg{width:100%;max-width:960px;height:auto;display:block}\n"
    ".plot .axis{stroke:#444}.plot .tick{font-size:12px;fill:#444}.plot .first{stroke:#b3141e;stroke-dasharray:3 3}\n"
    ".plot text.first{font-size:12px;fill:#b3141e;stroke:none}\n"
    ".plot .limit{stroke:#555;stroke-dasharray:6 4}\n"
    ".plot .pass{fill:#2e9e4f}.plot .fail{fill:#c8232c}.plot .nc{fill:#f2b8bb}\n"
    ".plot a:focus-visible rect{stroke:#1a5fb4;stroke-width:2}\n"
    ".cmp{margin:8px 0}.stage{position:relative;display:inline-block;max-width:100%;border:1px solid #ccc}\n"
    ".stage img{display:block;max-width:100%}\n"
    ".stage img.over{position:absolute;left:0;top:0;width:100%;height:100%}\n"
    ".stage .bar{position:absolute;top:0;bottom:0;left:50%;width:2px;margin-left:-1px;background:#d00;"
    "pointer-events:none}\n"
    ".ctl{margin:4px 0}.ctl input[type=range]{width:min(400px,60vw);vertical-align:middle}\n"
    ".msg,.hint{font-family:monospace;font-size:12px;color:#555}\n";

/* Each compare view: the slider moves the swipe line (actual right of it)
 * or, in onion-skin mode, the actual's opacity over the baseline. Native
 * radio buttons and range input, so Tab and the arrow keys work. */
const char regress_page_js[] =
    "function vbiShow(c){\n"
    "  var v=c.querySelector('input[type=range]').value,on=c.querySelector('input[value=onion]').checked;\n"
    "  var o=c.querySelector('img.over'),b=c.querySelector('.bar'),h=c.querySelector('.hint');\n"
    "  if(on){o.style.clipPath='none';o.style.opacity=v/100;b.style.display='none';\n"
    "    h.textContent='onion skin: actual at '+v+' % over the baseline';}\n"
    "  else{o.style.opacity=1;o.style.clipPath='inset(0 0 0 '+v+'%)';b.style.display='';b.style.left=v+'%';\n"
    "    h.textContent='swipe: baseline left of the line, actual right of it';}}\n"
    "document.querySelectorAll('.cmp').forEach(function(c){\n"
    "  var fig=c.parentNode.querySelectorAll('.row img.full'),u=c.querySelector('img.under'),o=c.querySelector('img.over');\n"
    "  if(!u.dataset.src&&fig.length>1){u.src=fig[0].src;o.src=fig[1].src;}\n"
    "  c.addEventListener('input',function(){vbiShow(c);});c.addEventListener('change',function(){vbiShow(c);});\n"
    "  vbiShow(c);});\n"
    "document.querySelectorAll('details.lazy').forEach(function(d){\n"
    "  d.addEventListener('toggle',function(){if(d.open)d.querySelectorAll('img[data-src]').forEach(function(i){\n"
    "    if(!i.getAttribute('src'))i.src=i.dataset.src;});});});\n";
