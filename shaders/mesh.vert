#version 450
#extension GL_GOOGLE_include_directive : require
#include "view_uniforms.glsl"

layout(location = 0) in vec3 in_position_mm;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec4 in_color;

layout(location = 0) out vec3 out_normal;
layout(location = 1) out vec4 out_color;
layout(location = 2) out vec3 out_to_eye;

void main() {
  ViewData view = views[VIEW_INDEX];
  gl_Position = view.view_projection * vec4(in_position_mm, 1.0);
  out_normal = in_normal;
  out_color = in_color;
  out_to_eye = view.eye_position_mm.xyz - in_position_mm;
}
