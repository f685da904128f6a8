#version 450
#extension GL_GOOGLE_include_directive : require
// Capsules: each instance is a segment a-b with radius a.w, drawn as a quad in
// the plane facing this eye, extended by the radius past both ends; the
// fragment shader cuts the capsule out of it and shades it as a tube.
#include "view_uniforms.glsl"

layout(location = 0) in vec4 in_a;      // xyz mm, w radius mm (< 0: empty slot)
layout(location = 1) in vec4 in_b;
layout(location = 2) in vec4 in_color;  // unorm8x4
layout(location = 3) in uint in_flags;

layout(location = 0) out vec2 out_local;       // (along from a, across) in mm
layout(location = 1) flat out vec2 out_shape;  // (length, radius) in mm
layout(location = 2) flat out vec4 out_color;
layout(location = 3) flat out uint out_flags;

vec3 any_perpendicular(vec3 v) {
  return normalize(abs(v.z) < 0.9 ? cross(v, vec3(0, 0, 1)) : cross(v, vec3(0, 1, 0)));
}

void main() {
  ViewData view = views[VIEW_INDEX];
  out_color = in_color;
  out_flags = in_flags;
  if (in_a.w < 0.0) {  // an empty slot: a degenerate quad, rasterises nothing
    gl_Position = vec4(0.0, 0.0, 2.0, 1.0);
    out_local = vec2(0.0);
    out_shape = vec2(0.0);
    return;
  }
  vec3 a = in_a.xyz, b = in_b.xyz;
  vec3 eye = view.eye_position_mm.xyz;
  vec3 mid = 0.5 * (a + b);
  vec3 to_eye = eye - mid;
  float dist = max(length(to_eye), 1.0);
  to_eye /= dist;
  float r = in_a.w;
  if ((in_flags & 2u) != 0u) r = max(r, view.params.y * dist / view.params.x);
  vec3 seg = b - a;
  float len = length(seg);
  vec3 dir = len > 1e-4 * r ? seg / len : any_perpendicular(to_eye);
  vec3 side = cross(dir, to_eye);
  side = length(side) > 1e-4 ? normalize(side) : any_perpendicular(dir);
  int corner = gl_VertexIndex;  // triangle strip: (a,-) (a,+) (b,-) (b,+)
  float along = corner < 2 ? -r : len + r;
  float across = (corner & 1) == 0 ? -r : r;
  // Lifted toward the eye by the radius, so a tube lying on a surface is not cut in half by it.
  vec3 p = a + dir * along + side * across + to_eye * r;
  gl_Position = view.view_projection * vec4(p, 1.0);
  out_local = vec2(along, across);
  out_shape = vec2(len, r);
}
