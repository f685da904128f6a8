#version 450

layout(location = 0) in vec3 in_normal;
layout(location = 1) in vec4 in_color;
layout(location = 2) in vec3 in_to_eye;

layout(location = 0) out vec4 out_color;

void main() {
  // Two-sided headlight shading: light from the eye, so a sketch surface is
  // lit from wherever the designer looks at it.
  vec3 n = normalize(in_normal);
  vec3 e = normalize(in_to_eye);
  float diffuse = abs(dot(n, e));
  out_color = vec4(in_color.rgb * (0.25 + 0.75 * diffuse), in_color.a);
}
