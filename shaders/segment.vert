#version 450
#extension GL_GOOGLE_include_directive : require
// Capsules: each segment a-b with radius a.w is drawn as a quad in the plane
// facing this eye, extended by the radius past both ends; the fragment shader
// cuts the capsule out of it and shades it as a tube. The segments are read
// from a storage buffer, four vertices per segment, in one non-instanced
// indexed draw (indices 4i + {0,1,2, 2,1,3}) per layer: lavapipe runs its
// vertex pipeline per instance, and this was about 10% faster than one
// instance per segment (docs/PERFORMANCE.md).
#include "view_uniforms.glsl"

// render::SegmentInstance, 10 words: a (xyz mm, w radius mm; < 0 an empty
// slot), b (xyz mm, w unused), rgba (unorm8x4, R low), flags.
layout(std430, set = 1, binding = 0) readonly buffer Segments { uint words[]; };

layout(location = 0) out vec2 out_local;       // (along from a, across) in mm
layout(location = 1) flat out vec2 out_shape;  // (length, radius) in mm
layout(location = 2) flat out vec4 out_color;
layout(location = 3) flat out uint out_flags;

vec3 any_perpendicular(vec3 v) {
  return normalize(abs(v.z) < 0.9 ? cross(v, vec3(0, 0, 1)) : cross(v, vec3(0, 1, 0)));
}

vec4 word_vec4(int at) {
  return vec4(uintBitsToFloat(words[at]), uintBitsToFloat(words[at + 1]), uintBitsToFloat(words[at + 2]),
              uintBitsToFloat(words[at + 3]));
}

void main() {
  ViewData view = views[VIEW_INDEX];
  int base = (gl_VertexIndex / 4) * 10;
  vec4 in_a = word_vec4(base), in_b = word_vec4(base + 4);
  uint in_flags = words[base + 9];
  out_color = unpackUnorm4x8(words[base + 8]);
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
  int corner = gl_VertexIndex % 4;  // (a,-) (a,+) (b,-) (b,+)
  float along = corner < 2 ? -r : len + r;
  float across = (corner & 1) == 0 ? -r : r;
  // Lifted toward the eye by the radius, so a tube lying on a surface is not cut in half by it.
  vec3 p = a + dir * along + side * across + to_eye * r;
  gl_Position = view.view_projection * vec4(p, 1.0);
  out_local = vec2(along, across);
  out_shape = vec2(len, r);
}
