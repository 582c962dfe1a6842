/* report.html: one file that opens offline. Every figure and frame is a
 * base64 data URI, the style and the player script are inline, and nothing
 * refers to anything outside the file (no scheme, no "//" at all, so the
 * script's comments are block comments). Text from case files is escaped. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "report/report_internal.h"
#include "common/decimal.h"
#include "sweep/sweep_internal.h"
#include "vbi/io.h"

/* The HTML apart from the frames stays well under this (tables and text). */
#define TEXT_ALLOWANCE (512 * 1024)

static const char STYLE[] =
    "body{font-family:'DejaVu Sans',Helvetica,Arial,sans-serif;color:#222;max-width:1120px;margin:0 auto;"
    "padding:0 24px 64px;line-height:1.45;font-size:15px}"
    "h1{font-size:26px;margin:28px 0 4px}h2{font-size:21px;margin-top:40px;border-bottom:1px solid #ccc;"
    "padding-bottom:4px}h3{font-size:17px;margin-top:30px}"
    "table{border-collapse:collapse;margin:10px 0 18px;font-size:13.5px}"
    "th,td{border:1px solid #d0d0d0;padding:3px 8px;vertical-align:top}th{background:#f2f2f2;text-align:left}"
    "td.n{text-align:right;font-variant-numeric:tabular-nums;white-space:nowrap}td.run{white-space:nowrap}"
    "figure{margin:12px 0 20px}figure img{width:100%;height:auto;border:1px solid #e2e2e2}"
    "figcaption{font-size:13.5px;color:#444;margin-top:4px}"
    ".desc{white-space:pre-wrap;font-size:13.5px;background:#fafafa;border-left:3px solid #ccc;padding:6px 10px}"
    ".v-holds{background:#d8f0dc}.v-partly{background:#fbf0c8}.v-fails{background:#f6d5d2}.v-untested{background:#eee}"
    ".verdict{font-weight:bold;white-space:nowrap}.muted{color:#666;font-size:13px}"
    ".player{border:1px solid #ccc;padding:10px;margin:12px 0}.player .stage img{max-width:100%;height:auto;display:block;margin:0 auto}"
    ".controls{display:flex;gap:10px;align-items:center;margin:8px 0;flex-wrap:wrap}"
    ".controls input[type=range]{flex:1;min-width:200px}.readout{font-variant-numeric:tabular-nums;min-width:170px}"
    ".plotbox{position:relative}.plotbox img{width:100%;height:auto;display:block}"
    ".cursor{position:absolute;width:2px;margin-left:-1px;background:#c4282c;pointer-events:none}"
    "nav a{margin-right:14px}code{background:#f4f4f4;padding:0 3px}";

/* The player: play/pause, slider, speed and arrow keys; the cursor on the
 * deflection plot follows the frame. data-frame on the player root says
 * which frame shows (the browser test reads it). */
static const char SCRIPT[] =
    "(function(){'use strict';\n"
    "window.addEventListener('error',function(e){document.documentElement.setAttribute('data-js-error',String(e.message));});\n"
    "function setup(root){\n"
    " var frames=JSON.parse(root.querySelector('script.frames').textContent);\n"
    " var xs=JSON.parse(root.querySelector('script.cursor-x').textContent);\n"
    " var img=root.querySelector('.stage img'),slider=root.querySelector('input.slider');\n"
    " var button=root.querySelector('button.play'),speed=root.querySelector('select.speed');\n"
    " var readout=root.querySelector('.readout'),cursor=root.querySelector('.cursor');\n"
    " var dt=parseFloat(root.getAttribute('data-dt')),interval=parseFloat(root.getAttribute('data-interval'));\n"
    " var xlo=parseFloat(root.getAttribute('data-x-lo')),xhi=parseFloat(root.getAttribute('data-x-hi'));\n"
    " var al=parseFloat(root.getAttribute('data-area-left')),aw=parseFloat(root.getAttribute('data-area-width'));\n"
    " var at=parseFloat(root.getAttribute('data-area-top')),ah=parseFloat(root.getAttribute('data-area-height'));\n"
    " var i=0,timer=null;\n"
    " slider.max=String(frames.length-1);\n"
    " if(cursor){cursor.style.top=(100*at)+'%';cursor.style.height=(100*ah)+'%';}\n"
    " function show(k){i=(k+frames.length)%frames.length;img.src=frames[i];slider.value=String(i);\n"
    "  var t=i*dt;readout.textContent='t = '+t.toFixed(2)+' s   frame '+(i+1)+' / '+frames.length;\n"
    "  if(cursor){var f=Math.min(Math.max((xs[i]-xlo)/(xhi-xlo),0),1);cursor.style.left=(100*(al+f*aw))+'%';}\n"
    "  root.setAttribute('data-frame',String(i));}\n"
    " function tick(){show(i+1);timer=setTimeout(tick,interval/parseFloat(speed.value));}\n"
    " function play(){if(timer===null){button.textContent='Pause';timer=setTimeout(tick,interval/parseFloat(speed.value));}}\n"
    " function pause(){if(timer!==null){clearTimeout(timer);timer=null;}button.textContent='Play';}\n"
    " button.addEventListener('click',function(){if(timer===null)play();else pause();});\n"
    " slider.addEventListener('input',function(){pause();show(parseInt(slider.value,10));});\n"
    " root.player={show:show,play:play,pause:pause,step:function(d){pause();show(i+d);},playing:function(){return timer!==null;}};\n"
    " show(0);\n"
    " if(location.hash.indexOf('autoplay')>=0)play();\n"
    "}\n"
    "var players=document.querySelectorAll('.player');\n"
    "for(var k=0;k<players.length;k++)setup(players[k]);\n"
    "document.addEventListener('keydown',function(e){\n"
    " var tag=e.target&&e.target.tagName;if(tag==='SELECT'||tag==='TEXTAREA'||!players.length)return;\n"
    " var p=players[0].player;\n"
    " if(e.key==='ArrowRight'){p.step(1);e.preventDefault();}\n"
    " else if(e.key==='ArrowLeft'){p.step(-1);e.preventDefault();}\n"
    " else if(e.key===' '&&tag!=='BUTTON'){if(p.playing())p.pause();else p.play();e.preventDefault();}\n"
    "});\n"
    "})();\n";

/* ---- writing helpers ---------------------------------------------------- */

static void esc(FILE *f, const char *s)
{
    for (; s && *s; s++) {
        switch (*s) {
        case '&': fputs("&amp;", f); break;
        case '<': fputs("&lt;", f); break;
        case '>': fputs("&gt;", f); break;
        case '"': fputs("&quot;", f); break;
        case '\'': fputs("&#39;", f); break;
        default: fputc(*s, f);
        }
    }
}

static void b64(FILE *f, const unsigned char *p, size_t n)
{
    static const char A[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    char out[4];
    for (size_t i = 0; i < n; i += 3) {
        unsigned v = (unsigned)p[i] << 16;
        if (i + 1 < n) v |= (unsigned)p[i + 1] << 8;
        if (i + 2 < n) v |= p[i + 2];
        out[0] = A[(v >> 18) & 63];
        out[1] = A[(v >> 12) & 63];
        out[2] = i + 1 < n ? A[(v >> 6) & 63] : '=';
        out[3] = i + 2 < n ? A[v & 63] : '=';
        fwrite(out, 1, 4, f);
    }
}

static size_t b64_size(size_t n)
{
    return (n + 2) / 3 * 4;
}

/* A figure's PNG as an <img> with a data URI, at its size in CSS pixels. */
static void png_img(FILE *f, const report_png *png, const vbi_figure_layout *l, int scale, const char *alt)
{
    fputs("<img src=\"data:image/png;base64,", f);
    b64(f, png->bytes, png->size);
    fprintf(f, "\" width=\"%d\" height=\"%d\" alt=\"", l->width / scale, l->height / scale);
    esc(f, alt);
    fputs("\">", f);
}

/* A number with a true minus sign, as the figures print them. */
static void num(FILE *f, const char *fmt, double v)
{
    char buf[64];
    snprintf(buf, sizeof buf, fmt, v);
    if (buf[0] == '-') fprintf(f, "\xe2\x88\x92%s", buf + 1);
    else fputs(buf, f);
}

/* ---- sections ------------------------------------------------------------ */

/* The paper's claims are shown when some run is of the paper's model (a
 * report of other vehicles or roads has no evidence for or against them). */
static bool any_claim_tested(const report_doc *d)
{
    return d->claim_runs > 0;
}

/* True when some run is not one half car on a smooth road. */
static bool any_other_model(const report_doc *d)
{
    for (int s = 0; s < d->n_studies; s++)
        for (int r = 0; r < d->studies[s].n_runs; r++) {
            const vbi_case *c = &d->studies[s].runs[r].c;
            if (vbi_study_run_per_wheel(c) || c->road.profile != VBI_ROAD_SMOOTH) return true;
        }
    return false;
}

static void head(FILE *f, const report_doc *d)
{
    fputs("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
          "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>vbi report: ", f);
    esc(f, d->input);
    fprintf(f, "</title>\n<style>%s</style>\n</head>\n<body>\n", STYLE);
    fputs("<h1>Vehicle-bridge interaction at uniformly variable speed</h1>\n<p class=\"muted\">vbi report of <code>", f);
    esc(f, d->input);
    fputs("</code>", f);
    if (d->command) { fputs(", made by <code>", f); esc(f, d->command); fputs("</code>", f); }
    fputs(". Model: MODEL.md (planar half vehicle, modal beam; the paper is Li, Chen, Mao, Qian, "
          "Nonlinear Engineering 2016, DOI 10.1515/nleng-2016-0007)", f);
    if (any_other_model(d))
        fputs(", with the vehicles and roads the cases set (half car, quarter car, sprung mass or moving "
              "force, one or several; smooth or profiled roads: README.md, \"Case files\")", f);
    fputs(". Deflections are downward positive.</p>\n<nav>", f);
    if (d->n_studies > 0)
        fputs("<a href=\"#parameters\">Parameters</a><a href=\"#frequencies\">Natural frequencies</a>"
              "<a href=\"#studies\">Studies</a>", f);
    if (d->n_sweeps > 0) fputs("<a href=\"#sweeps\">Sweeps</a>", f);
    if (any_claim_tested(d)) fputs("<a href=\"#claims\">Claims</a>", f);
    bool any_anim = false;
    for (int i = 0; i < d->n_studies; i++) any_anim |= d->animations[i].n_frames > 0;
    if (any_anim) fputs("<a href=\"#animation\">Animation</a>", f);
    fputs("<a href=\"#method\">Method</a></nav>\n", f);
}

/* Every case key with the values the report's runs use (several when runs differ). */
/* Unit and meaning of "section.key" or "vehicle.NAME.key" (a [vehicle] or
 * [motion] key's); false for the study's own keys and the title. */
static bool key_doc(const char *key, const char **unit, const char **help)
{
    const char *last = strrchr(key, '.') + 1;
    bool named = strchr(key, '.') != last - 1;
    const char *section, *name;
    for (int k = 0; vbi_case_key_info(k, &section, &name, unit, help); k++) {
        if (strcmp(name, last) != 0) continue;
        if (named ? strcmp(section, "vehicle") == 0 || strcmp(section, "motion") == 0
                  : strncmp(key, section, strlen(section)) == 0 && key[strlen(section)] == '.')
            return strcmp(section, "study") != 0 && strcmp(name, "title") != 0;
    }
    return false;
}

static void parameters(FILE *f, const report_doc *d)
{
    fputs("<h2 id=\"parameters\">Case parameters</h2>\n<p>Every key of the cases, with all the values "
          "the runs of this report use (a study's own keys are listed with its figure).</p>\n"
          "<table><tr><th>key</th><th>value</th><th>unit</th><th>meaning</th></tr>\n", f);
    char key[96];
    const vbi_case *first = &d->studies[0].runs[0].c;
    for (int k = 0; vbi_case_key_at(first, k, key, sizeof key); k++) {
        const char *unit = "", *help = "";
        if (!key_doc(key, &unit, &help)) continue; /* shown with each study */
        char values[8][128];
        int n_values = 0;
        bool more = false;
        for (int s = 0; s < d->n_studies; s++)
            for (int r = 0; r < d->studies[s].n_runs; r++) {
                char v[128];
                if (vbi_case_get(&d->studies[s].runs[r].c, key, v, sizeof v)) continue;
                bool seen = false;
                for (int i = 0; i < n_values; i++) seen |= strcmp(values[i], v) == 0;
                if (seen) continue;
                if (n_values == 8) { more = true; continue; }
                snprintf(values[n_values++], sizeof values[0], "%s", v);
            }
        fputs("<tr><td><code>", f);
        esc(f, key);
        fputs("</code></td><td>", f);
        for (int i = 0; i < n_values; i++) { if (i) fputs(", ", f); esc(f, values[i]); }
        if (more) fputs(", \xe2\x80\xa6", f);
        fputs("</td><td>", f);
        esc(f, unit);
        fputs("</td><td>", f);
        esc(f, help);
        fputs("</td></tr>\n", f);
    }
    fputs("</table>\n", f);
}

static void frequencies(FILE *f, const report_doc *d)
{
    fputs("<h2 id=\"frequencies\">Natural frequencies</h2>\n", f);
    vbi_model m = {0};
    char err[VBI_ERRMSG_SIZE];
    if (vbi_model_init(&m, &d->studies[0].runs[0].c, err, sizeof err)) {
        vbi_model_free(&m);
        fputs("<p>(no model)</p>\n", f);
        return;
    }
    vbi_model_free(&m); /* only its frequencies are needed below */
    fputs("<p>Of the simply supported beam, &omega;<sub>n</sub> = (n&pi;/L)&sup2;&radic;(EI/m), for the bridge of ", f);
    esc(f, d->studies[0].path);
    fputs(":</p>\n<table><tr><th>mode n</th><th>&omega;<sub>n</sub> (rad/s)</th><th>f<sub>n</sub> (Hz)</th>"
          "<th>period T<sub>n</sub> (s)</th></tr>\n", f);
    for (int n = 0; n < m.modes && n < 20; n++) {
        fprintf(f, "<tr><td class=\"n\">%d</td><td class=\"n\">%.4f</td><td class=\"n\">%.4f</td><td class=\"n\">%.4f</td></tr>\n",
                n + 1, m.omega[n], m.omega[n] / (2 * M_PI), 2 * M_PI / m.omega[n]);
    }
    fputs("</table>\n", f);
    if (m.modes > 20) fprintf(f, "<p class=\"muted\">(%d modes; the first 20 shown.)</p>\n", m.modes);
    bool differ = false;
    for (int s = 0; s < d->n_studies; s++)
        for (int r = 0; r < d->studies[s].n_runs; r++)
            differ |= fabs(d->studies[s].runs[r].omega1 - m.omega[0]) > 1e-12 * m.omega[0];
    if (!differ) { fputs("<p>Every run of this report has this bridge.</p>\n", f); return; }
    fputs("<p>Runs differ in their bridge; the fundamental frequency of each:</p><ul>\n", f);
    for (int s = 0; s < d->n_studies; s++)
        for (int r = 0; r < d->studies[s].n_runs; r++) {
            char label[160];
            report_run_label(&d->studies[s], &d->studies[s].runs[r], label, sizeof label);
            fputs("<li>", f);
            esc(f, d->studies[s].id);
            fputs(", ", f);
            esc(f, label);
            fprintf(f, ": f<sub>1</sub> = %.4f Hz</li>\n", d->studies[s].runs[r].omega1 / (2 * M_PI));
        }
    fputs("</ul>\n", f);
}

static void summary_table(FILE *f, const vbi_study *s)
{
    /* the lead half car's two axles, unless every run is drawn wheel by wheel */
    bool axles = false;
    for (int i = 0; i < s->n_runs; i++) axles |= s->runs[i].n_wheels == 0;
    fputs("<table><tr><th>run</th><th>peak w (mm)</th><th>t of peak (s)</th><th>x<sub>f</sub> at peak (m)</th>"
          "<th>static w (mm)</th><th>DAF</th>", f);
    if (axles) fputs("<th>min P<sub>rear</sub> (kN)</th><th>min P<sub>front</sub> (kN)</th>", f);
    fputs("<th>stop time (s)</th><th>run ends (s)</th><th>lift-off</th></tr>\n", f);
    for (int i = 0; i < s->n_runs; i++) {
        const vbi_study_run *r = &s->runs[i];
        const vbi_run_result *x = &r->result;
        char label[160], err[VBI_ERRMSG_SIZE];
        report_run_label(s, r, label, sizeof label);
        vbi_model m;
        double xf = NAN;
        if (!vbi_model_init(&m, &r->c, err, sizeof err)) xf = vbi_model_kinematics(&m, x->t_at_max).x[VBI_FRONT];
        vbi_model_free(&m);
        fputs("<tr><td class=\"run\">", f);
        esc(f, label);
        fputs("</td><td class=\"n\">", f);
        num(f, "%.3f", 1e3 * x->w_mid_max);
        fputs("</td><td class=\"n\">", f);
        num(f, "%.3f", x->t_at_max);
        fputs("</td><td class=\"n\">", f);
        num(f, "%.2f", xf);
        fputs("</td><td class=\"n\">", f);
        num(f, "%.3f", 1e3 * x->w_static_max);
        fputs("</td><td class=\"n\">", f);
        num(f, "%.4f", x->daf);
        fputs("</td><td class=\"n\">", f);
        if (axles && r->n_wheels > 0) fputs("&mdash;</td><td class=\"n\">&mdash;</td><td class=\"n\">", f);
        else if (axles) {
            num(f, "%.2f", 1e-3 * x->contact_force_min[VBI_REAR]);
            fputs("</td><td class=\"n\">", f);
            num(f, "%.2f", 1e-3 * x->contact_force_min[VBI_FRONT]);
            fputs("</td><td class=\"n\">", f);
        }
        if (isfinite(x->t_stop)) num(f, "%.3f", x->t_stop);
        else fputs("&mdash;", f);
        fputs("</td><td class=\"n\">", f);
        num(f, "%.3f", x->t_end);
        fprintf(f, "</td><td>%s</td></tr>\n", x->lift_off ? "<b>yes</b>" : "no");
    }
    fputs("</table>\n", f);
}

/* Every wheel's smallest contact force and its lift-off, for the runs drawn wheel by wheel. */
static void wheel_table(FILE *f, const vbi_study *s)
{
    fputs("<table class=\"wheels\"><tr><th>run</th><th>wheel</th><th>min P (kN)</th><th>t of min P (s)</th>"
          "<th>lift-off</th></tr>\n", f);
    for (int i = 0; i < s->n_runs; i++) {
        const vbi_study_run *r = &s->runs[i];
        char label[160];
        report_run_label(s, r, label, sizeof label);
        for (int j = 0; j < r->n_wheels && j < r->result.n_wheels; j++) {
            fputs("<tr><td class=\"run\">", f);
            esc(f, label);
            fputs("</td><td>", f);
            esc(f, r->wheel_name[j]);
            fputs("</td><td class=\"n\">", f);
            num(f, "%.2f", 1e-3 * r->result.wheel_force_min[j]);
            fputs("</td><td class=\"n\">", f);
            num(f, "%.3f", r->result.t_wheel_force_min[j]);
            fputs("</td><td>", f);
            if (isfinite(r->result.t_lift_off[j])) {
                fputs("<b>yes</b>, from t = ", f);
                num(f, "%.3f", r->result.t_lift_off[j]);
                fputs(" s", f);
            } else {
                fputs("no", f);
            }
            fputs("</td></tr>\n", f);
        }
    }
    fputs("</table>\n", f);
}

/* Each run against each column of the study's reference. */
static void reference_table(FILE *f, const report_doc *d, int i)
{
    const vbi_study *s = &d->studies[i];
    const vbi_reference *ref = s->reference;
    fprintf(f, "<table class=\"reference\"><tr><th>run</th>"
               "<th>reference</th><th>our peak w (mm)</th><th>its peak w (mm)</th><th>peak difference</th>"
               "<th>largest gap</th><th>compared over t (s)</th><th>points</th></tr>\n");
    for (int r = 0; r < s->n_runs; r++) {
        char label[160];
        report_run_label(s, &s->runs[r], label, sizeof label);
        for (int j = 0; j < ref->n_columns; j++) {
            report_gap g;
            report_reference_compare(&s->runs[r], ref, j, &g);
            fputs("<tr><td class=\"run\">", f);
            esc(f, label);
            fputs("</td><td>", f);
            esc(f, ref->label[j]);
            fputs("</td><td class=\"n\">", f);
            num(f, "%.4f", 1e3 * g.peak_ours);
            fputs("</td><td class=\"n\">", f);
            num(f, "%.4f", 1e3 * g.peak_ref);
            fputs("</td><td class=\"n\" data-peak-difference=\"", f);
            fprintf(f, "%.6g\">", g.peak_diff);
            if (isfinite(g.peak_diff)) { num(f, "%+.3f", 100 * g.peak_diff); fputs(" %", f); }
            else fputs("&mdash;", f);
            fprintf(f, "</td><td class=\"n\" data-gap=\"%.6g\">", g.max_gap);
            if (isfinite(g.max_gap)) { num(f, "%.3f", 100 * g.max_gap); fputs(" %", f); }
            else fputs("&mdash;", f);
            fputs("</td><td class=\"n\">", f);
            if (g.points > 0) {
                num(f, "%.3f", g.t_from);
                fputs(" to ", f);
                num(f, "%.3f", g.t_to);
            } else {
                fputs("no common times", f);
            }
            fprintf(f, "</td><td class=\"n\">%ld</td></tr>\n", g.points);
        }
    }
    fputs("</table>\n<p class=\"muted\">Reference <code>", f);
    esc(f, ref->path);
    fprintf(f, "</code>, drawn dashed in the deflection figure. Peak difference = (our peak &minus; its peak) / its peak, "
               "our peak being the run's largest mid-span deflection located between steps, its the largest value "
               "in its column. Largest gap = max |ours &minus; reference| / max |reference| over the reference's "
               "times inside the run, ours interpolated linearly between the run's samples (every %g s). "
               "These numbers are in <a href=\"data/%s.reference.csv\">data/%s.reference.csv</a>.",
            s->runs[0].c.output.step, s->id, s->id);
    if (ref->comment) fputs(" The reference file says:</p>\n<div class=\"desc\">", f);
    else fputs("</p>\n", f);
    if (ref->comment) { esc(f, ref->comment); fputs("</div>\n", f); }
}

/* The study's extra figures of one kind (extra_figures.c), with captions. */
static void extra_figures(FILE *f, const report_doc *d, int i, report_extra_kind kind)
{
    static const char *const alt[] = {"difference from the reference", "road profile", "contact forces"};
    const vbi_study *s = &d->studies[i];
    const report_extras *e = &d->extras[i];
    bool wheels = false;
    for (int k = 0; k < e->n; k++) {
        const report_extra *x = &e->fig[k];
        if (x->kind != kind) continue;
        bool road = x->kind == REPORT_EXTRA_ROAD;
        if (x->kind == REPORT_EXTRA_WHEELS && !wheels) {
            wheels = true;
            fputs("<h4>Contact forces</h4>\n", f);
        }
        fputs("<figure data-figure=\"", f);
        esc(f, x->id);
        fputs("\">", f);
        png_img(f, &x->png, &x->layout, s->base.figure.scale, alt[x->kind]);
        if (x->kind == REPORT_EXTRA_DIFFERENCE) {
            int pairs = s->n_runs * s->reference->n_columns;
            fputs("<figcaption>Our mid-span deflection minus each reference column, in % of the column's largest "
                  "|w| over the times compared: ours interpolated linearly at the reference's times inside the "
                  "run", f);
            if (x->n_pairs < pairs)
                fprintf(f, " (the first %d of the %d pairs of run and column, run by run)", x->n_pairs, pairs);
        } else if (road) {
            fputs("<figcaption>Road surface z<sub>road</sub> under the wheels against position x, downward positive "
                  "like every displacement (a rise of the road is negative), over the stretch the wheels travel: "
                  "the approach roads and the span; the dashed lines are the supports x = 0 and x = L", f);
        } else {
            char label[160];
            report_run_label(s, &s->runs[x->run], label, sizeof label);
            fputs("<figcaption>Contact force P of every wheel against time, ", f);
            esc(f, label);
            if (x->n_wheels < s->runs[x->run].n_wheels)
                fprintf(f, " (wheels %d to %d of %d)", x->first_wheel + 1, x->first_wheel + x->n_wheels,
                        s->runs[x->run].n_wheels);
            fputs("; P = W + tyre force &minus; traction &middot; deck slope, negative P is lift-off", f);
        }
        fputs(". Samples in <a href=\"", f);
        esc(f, x->data_file);
        fputs("\">", f);
        esc(f, x->data_file);
        fputs("</a>.</figcaption></figure>\n", f);
    }
    if (wheels) wheel_table(f, s);
}

static void reference_section(FILE *f, const report_doc *d, int i)
{
    fprintf(f, "<h4 id=\"reference-%s\">Against the reference</h4>\n", d->studies[i].id);
    extra_figures(f, d, i, REPORT_EXTRA_DIFFERENCE);
    reference_table(f, d, i);
}

/* Study i's deflection figure. */
static void figure_img(FILE *f, const report_doc *d, int i)
{
    const vbi_study *s = &d->studies[i];
    png_img(f, &d->figures[i].png, &d->figures[i].layout, s->base.figure.scale,
            s->base.study.title[0] ? s->base.study.title : s->base.title);
}

static void study_caption(FILE *f, const report_doc *d, int i)
{
    const vbi_study *s = &d->studies[i];
    fputs("<figcaption>Mid-span deflection against ", f);
    fputs(d->figures[i].time_axis ? "time" : "front-axle position", f);
    if (s->varies) {
        fputs(", one curve per value of <code>", f);
        esc(f, s->base.study.vary);
        fputs("</code> (", f);
        esc(f, s->base.study.values);
        fputs(")", f);
    }
    if (s->reference) {
        fputs(", with the columns of the reference <code>", f);
        esc(f, s->reference->path);
        fputs("</code> as dashed curves", f);
        if (!d->figures[i].time_axis) fputs(", placed by the first run's front-axle position at their times", f);
    }
    fputs(". Source <code>", f);
    esc(f, s->path);
    fputs("</code>; samples in <a href=\"", f);
    esc(f, d->figures[i].data_file);
    fputs("\">", f);
    esc(f, d->figures[i].data_file);
    fputs("</a>.</figcaption>", f);
}

static void studies(FILE *f, const report_doc *d)
{
    if (d->n_studies == 0) return;
    fputs("<h2 id=\"studies\">Studies</h2>\n", f);
    for (int i = 0; i < d->n_studies; i++) {
        const vbi_study *s = &d->studies[i];
        fprintf(f, "<section id=\"study-%s\">\n<h3>", s->id);
        esc(f, s->base.study.title[0] ? s->base.study.title : s->base.title);
        fputs("</h3>\n", f);
        if (s->description) { fputs("<div class=\"desc\">", f); esc(f, s->description); fputs("</div>\n", f); }
        fprintf(f, "<figure data-figure=\"%s\">", s->id);
        figure_img(f, d, i);
        study_caption(f, d, i);
        fputs("</figure>\n", f);
        summary_table(f, s);
        if (s->reference) reference_section(f, d, i);
        extra_figures(f, d, i, REPORT_EXTRA_ROAD);
        extra_figures(f, d, i, REPORT_EXTRA_WHEELS);
        fputs("</section>\n", f);
    }
}

/* ---- sweeps ----------------------------------------------------------- */

static void sweep_figure(FILE *f, const report_sweep *s, const report_png *png, const vbi_figure_layout *l,
                         const char *kind, const char *alt)
{
    int scale = s->scale > 0 ? s->scale : 1;
    /* where the data landed in the PNG's pixels, for readers that overlay or check it */
    fprintf(f, "<figure data-figure=\"%s-%s\" data-area=\"%.2f %.2f %.2f %.2f\" data-range=\"%.9g %.9g %.9g %.9g\"",
            s->id, kind, l->area_x, l->area_y, l->area_w, l->area_h, l->x_lo, l->x_hi, l->y_lo, l->y_hi);
    if (l->bar_w > 0)
        fprintf(f, " data-bar=\"%.2f %.2f %.2f %.2f\" data-z=\"%.9g %.9g\"", l->bar_x, l->bar_y, l->bar_w, l->bar_h,
                l->z_lo, l->z_hi);
    fputc('>', f);
    png_img(f, png, l, scale, alt);
}

/* Keys, ranges, runs and failures: what the sweep was. */
static void sweep_definition(FILE *f, const report_sweep *s)
{
    fputs("<table><tr><th>swept key</th><th>from</th><th>to</th><th>values</th><th>unit</th></tr>\n", f);
    for (int k = 0; k < s->n_keys; k++) {
        fputs("<tr><td><code>", f);
        esc(f, s->keys[k]);
        fputs("</code></td><td class=\"n\">", f);
        num(f, "%.6g", s->key_lo[k]);
        fputs("</td><td class=\"n\">", f);
        num(f, "%.6g", s->key_hi[k]);
        fprintf(f, "</td><td class=\"n\">%ld</td><td>", s->key_count[k]);
        esc(f, report_key_unit(s->keys[k]));
        fputs("</td></tr>\n", f);
    }
    fprintf(f, "</table>\n<p data-sweep-runs=\"%ld\" data-sweep-failed=\"%ld\">%ld runs, %ld failed "
               "(grey cells in the map). Worst case: <b class=\"worst\">", s->rows, s->failed, s->rows, s->failed);
    esc(f, s->worst_label);
    fprintf(f, "</b> (run %ld).", s->grid.worst_run);
    if (s->grid.folded_keys > 0)
        fprintf(f, " The sweep has %d more swept key%s: the figures show, for each (%s, %s), the largest DAF "
                   "over %s.", s->grid.folded_keys, s->grid.folded_keys > 1 ? "s" : "", report_key_name(s->grid.key_x),
                report_key_name(s->grid.key_y), s->grid.folded_keys > 1 ? "them" : "it");
    fputs("</p>\n", f);
}

/* The rows of the largest DAFs, every column of the CSV. */
static void sweep_worst_table(FILE *f, const report_sweep *s)
{
    char field[256];
    fprintf(f, "<p>The %d runs of largest DAF:</p>\n<table class=\"worst-runs\"><tr>", s->n_worst);
    for (int i = 0; sweep_field(s->header, i, field, sizeof field); i++) { fputs("<th>", f); esc(f, field); fputs("</th>", f); }
    fputs("</tr>\n", f);
    for (int r = 0; r < s->n_worst; r++) {
        fputs("<tr>", f);
        for (int i = 0; sweep_field(s->worst[r], i, field, sizeof field); i++) {
            char *end;
            double v = vbi_strtod_decimal(field, &end);
            bool number = end != field && *end == '\0';
            /* numbers right-aligned, to 6 digits, with a true minus; the rest as text */
            fputs(number ? "<td class=\"n\">" : "<td>", f);
            if (number) num(f, "%.6g", v);
            else esc(f, field);
            fputs("</td>", f);
        }
        fputs("</tr>\n", f);
    }
    fputs("</table>\n", f);
}

static void sweeps(FILE *f, const report_doc *d)
{
    if (d->n_sweeps == 0) return;
    fputs("<h2 id=\"sweeps\">Sweeps</h2>\n", f);
    for (int i = 0; i < d->n_sweeps; i++) {
        const report_sweep *s = &d->sweeps[i];
        fprintf(f, "<section id=\"sweep-%s\">\n<h3>", s->id);
        esc(f, s->title);
        fputs("</h3>\n<p class=\"muted\">Source <code>", f);
        esc(f, s->source);
        fputs("</code>; every run in <a href=\"", f);
        esc(f, s->data_file);
        fputs("\">", f);
        esc(f, s->data_file);
        fputs("</a>.</p>\n", f);
        sweep_definition(f, s);
        if (s->grid.ny > 1) {
            sweep_figure(f, s, &s->map_png, &s->map_layout, "daf-map", "DAF map");
            fputs("<figcaption>DAF (peak mid-span deflection over the static peak) over ", f);
            esc(f, s->grid.key_x);
            fputs(" and ", f);
            esc(f, s->grid.key_y);
            fputs(", one cell per run, in viridis; the ring marks the worst case.</figcaption></figure>\n", f);
        }
        sweep_figure(f, s, &s->curve_png, &s->curve_layout, "daf-speed", "DAF against speed");
        fputs("<figcaption>DAF against ", f);
        esc(f, s->grid.key_x);
        if (s->grid.key_y[0]) {
            fputs(", one curve per value of ", f);
            esc(f, s->grid.key_y);
            if (s->curve_note[0]) { fputs(" (", f); esc(f, s->curve_note); fputs(")", f); }
        }
        fputs(".</figcaption></figure>\n", f);
        sweep_worst_table(f, s);
        fputs("</section>\n", f);
    }
}

static void claims(FILE *f, const report_doc *d)
{
    fputs("<h2 id=\"claims\">The paper's claims</h2>\n<p>Each claim of the paper (MODEL.md C1&ndash;C4) is judged "
          "from the peaks computed in this report by the rule shown with it. The rules are fixed in vbi "
          "(src/report/claims.c), read only the numbers, and are not tuned to any answer: a claim may "
          "well not hold. The peak of a run is its largest mid-span deflection from t = 0 to the end of "
          "the run (see Method). Claims with no runs of the values they name are marked not tested.</p>\n"
          "<table><tr><th>claim</th><th>statement</th><th>verdict</th><th>numbers</th><th>rule</th></tr>\n", f);
    static const char *cls[] = {"untested", "holds", "partly", "fails"};
    for (int i = 0; i < VBI_CLAIMS; i++) {
        const vbi_claim *c = &d->claims[i];
        fprintf(f, "<tr><td><b>%s</b></td><td>", c->id);
        esc(f, c->statement);
        fprintf(f, "</td><td class=\"verdict v-%s\" data-claim=\"%s\">%s</td><td>", cls[c->verdict], c->id,
                vbi_verdict_name(c->verdict));
        esc(f, c->evidence);
        fputs("</td><td class=\"muted\">", f);
        esc(f, c->rule);
        fputs("</td></tr>\n", f);
    }
    fputs("</table>\n", f);
}

/* How many frames to skip so the animations fit the size budget: the
 * smallest stride that fits, 0 if not even one frame each does. */
static long frame_stride(const report_doc *d, size_t fixed)
{
    size_t budget = d->max_bytes > fixed ? d->max_bytes - fixed : 0;
    long max_frames = 0;
    for (int i = 0; i < d->n_studies; i++)
        if (d->animations[i].n_frames > max_frames) max_frames = d->animations[i].n_frames;
    for (long stride = 1; stride <= max_frames; stride++) {
        size_t used = 0;
        for (int i = 0; i < d->n_studies; i++) {
            const report_animation *a = &d->animations[i];
            for (long k = 0; k < a->n_frames; k += stride) used += b64_size(a->frames[k].size) + 4;
        }
        if (used <= budget) return stride;
    }
    return 0;
}

/* Where the plot's cursor stands at each embedded frame: the frame's time,
 * or the front axle's position when the figure is drawn against it. */
static void cursor_positions(FILE *f, const report_doc *d, int i, long stride)
{
    const report_animation *a = &d->animations[i];
    vbi_model m = {0};
    char err[VBI_ERRMSG_SIZE];
    bool by_position = !d->figures[i].time_axis && !vbi_model_init(&m, &d->studies[i].runs[0].c, err, sizeof err);
    fputs("<script type=\"application/json\" class=\"cursor-x\">[", f);
    for (long k = 0, j = 0; k < a->n_frames; k += stride, j++) {
        double t = (double)k * a->frame_step;
        double x = by_position ? vbi_model_kinematics(&m, t).x[VBI_FRONT] : t;
        fprintf(f, "%s%.6g", j ? "," : "", x);
    }
    fputs("]</script>\n", f);
    vbi_model_free(&m);
}

static void player(FILE *f, const report_doc *d, int i, long stride, long *embedded)
{
    const report_animation *a = &d->animations[i];
    const vbi_figure_layout *l = &d->figures[i].layout;
    const vbi_study *s = &d->studies[i];
    long kept = (a->n_frames + stride - 1) / stride;
    *embedded += kept;
    fprintf(f, "<section id=\"anim-%s\"><h3>", s->id);
    esc(f, s->base.title);
    fputs("</h3>\n", f);
    fprintf(f, "<p>%ld frames of %d&times;%d px, %.3g simulated s apart", kept, a->width, a->height, a->frame_step * (double)stride);
    if (stride > 1)
        fprintf(f, " (every %ld%s of the %ld rendered frames, so that report.html stays within %.0f MB)", stride,
                stride == 2 ? "nd" : stride == 3 ? "rd" : "th", a->n_frames, (double)d->max_bytes / 1e6);
    fprintf(f, "; at 1&times; the animation runs %g simulated s per second. Keys: &larr; &rarr; step, space plays "
               "and pauses.</p>\n", a->frame_step * a->fps);
    fprintf(f, "<div class=\"player\" id=\"player-%s\" data-frame=\"0\" data-dt=\"%.9g\" data-interval=\"%.6g\" "
               "data-x-lo=\"%.9g\" data-x-hi=\"%.9g\" data-area-left=\"%.6f\" data-area-width=\"%.6f\" "
               "data-area-top=\"%.6f\" data-area-height=\"%.6f\">\n",
            s->id, a->frame_step * (double)stride, 1000.0 * (double)stride / a->fps, l->x_lo, l->x_hi,
            l->area_x / l->width, l->area_w / l->width, l->area_y / l->height, l->area_h / l->height);
    fprintf(f, "<div class=\"stage\"><img alt=\"animation frame\" width=\"%d\" height=\"%d\"></div>\n", a->width, a->height);
    fputs("<div class=\"controls\">"
          "<button class=\"play\" type=\"button\">Play</button>"
          "<input class=\"slider\" type=\"range\" min=\"0\" max=\"0\" value=\"0\" step=\"1\" aria-label=\"frame\">"
          "<label>speed <select class=\"speed\"><option value=\"0.25\">0.25&times;</option><option value=\"0.5\">"
          "0.5&times;</option><option value=\"1\" selected>1&times;</option><option value=\"2\">2&times;</option>"
          "<option value=\"4\">4&times;</option></select></label><span class=\"readout\"></span></div>\n", f);
    fputs("<div class=\"plotbox\">", f);
    figure_img(f, d, i);
    fputs("<div class=\"cursor\"></div></div>\n", f);
    cursor_positions(f, d, i, stride);
    fputs("<script type=\"application/json\" class=\"frames\">[", f);
    for (long k = 0, j = 0; k < a->n_frames; k += stride, j++) {
        fputs(j ? ",\n\"data:image/webp;base64," : "\"data:image/webp;base64,", f);
        b64(f, a->frames[k].bytes, a->frames[k].size);
        fputc('"', f);
    }
    fputs("]</script>\n</div>\n</section>\n", f);
}

static vbi_status animations(FILE *f, const report_doc *d, size_t fixed, long *embedded, char *err, size_t errsz)
{
    bool any = false;
    for (int i = 0; i < d->n_studies; i++) any |= d->animations[i].n_frames > 0;
    if (!any) return VBI_OK;
    long stride = frame_stride(d, fixed);
    if (stride == 0)
        return vbi_fail(err, errsz, VBI_ERR_INPUT,
                        "the animation does not fit report.html's %.0f MB budget even with one frame; "
                        "lower render.width/render.height", (double)d->max_bytes / 1e6);
    fputs("<h2 id=\"animation\">Animation</h2>\n", f);
    for (int i = 0; i < d->n_studies; i++) {
        if (d->animations[i].n_frames == 0) continue;
        player(f, d, i, stride, embedded);
    }
    return VBI_OK;
}

static void method(FILE *f, const report_doc *d)
{
    fputs("<h2 id=\"method\">Method</h2>\n<ul>\n"
          "<li>Each run integrates MODEL.md's equations from the vehicle's static equilibrium at the left "
          "support (front axle at x = 0) with the beam at rest, by ARKODE (explicit Runge&ndash;Kutta) or CVODE "
          "as <code>solver.method</code> says, restarting at every axle entry and exit and at the stop.</li>\n"
          "<li>A run ends (unless <code>motion.t_end</code> is set) when the rear axle leaves the span, or, for a "
          "vehicle that stops on the span, three fundamental periods (3&middot;2&pi;/&omega;<sub>1</sub>) after the "
          "stop, so the free vibration about the parked vehicle is seen and counted.</li>\n"
          "<li>Peak w is the largest mid-span deflection over the run, located to solver accuracy between steps; "
          "DAF = peak / static peak, the static peak being the largest mid-span deflection of the exact "
          "Euler&ndash;Bernoulli influence line under the two static axle loads.</li>\n"
          "<li>Contact force P = W + tyre force &minus; traction &middot; deck slope; lift-off means P went "
          "negative (reported, not hidden).</li>\n"
          "<li>Figures are drawn by vbi's own off-screen OpenGL renderer: colours of Okabe &amp; Ito's "
          "colour-blind-safe palette and a distinct dash pattern per curve. Their samples, at "
          "<code>output.step</code>, are in <code>data/</code>.</li>\n", f);
    bool reference = false, road = false, wheels = false;
    for (int i = 0; i < d->n_studies; i++) {
        reference |= d->studies[i].reference != NULL;
        for (int k = 0; k < d->extras[i].n; k++) {
            road |= d->extras[i].fig[k].kind == REPORT_EXTRA_ROAD;
            wheels |= d->extras[i].fig[k].kind == REPORT_EXTRA_WHEELS;
        }
    }
    if (reference)
        fputs("<li>A case's <code>report.reference</code> file holds other mid-span deflection histories (columns "
              "against t): each is drawn dashed with the runs and compared with each run at its own times inside "
              "the run, the run interpolated linearly between its samples; a difference of the peaks is relative "
              "to the reference's peak, a gap to the reference's largest |w| over the times compared.</li>\n", f);
    if (road)
        fputs("<li>A road profile is z<sub>road</sub>(x) as the run evaluates it (<code>[road]</code>), downward "
              "positive, drawn over the whole stretch its wheels travel.</li>\n", f);
    if (wheels)
        fputs("<li>A run of anything but one half car (several vehicles, a convoy, a named vehicle, a one-wheel "
              "model) has the contact force of every wheel drawn and tabled; the lead vehicle's rear and front "
              "columns of the summary are then left out.</li>\n", f);
    if (d->n_sweeps > 0)
        fputs("<li>A sweep's DAF map gives each run a cell centred on its values, coloured by viridis "
              "(perceptually uniform, colour-blind safe, legible in grey) over the range of the sweep's DAFs; "
              "grey cells are runs that failed. The ring marks the largest DAF. The curves of DAF against speed "
              "are rows of the map; a failed run is left out of its curve.</li>\n", f);
    fputs("<li>Nothing in this file refers outside it: images, style and script are inline.</li>\n</ul>\n", f);
}

/* The size of everything but the animation frames, for the budget. */
static size_t fixed_size(const report_doc *d)
{
    size_t n = TEXT_ALLOWANCE;
    for (int i = 0; i < d->n_studies; i++) {
        /* an animated study's figure appears twice: with its study and under the player */
        size_t copies = d->animations[i].n_frames > 0 ? 2 : 1;
        if (d->figures[i].png.size > 0) n += copies * b64_size(d->figures[i].png.size);
        for (int k = 0; k < d->extras[i].n; k++)
            if (d->extras[i].fig[k].png.size > 0) n += b64_size(d->extras[i].fig[k].png.size);
    }
    /* a sweep's figures: at most two PNGs of a few hundred kB */
    n += (size_t)d->n_sweeps * 2 * 1024 * 1024;
    return n;
}

vbi_status report_html_write(const report_doc *d, const char *path, size_t *bytes,
                             long *frames_embedded, char *err, size_t errsz)
{
    *frames_embedded = 0;
    vbi_atomic_file af;
    vbi_status st = vbi_atomic_open(&af, path, err, errsz);
    if (st) return st;
    FILE *f = af.f;
    head(f, d);
    if (d->n_studies > 0) {
        parameters(f, d);
        frequencies(f, d);
    }
    studies(f, d);
    sweeps(f, d);
    if (any_claim_tested(d)) claims(f, d);
    st = animations(f, d, fixed_size(d), frames_embedded, err, errsz);
    if (!st) {
        method(f, d);
        fprintf(f, "<script>%s</script>\n</body>\n</html>\n", SCRIPT);
    }
    long size = ftell(f);
    if (st) { vbi_atomic_abandon(&af); return st; }
    if (size > 0 && (size_t)size > d->max_bytes) {
        vbi_atomic_abandon(&af);
        return vbi_fail(err, errsz, VBI_ERR_INPUT, "report.html would be %.1f MB, over its %.0f MB budget",
                        (double)size / 1e6, (double)d->max_bytes / 1e6);
    }
    *bytes = size > 0 ? (size_t)size : 0;
    return vbi_atomic_commit(&af, err, errsz);
}
