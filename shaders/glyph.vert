#version 330 core
// Text quads in frame pixels; a_uv in atlas texels.
layout(location = 0) in vec2 a_pos;
layout(location = 1) in vec2 a_uv;
layout(location = 2) in vec4 a_color;
uniform vec2 u_viewport;
uniform vec2 u_atlas_size;
out vec2 v_uv;
out vec4 v_color;
void main()
{
    v_uv = a_uv / u_atlas_size;
    v_color = a_color;
    gl_Position = vec4(2.0 * a_pos.x / u_viewport.x - 1.0, 1.0 - 2.0 * a_pos.y / u_viewport.y, 0.0, 1.0);
}
