#version 330 core
// The deck as a strip along the span. Each vertex evaluates the modal sum
// Y(x) = sum_n q_n sin(n pi x / L) itself, so the CPU sends only the N modal
// coordinates a frame. q is packed four to a vec4 (N <= 500).
layout(location = 0) in float a_x;    // m from the left support
layout(location = 1) in float a_side; // -1 at the top edge, +1 at the bottom edge
uniform vec2 u_viewport;
uniform vec4 u_view;       // px = x.x + x.y * (x - x.z); x.w: px per m
uniform float u_top;       // px of the undeflected deck top
uniform float u_half;      // half the deck depth, px
uniform float u_scale;     // exaggeration
uniform float u_span;
uniform int u_modes;
uniform vec4 u_q[125];
out float v_d;
void main()
{
    float theta = 3.14159265358979 * a_x / u_span;
    float y = 0.0;
    for (int n = 0; n < u_modes; n++)
        y += u_q[n / 4][n % 4] * sin(float(n + 1) * theta);
    float extent = u_half + 1.0; // one pixel beyond the edge for its coverage ramp
    v_d = a_side * extent;
    float px = u_view.x + u_view.y * (a_x - u_view.z);
    float py = u_top + u_view.w * u_scale * y + u_half + v_d;
    gl_Position = vec4(2.0 * px / u_viewport.x - 1.0, 1.0 - 2.0 * py / u_viewport.y, 0.0, 1.0);
}
