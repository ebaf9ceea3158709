#version 330 core
// Studio backdrop: a soft vertical gradient.
in float v_height;
uniform vec3 u_top;
uniform vec3 u_bottom;
out vec4 frag_colour;
void main() { frag_colour = vec4(mix(u_bottom, u_top, clamp(v_height, 0.0, 1.0)), 1.0); }
