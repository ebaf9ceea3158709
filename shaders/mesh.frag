#version 330 core
// Neutral studio look: clay albedo, key + fill + rim lights in view space, hemisphere ambient.
// Flat shading uses the screen-space derivative normal; back faces get a tint so holes and
// flipped polygons are obvious. Selection and heat map are overlays on the albedo; parts without
// the active sculpt are drawn in a flat, darker grey.
in vec3 v_view_position;
in vec3 v_view_normal;
in float v_selection;
in float v_heat;
in float v_greyed;  // 1 on parts without the active sculpt

uniform bool u_flat;
uniform bool u_show_selection;
uniform bool u_show_heat;
uniform vec3 u_albedo;

out vec4 frag_colour;

vec3 heat_colour(float t) {
  // blue → cyan → green → yellow → red
  t = clamp(t, 0.0, 1.0);
  return clamp(vec3(1.5 - abs(4.0 * t - 3.0), 1.5 - abs(4.0 * t - 2.0), 1.5 - abs(4.0 * t - 1.0)),
               0.0, 1.0);
}

void main() {
  vec3 n = u_flat ? normalize(cross(dFdx(v_view_position), dFdy(v_view_position)))
                  : normalize(v_view_normal);
  vec3 view_dir = normalize(-v_view_position);
  if (dot(n, view_dir) < 0.0) n = -n;  // light both sides; the tint marks back faces

  vec3 albedo = mix(u_albedo, vec3(0.32), clamp(v_greyed, 0.0, 1.0) * 0.8);
  if (u_show_heat) albedo = mix(albedo, heat_colour(v_heat), 0.85);
  if (u_show_selection) albedo = mix(albedo, vec3(1.0, 0.42, 0.08), clamp(v_selection, 0.0, 1.0) * 0.8);
  if (!gl_FrontFacing) albedo = mix(albedo, vec3(0.55, 0.15, 0.25), 0.6);

  vec3 key_dir = normalize(vec3(0.45, 0.6, 0.65));
  vec3 fill_dir = normalize(vec3(-0.6, 0.15, 0.5));
  vec3 rim_dir = normalize(vec3(0.0, 0.3, -1.0));
  float key = max(dot(n, key_dir), 0.0);
  float fill = max(dot(n, fill_dir), 0.0);
  float rim = pow(1.0 - max(dot(n, view_dir), 0.0), 3.0) * max(dot(n, rim_dir) + 0.6, 0.0);
  float hemi = 0.5 + 0.5 * n.y;
  vec3 ambient = mix(vec3(0.16, 0.15, 0.14), vec3(0.28, 0.30, 0.33), hemi);
  vec3 h = normalize(key_dir + view_dir);
  float spec = pow(max(dot(n, h), 0.0), 48.0) * 0.18;

  vec3 colour = albedo * (ambient + 0.78 * key * vec3(1.0, 0.97, 0.92) + 0.28 * fill * vec3(0.85, 0.9, 1.0))
              + vec3(spec) + 0.22 * rim * vec3(0.9, 0.95, 1.0);
  frag_colour = vec4(pow(colour, vec3(1.0 / 1.15)), 1.0);
}
