#version 330 core
// Flat 2D shapes in frame pixels (y down). a_edge carries the signed
// distance from the shape's centre line and its half width, both in px, so
// the fragment shader can turn distance-to-edge into coverage.
layout(location = 0) in vec2 a_pos;
layout(location = 1) in vec2 a_edge;
layout(location = 2) in vec4 a_color;
uniform vec2 u_viewport;
out vec2 v_edge;
out vec4 v_color;
void main()
{
    v_edge = a_edge;
    v_color = a_color;
    gl_Position = vec4(2.0 * a_pos.x / u_viewport.x - 1.0, 1.0 - 2.0 * a_pos.y / u_viewport.y, 0.0, 1.0);
}
