/* The vehicles in side elevation. Geometry of the drawing (wheel radius,
 * spring lengths, body size) is schematic: the model has no such
 * dimensions, only masses, springs and the axle spacing. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "render/vehicle.h"

#define PI 3.14159265358979323846

/* schematic dimensions, m */
#define WHEEL_R 0.42
#define TYRE_LEN 0.55
#define SUSP_LEN 0.8
#define BODY_H 1.25
#define OVERHANG_REAR 1.0
#define OVERHANG_FRONT 1.15
#define QUARTER_HALF_LEN 1.3 /* quarter car body: this far behind and ahead of its axle */
#define PAD_HALF_W 0.3       /* sprung mass: its contact pad */
#define PAD_H 0.14
#define SPRUNG_LEN 1.0       /* its spring, pad to body */
#define SPRUNG_HALF_LEN 0.9
#define SPRUNG_BODY_H 1.0
#define FORCE_LEN 2.2        /* a moving force's arrow */

static const rgba8 INK = {35, 40, 48, 255};
static const rgba8 MUTED = {105, 110, 120, 255};
static const rgba8 BODY = {226, 233, 242, 255};
static const rgba8 WINDOW = {196, 212, 228, 255};
static const rgba8 TYRE = {52, 54, 60, 255};
static const rgba8 RIM = {208, 210, 216, 255};
static const rgba8 SPRING = {30, 34, 40, 255};
static const rgba8 FORCE = {196, 40, 44, 255};
static const rgba8 WHITE = {255, 255, 255, 255};

static float clampf(float x, float lo, float hi) { return x < lo ? lo : x > hi ? hi : x; }

/* One vehicle being drawn. */
typedef struct drawing {
    canvas *cv;
    const text_atlas *ta;
    const scene_view *v;
    const vbi_model *m;
    int index;
    const vbi_model_vehicle *veh;
    const vbi_frame_state *f;
    double e;
    float lw;     /* stroke width */
    double w_max; /* the largest static wheel load: the force arrows' scale */
} drawing;

/* ---- parts ------------------------------------------------------------------ */

/* A coil spring from a to b (px): straight leads, then `coils` zigzags. */
static void draw_spring(canvas *cv, float ax, float ay, float bx, float by, float width, int coils,
                        float lw)
{
    float dx = bx - ax, dy = by - ay, len = sqrtf(dx * dx + dy * dy);
    if (len < 1) return;
    float ux = dx / len, uy = dy / len, nx = -uy, ny = ux;
    float pts[2 * (2 * 16 + 4)];
    int n = 0, zig = 2 * (coils < 16 ? coils : 16);
    float lead = 0.14f * len, body = len - 2 * lead;
    pts[n++] = ax; pts[n++] = ay;
    pts[n++] = ax + ux * lead; pts[n++] = ay + uy * lead;
    for (int i = 0; i < zig; i++) {
        float s = lead + body * ((float)i + 0.5f) / (float)zig, o = (i % 2 ? -0.5f : 0.5f) * width;
        pts[n++] = ax + ux * s + nx * o;
        pts[n++] = ay + uy * s + ny * o;
    }
    pts[n++] = ax + ux * (len - lead); pts[n++] = ay + uy * (len - lead);
    pts[n++] = bx; pts[n++] = by;
    canvas_stroke(cv, pts, n / 2, lw, SPRING, false);
}

/* A dashpot from a (bottom, cylinder) to b (top, rod); rest length rest px.
 * The piston stays inside the cylinder however far the exaggerated
 * suspension stretches: the rod simply grows. */
static void draw_damper(canvas *cv, float ax, float ay, float bx, float by, float width, float rest,
                        float lw)
{
    float dx = bx - ax, dy = by - ay, len = sqrtf(dx * dx + dy * dy);
    if (len < 1) return;
    float ux = dx / len, uy = dy / len, nx = -uy * 0.5f * width, ny = ux * 0.5f * width;
    float cyl = 0.5f * rest;
    float c0x = ax + ux * 0.1f * rest, c0y = ay + uy * 0.1f * rest;
    float c1x = ax + ux * cyl, c1y = ay + uy * cyl;
    float cup[8] = {c1x + nx, c1y + ny, c0x + nx, c0y + ny, c0x - nx, c0y - ny, c1x - nx, c1y - ny};
    canvas_line(cv, ax, ay, c0x, c0y, lw, SPRING);
    canvas_stroke(cv, cup, 4, lw, SPRING, false);
    float piston = clampf(len - 0.62f * rest, 0.18f * rest, cyl - 0.06f * rest);
    if (piston > len) piston = len;
    float px = ax + ux * piston, py = ay + uy * piston;
    canvas_line(cv, bx, by, px, py, lw, SPRING);
    canvas_line(cv, px + 0.8f * nx, py + 0.8f * ny, px - 0.8f * nx, py - 0.8f * ny, 1.4f * lw, SPRING);
}

/* A suspension from (x, bottom) up to (tx, ty): spring and damper side by
 * side in the close-up, which alone has room for the damper; a spring in
 * the whole-bridge view. */
static void draw_suspension(const drawing *d, float x, float bottom, float tx, float ty, float rest)
{
    float s = d->v->s, o = 0.22f * s, w = fmaxf(0.26f * s, 3.0f);
    if (d->v->detail) {
        draw_spring(d->cv, x - o, bottom, tx - o, ty, w, 6, d->lw);
        draw_damper(d->cv, x + o, bottom, tx + o, ty, 0.8f * w, rest, d->lw);
    } else {
        draw_spring(d->cv, x, bottom, tx, ty, w, 3, d->lw);
    }
}

static void draw_wheel(canvas *cv, float cx, float cy, float r, double angle)
{
    canvas_disc(cv, cx, cy, r, TYRE);
    if (r < 3) return;
    canvas_disc(cv, cx, cy, 0.64f * r, RIM);
    /* spokes show the rolling: rotation = distance travelled / radius */
    float lw = fmaxf(0.09f * r, 1.0f);
    for (int k = 0; k < 3; k++) {
        double a = angle + k * 2.0 * PI / 3.0;
        canvas_line(cv, cx, cy, cx + 0.6f * r * (float)cos(a), cy + 0.6f * r * (float)sin(a), lw, TYRE);
    }
    canvas_disc(cv, cx, cy, 0.17f * r, TYRE);
}

/* Point of the body at (dx forward, dh up from its underside) in px, pitched
 * by phi (nose down +); forward is the direction of travel, so a -x
 * vehicle's drawing is mirrored. */
typedef struct body_frame {
    float cx, cy, s, c, sn;
    double dir;
} body_frame;

static body_frame body_at(const scene_view *v, double dir, double x, double d, double h, double phi)
{
    /* on screen, nose down turns a +x body clockwise and a -x body anticlockwise */
    return (body_frame){scene_px(v, x), scene_py(v, d, h), v->s, (float)cos(phi),
                        (float)sin(dir * phi), dir};
}

static void body_point(const body_frame *b, double dx, double dh, float *x, float *y)
{
    float X = b->s * (float)(b->dir * dx), Y = -b->s * (float)dh;
    *x = b->cx + X * b->c - Y * b->sn;
    *y = b->cy + X * b->sn + Y * b->c;
}

/* The body from l0 to l1 (m forward of its reference point), height h, and
 * in the close-up a window at its front for orientation. */
static void draw_body(const drawing *d, const body_frame *b, double l0, double l1, double h,
                      bool window)
{
    float p[8];
    body_point(b, l0, 0, &p[0], &p[1]);
    body_point(b, l1, 0, &p[2], &p[3]);
    body_point(b, l1, h, &p[4], &p[5]);
    body_point(b, l0, h, &p[6], &p[7]);
    canvas_fill(d->cv, p, 4, BODY);
    canvas_stroke(d->cv, p, 4, 1.3f * d->lw, INK, true);
    if (!d->v->detail || !window) return;
    float w[8];
    body_point(b, l1 - 0.25, 0.55, &w[0], &w[1]);
    body_point(b, l1 - 0.25, h - 0.2, &w[2], &w[3]);
    body_point(b, l1 - 1.0, h - 0.2, &w[4], &w[5]);
    body_point(b, l1 - 1.0, 0.55, &w[6], &w[7]);
    canvas_fill(d->cv, w, 4, WINDOW);
    canvas_stroke(d->cv, w, 4, 1.0f, INK, true);
}

static void draw_cg(canvas *cv, float x, float y, float r)
{
    canvas_disc(cv, x, y, r, WHITE);
    for (int q = 0; q < 4; q += 2) {
        float p[2 * 10];
        p[0] = x; p[1] = y;
        for (int i = 0; i <= 8; i++) {
            double a = (q + i / 8.0) * PI / 2;
            p[2 + 2 * i] = x + r * (float)cos(a);
            p[3 + 2 * i] = y - r * (float)sin(a);
        }
        canvas_fill(cv, p, 10, INK);
    }
    canvas_circle(cv, x, y, r, 1.0f, INK);
}

/* The centre-of-gravity mark at half height, its label in the close-up (to
 * the right, or behind the mark, clear of a short body's window), and above
 * the body the vehicle's name and whether it has stopped. */
static void draw_marks(const drawing *d, const body_frame *b, double h, const char *cg_label,
                       bool label_behind)
{
    float gx, gy, s = d->v->s;
    body_point(b, 0, 0.5 * h, &gx, &gy);
    draw_cg(d->cv, gx, gy, fmaxf(0.17f * s, 2.5f));
    if (d->v->detail) {
        float back = label_behind ? (float)-b->dir : 1.0f;
        text_draw(d->ta, d->cv, TEXT_SMALL, gx + back * 0.3f * s, gy + 4, cg_label, INK,
                  back < 0 ? 1.0f : 0.0f);
    }
    float sx, sy;
    body_point(b, 0, h, &sx, &sy);
    if (d->veh->name[0]) {
        text_draw(d->ta, d->cv, TEXT_SMALL, sx, sy - 5, d->veh->name, MUTED, 0.5f);
        sy -= 14;
    }
    double x, speed, accel;
    vbi_vehicle_motion_at(d->m, d->index, d->f->t, &x, &speed, &accel);
    if (speed == 0.0 && accel == 0.0) text_draw(d->ta, d->cv, TEXT_NORMAL, sx, sy - 8, "stopped", FORCE, 0.5f);
}

/* The contact-force arrow of wheel w below the deck, y0 at its top: down for
 * a push, its length arrow_px at the largest static load. */
static void draw_force(const drawing *d, int w, float x, float y0)
{
    const vbi_model *m = d->m;
    const scene_view *v = d->v;
    double P = d->f->wheels[w].contact_force;
    float len = v->arrow_px * (float)(P / d->w_max);
    float head = clampf(0.28f * fabsf(len), 3.0f, 9.0f), lw = v->detail ? 2.0f : 1.5f;
    float tip = y0 + len;
    canvas_line(d->cv, x, y0, x, tip - (len > 0 ? head : -head), lw, FORCE);
    float sg = len > 0 ? 1.0f : -1.0f;
    float p[6] = {x, tip, x - 0.45f * head, tip - sg * head, x + 0.45f * head, tip - sg * head};
    canvas_fill(d->cv, p, 3, FORCE);
    if (!v->detail) return;
    /* an unnamed lone half car keeps the paper's P_r and P_f */
    char name[VBI_WHEEL_NAME_SIZE + 4], buf[VBI_WHEEL_NAME_SIZE + 64];
    const vbi_model_vehicle *veh = d->veh;
    if (m->n_vehicles == 1 && veh->kind == VBI_VEHICLE_HALF_CAR && !veh->name[0])
        snprintf(name, sizeof name, "%s", w == veh->first_wheel ? "P_r" : "P_f");
    else if (m->wheel[w].name[0])
        snprintf(name, sizeof name, "P %s", m->wheel[w].name);
    else
        snprintf(name, sizeof name, "P");
    snprintf(buf, sizeof buf, "%s = %.1f kN", name, P / 1000.0);
    text_draw(d->ta, d->cv, TEXT_SMALL, x + 6, y0 + 0.5f * len + 4, buf, FORCE, 0);
}

static void maybe_force(const drawing *d, int w, float x)
{
    if (d->v->force_arrows)
        draw_force(d, w, x, scene_py(d->v, d->e * d->f->wheels[w].road, 0) + 2 * d->v->deck_half + 4);
}

/* Tyre spring, wheel, suspension and axle plate of wheel w, the suspension
 * reaching the body at dx forward of its reference point. */
static void draw_axle(const drawing *d, int w, const body_frame *b, double dx, double angle)
{
    const scene_view *v = d->v;
    const vbi_frame_wheel *W = &d->f->wheels[w];
    float s = v->s, lw = d->lw;
    float x = scene_px(v, W->x), ry = scene_py(v, d->e * W->road, 0);
    float ay = scene_py(v, d->e * W->mass_displacement, TYRE_LEN + WHEEL_R);
    float r = (float)(WHEEL_R * s);
    /* tyre spring from the contact point up to the wheel */
    draw_spring(d->cv, x, ry, x, ay + r, fmaxf(0.3f * s, 3.0f), v->detail ? 4 : 2, lw);
    canvas_disc(d->cv, x, ry, fmaxf(0.06f * s, 1.3f), INK);
    draw_wheel(d->cv, x, ay, r, angle);
    float tx, ty, top = ay - r;
    body_point(b, dx, 0, &tx, &ty);
    draw_suspension(d, x, top, tx, ty, (float)(SUSP_LEN * s));
    float o = 0.22f * s;
    canvas_line(d->cv, x - 1.7f * o, top, x + 1.7f * o, top, 1.6f * lw, INK);
    maybe_force(d, w, x);
}

/* Wheel rotation: distance rolled along x since t = 0 over the radius (a
 * -x vehicle rolls the other way). */
static double wheel_angle(const drawing *d)
{
    const vbi_model_vehicle *veh = d->veh;
    double x_front = d->f->wheels[veh->first_wheel + veh->n_wheels - 1].x;
    return (x_front - veh->direction * veh->phase[0].x0) / WHEEL_R;
}

/* ---- the kinds ------------------------------------------------------------- */

/* MODEL.md's half car: the body pitched about its centre of gravity, d_r
 * behind it the rear axle and d_f ahead the front. */
static void draw_half_car(const drawing *d)
{
    const vbi_model_vehicle *veh = d->veh;
    const vbi_frame_state *f = d->f;
    double dr = veh->cg_to_rear, df = veh->cg_to_front, dir = veh->direction;
    int rear = veh->first_wheel;
    double xc = f->wheels[rear].x + dir * dr, phi = d->e * f->coords[veh->pitch];
    double h0 = TYRE_LEN + 2 * WHEEL_R + SUSP_LEN; /* body underside above the deck */
    body_frame b = body_at(d->v, dir, xc, d->e * f->coords[veh->body], h0, phi);
    double angle = wheel_angle(d), offs[VBI_AXLES] = {-dr, df};
    for (int i = 0; i < VBI_AXLES; i++) draw_axle(d, rear + i, &b, offs[i], angle);
    draw_body(d, &b, -dr - OVERHANG_REAR, df + OVERHANG_FRONT, BODY_H, true);
    draw_marks(d, &b, BODY_H, "m_b, I", false);
}

/* A body on one suspension on one axle on a tyre, bouncing without pitch. */
static void draw_quarter_car(const drawing *d)
{
    const vbi_model_vehicle *veh = d->veh;
    int w = veh->first_wheel;
    double h0 = TYRE_LEN + 2 * WHEEL_R + SUSP_LEN;
    body_frame b = body_at(d->v, veh->direction, d->f->wheels[w].x,
                           d->e * d->f->coords[veh->body], h0, 0.0);
    draw_axle(d, w, &b, 0.0, wheel_angle(d));
    draw_body(d, &b, -QUARTER_HALF_LEN, QUARTER_HALF_LEN, BODY_H, true);
    draw_marks(d, &b, BODY_H, "m_b", true);
}

/* A body on a spring (and damper) whose foot, a small pad, rides the road. */
static void draw_sprung_mass(const drawing *d)
{
    const scene_view *v = d->v;
    const vbi_model_vehicle *veh = d->veh;
    int w = veh->first_wheel;
    const vbi_frame_wheel *W = &d->f->wheels[w];
    float s = v->s, x = scene_px(v, W->x), ry = scene_py(v, d->e * W->road, 0);
    float pw = fmaxf((float)PAD_HALF_W * s, 2.5f), ph = fmaxf((float)PAD_H * s, 1.5f);
    body_frame b = body_at(v, veh->direction, W->x, d->e * W->mass_displacement, PAD_H + SPRUNG_LEN, 0.0);
    float tx, ty;
    body_point(&b, 0, 0, &tx, &ty);
    draw_suspension(d, x, ry - ph, tx, ty, (float)(SPRUNG_LEN * s));
    float pad[8] = {x - pw, ry, x + pw, ry, x + 0.7f * pw, ry - ph, x - 0.7f * pw, ry - ph};
    canvas_fill(d->cv, pad, 4, TYRE);
    /* no front to show: it is the same either way */
    draw_body(d, &b, -SPRUNG_HALF_LEN, SPRUNG_HALF_LEN, SPRUNG_BODY_H, false);
    draw_marks(d, &b, SPRUNG_BODY_H, "m", false);
    maybe_force(d, w, x);
}

/* A constant force: an arrow down onto the road, labelled with its weight. */
static void draw_moving_force(const drawing *d)
{
    const scene_view *v = d->v;
    const vbi_model_vehicle *veh = d->veh;
    int w = veh->first_wheel;
    const vbi_frame_wheel *W = &d->f->wheels[w];
    float x = scene_px(v, W->x), tip = scene_py(v, d->e * W->road, 0);
    float len = fmaxf((float)FORCE_LEN * v->s, 24.0f), lw = v->detail ? 3.0f : 2.0f;
    float head = clampf(0.3f * len, 6.0f, 16.0f), top = tip - len;
    canvas_line(d->cv, x, top, x, tip - head, lw, FORCE);
    float p[6] = {x, tip, x - 0.4f * head, tip - head, x + 0.4f * head, tip - head};
    canvas_fill(d->cv, p, 3, FORCE);
    char buf[VBI_NAME_SIZE + 64];
    double kn = d->m->wheel[w].static_load / 1000.0;
    if (veh->name[0]) snprintf(buf, sizeof buf, "%s %.1f kN", veh->name, kn);
    else snprintf(buf, sizeof buf, "%.1f kN", kn);
    text_draw(d->ta, d->cv, TEXT_SMALL, x, top - 4, buf, FORCE, 0.5f);
    maybe_force(d, w, x);
}

/* ---- all of them ------------------------------------------------------------ */

double vehicle_centre_x(const vbi_model *m, int i, const vbi_frame_state *f)
{
    const vbi_model_vehicle *veh = &m->vehicle[i];
    double x = f->wheels[veh->first_wheel].x;
    return veh->kind == VBI_VEHICLE_HALF_CAR ? x + veh->direction * veh->cg_to_rear : x;
}

/* Whether anything of vehicle veh can fall inside the view: its wheels'
 * span, with room for the body, labels and arrows. */
static bool in_view(const scene_view *v, const vbi_model_vehicle *veh, const vbi_frame_state *f)
{
    double lo = INFINITY, hi = -INFINITY;
    for (int w = veh->first_wheel; w < veh->first_wheel + veh->n_wheels; w++) {
        double x = f->wheels[w].x;
        if (!isfinite(x)) return false;
        lo = fmin(lo, x);
        hi = fmax(hi, x);
    }
    float margin = 4.0f * v->s + 220.0f;
    return scene_px(v, hi) + margin >= v->clip.x && scene_px(v, lo) - margin <= v->clip.x + v->clip.w;
}

void vehicle_draw_all(canvas *cv, const text_atlas *ta, const scene_view *v, const vbi_model *m,
                      const vbi_frame_state *f, double e)
{
    if (!f->wheels || f->n_wheels < m->n_wheels || f->n_coords < m->n_dofs) return;
    double w_max = 0.0;
    for (int w = 0; w < m->n_wheels; w++) w_max = fmax(w_max, m->wheel[w].static_load);
    if (!(w_max > 0)) w_max = 1.0;
    for (int i = 0; i < m->n_vehicles; i++) {
        const vbi_model_vehicle *veh = &m->vehicle[i];
        if (!in_view(v, veh, f)) continue;
        drawing d = {cv, ta, v, m, i, veh, f, e, v->detail ? 1.6f : 1.0f, w_max};
        switch (veh->kind) {
        case VBI_VEHICLE_HALF_CAR: draw_half_car(&d); break;
        case VBI_VEHICLE_QUARTER_CAR: draw_quarter_car(&d); break;
        case VBI_VEHICLE_SPRUNG_MASS: draw_sprung_mass(&d); break;
        case VBI_VEHICLE_MOVING_FORCE: draw_moving_force(&d); break;
        }
    }
}
