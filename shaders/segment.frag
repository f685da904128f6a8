#version 450
#extension GL_GOOGLE_include_directive : require
#include "studio_lighting.glsl"

layout(location = 0) in vec2 in_local;
layout(location = 1) flat in vec2 in_shape;
layout(location = 2) flat in vec4 in_color;
layout(location = 3) flat in uint in_flags;
layout(location = 4) in vec2 in_clip_zw;
layout(location = 5) flat in vec2 in_push_zw;
layout(location = 6) flat in vec3 in_dir;
layout(location = 7) flat in vec3 in_side;
layout(location = 8) flat in vec3 in_to_eye;
layout(location = 9) flat in vec3 in_joint_a;
layout(location = 10) flat in vec3 in_joint_b;

// Per draw: bit 0 cuts the capsules at their joints' planes (blended layers).
layout(push_constant) uniform ScenePush {
  uint view_index;
  uint material;
  float stripe_density;
  uint flags;
} push;

layout(location = 0) out vec4 out_color;
// The tube's surface is never in front of the quad (it is the front-most plane).
layout(depth_greater) out float gl_FragDepth;

// Opaque tubes are anti-aliased by alpha-to-coverage (the alpha written is
// the pixel's coverage of the tube's outline, and the colour write mask keeps
// the target's alpha); blended layers multiply their alpha by it instead.
void main() {
  float len = in_shape.x, r = in_shape.y;
  float s = in_local.x, t = in_local.y;
  float ds = s < 0.0 ? s : (s > len ? s - len : 0.0);
  float d = sqrt(ds * ds + t * t) / r;  // 0 on the axis, 1 on the outline
  float coverage = clamp((1.0 - d) / max(fwidth(d), 1e-6) + 0.5, 0.0, 1.0);
  if (coverage <= 0.0) discard;
  float dc = min(d, 1.0);
  float h = sqrt(1.0 - dc * dc) * r;  // the tube's height toward the eye above its axis
  if ((push.flags & 1u) != 0u) {
    // Blended: each joint is covered by exactly one of its two capsules.
    vec3 from_a = in_dir * s + in_side * t + in_to_eye * h;
    if (dot(from_a, in_joint_a) < 0.0) discard;
    if (dot(from_a - in_dir * len, in_joint_b) > 0.0) discard;
  }
  float back = r - h;
  gl_FragDepth = clamp((in_clip_zw.x - back * in_push_zw.x) / (in_clip_zw.y - back * in_push_zw.y), 0.0, 1.0);
  vec3 rgb = in_color.rgb;
  if ((in_flags & 1u) == 0u) {
    vec3 n = normalize(in_dir * ds + in_side * t + in_to_eye * max(h, 1e-4 * r));
    rgb = studio(rgb, n, in_to_eye, 0.25);
  }
  out_color = vec4(rgb, in_color.a * coverage);
}
