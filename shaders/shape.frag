#version 330 core
// Analytic antialiasing: a pixel half a pixel inside the edge is fully
// covered, half a pixel outside not at all, linear in between. With MSAA the
// edge is hard and the samples do the smoothing.
in vec2 v_edge;
in vec4 v_color;
uniform int u_analytic;
out vec4 o_color;
void main()
{
    float outside = abs(v_edge.x) - v_edge.y;
    float coverage = u_analytic == 1 ? clamp(0.5 - outside, 0.0, 1.0) : (outside <= 0.0 ? 1.0 : 0.0);
    o_color = vec4(v_color.rgb, v_color.a * coverage);
}
