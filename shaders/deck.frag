#version 330 core
// A shaded box girder in elevation: lighter at the top, a dark road surface
// and outline, coverage from the distance to the top and bottom edges.
in float v_d;
uniform float u_half;
uniform int u_analytic;
uniform vec4 u_color_top;
uniform vec4 u_color_bottom;
uniform vec4 u_color_edge;
out vec4 o_color;
void main()
{
    float outside = abs(v_d) - u_half;
    float coverage = u_analytic == 1 ? clamp(0.5 - outside, 0.0, 1.0) : (outside <= 0.0 ? 1.0 : 0.0);
    float f = clamp(0.5 + 0.5 * v_d / u_half, 0.0, 1.0);
    vec4 body = mix(u_color_top, u_color_bottom, f);
    // edge line about 1.3 px thick, itself antialiased on its inner side
    float edge = clamp(abs(v_d) - (u_half - 1.8), 0.0, 1.0);
    vec4 c = mix(body, u_color_edge, edge);
    o_color = vec4(c.rgb, c.a * coverage);
}
