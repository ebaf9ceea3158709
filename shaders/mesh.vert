#version 330 core
// Surface pass: positions and normals in world space; selection weight, heat value and greyed flag per vertex.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in float a_selection;
layout(location = 3) in float a_heat;
layout(location = 4) in float a_greyed;

uniform mat4 u_view;
uniform mat4 u_projection;

out vec3 v_view_position;
out vec3 v_view_normal;
out float v_selection;
out float v_heat;
out float v_greyed;

void main() {
  vec4 view_position = u_view * vec4(a_position, 1.0);
  v_view_position = view_position.xyz;
  v_view_normal = mat3(u_view) * a_normal;
  v_selection = a_selection;
  v_heat = a_heat;
  v_greyed = a_greyed;
  gl_Position = u_projection * view_position;
}
