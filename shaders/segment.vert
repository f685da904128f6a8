#version 450
#extension GL_GOOGLE_include_directive : require
// Tubes: each segment a-b with radius a.w is drawn as a quad in the plane
// facing this eye, extended past both ends by the radius (plus most of a
// pixel for the anti-aliased edge, with AA on); the fragment shader cuts the
// swept sphere (a capsule) out of it, shades it as a tube and writes the
// depth of the tube's surface. Because every fragment carries its true
// depth, the capsules of a polyline overlap at the joints into one
// continuous tube with round caps only at its ends: the nearest surface wins
// per pixel, so no joint shows a seam. Blended layers cannot rely on depth:
// there each capsule is trimmed at its joints' bisecting planes instead. The segments are read from a storage buffer, four vertices per
// segment, in one non-instanced indexed draw (indices 4i + {0,1,2, 2,1,3})
// per layer: lavapipe runs its vertex pipeline per instance, and this was
// about 10% faster than one instance per segment (docs/PERFORMANCE.md).
#include "view_uniforms.glsl"
#include "studio_lighting.glsl"  // the key light the tubes are lit by

// render::SegmentInstance, 12 words: a (xyz mm, w radius mm; < 0 an empty
// slot), b (xyz mm, w unused), rgba (unorm8x4, R low), flags, the joints'
// bisecting planes at a and b (octahedral snorm16 x 2).
layout(std430, set = 1, binding = 0) readonly buffer Segments { uint words[]; };

layout(location = 0) out vec2 out_local;        // (along from a, across) in mm
layout(location = 1) flat out vec2 out_shape;   // (length, radius) in mm
layout(location = 2) flat out vec4 out_color;
layout(location = 3) flat out uint out_flags;
// The fragment shader works in the segment's frame (along, across, toward
// the eye); these are the frame's components of what it dots with there.
layout(location = 6) flat out vec3 out_key;      // the studio's key light
layout(location = 7) flat out vec3 out_half;     // the key light's half vector
layout(location = 8) flat out vec3 out_joint_a;  // the joints' planes (zero: a round end)
layout(location = 9) flat out vec3 out_joint_b;
layout(location = 10) flat out vec2 out_push_zw;  // clip z, w of the unit vector toward the eye (w = 0)
layout(location = 11) out vec2 out_clip_zw;       // clip z, w of this point of the quad


vec3 decode_unit(uint word) {
  vec2 e = unpackSnorm2x16(word);
  vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
  if (n.z < 0.0) n.xy = (1.0 - abs(n.yx)) * vec2(n.x >= 0.0 ? 1.0 : -1.0, n.y >= 0.0 ? 1.0 : -1.0);
  return normalize(n);
}

vec3 any_perpendicular(vec3 v) {
  return normalize(abs(v.z) < 0.9 ? cross(v, vec3(0, 0, 1)) : cross(v, vec3(0, 1, 0)));
}

vec4 word_vec4(int at) {
  return vec4(uintBitsToFloat(words[at]), uintBitsToFloat(words[at + 1]), uintBitsToFloat(words[at + 2]),
              uintBitsToFloat(words[at + 3]));
}

void main() {
  ViewData view = views[VIEW_INDEX];
  int base = (gl_VertexIndex / 4) * 12;
  vec4 in_a = word_vec4(base), in_b = word_vec4(base + 4);
  uint in_flags = words[base + 9];
  out_color = unpackUnorm4x8(words[base + 8]);
  out_flags = in_flags;
  out_key = out_half = out_joint_a = out_joint_b = vec3(0.0);
  out_push_zw = out_clip_zw = vec2(0.0);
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
  float mm_per_pixel = dist / view.params.x;
  float r = in_a.w;
  if ((in_flags & 2u) != 0u) r = max(r, view.params.y * mm_per_pixel);
  vec3 seg = b - a;
  float len = length(seg);
  vec3 dir = len > 1e-4 * r ? seg / len : any_perpendicular(to_eye);
  vec3 side = cross(dir, to_eye);
  side = length(side) > 1e-4 ? normalize(side) : any_perpendicular(dir);
  int corner = gl_VertexIndex % 4;  // (a,-) (a,+) (b,-) (b,+)
  float reach = r + view.params.z * mm_per_pixel;  // room for the anti-aliased edge, if any
  float along = corner < 2 ? -reach : len + reach;
  float across = (corner & 1) == 0 ? -reach : reach;
  // Lifted toward the eye by the radius: the quad is the tube's front-most
  // plane, and the fragment shader pushes each pixel back onto the tube.
  vec3 p = a + dir * along + side * across + to_eye * r;
  gl_Position = view.view_projection * vec4(p, 1.0);
  out_push_zw = (view.view_projection * vec4(to_eye, 0.0)).zw;
  out_clip_zw = gl_Position.zw;
  out_local = vec2(along, across);
  out_shape = vec2(len, r);
  mat3 frame = mat3(dir, side, to_eye);  // columns; v * frame = the components of v in it
  out_key = kKeyLight * frame;
  out_half = normalize(kKeyLight + to_eye) * frame;
  if ((in_flags & 4u) != 0u) out_joint_a = decode_unit(words[base + 10]) * frame;
  if ((in_flags & 8u) != 0u) out_joint_b = decode_unit(words[base + 11]) * frame;
}
