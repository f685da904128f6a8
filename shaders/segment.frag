#version 450
#extension GL_GOOGLE_include_directive : require

layout(location = 0) in vec2 in_local;
layout(location = 1) flat in vec2 in_shape;
layout(location = 2) flat in vec4 in_color;
layout(location = 3) flat in uint in_flags;
// In the segment's frame (along, across, toward the eye): see segment.vert.
layout(location = 6) flat in vec3 in_key;
layout(location = 7) flat in vec3 in_half;
layout(location = 8) flat in vec3 in_joint_a;  // zero: no joint there (a round end)
layout(location = 9) flat in vec3 in_joint_b;
layout(location = 10) flat in vec2 in_push_zw;
layout(location = 11) in vec2 in_clip_zw;

// Per draw: bit 0 trims the capsules at their joints' planes (blended layers).
layout(push_constant) uniform ScenePush {
  uint view_index;
  uint material;
  float stripe_density;
  uint flags;
} push;

layout(location = 0) out vec4 out_color;
// The tube's surface is never in front of the quad (it is the front-most plane).
layout(depth_greater) out float gl_FragDepth;

// Anti-aliasing on (the scene is multisampled): a specialisation constant, so
// a single-sampled scene pays nothing for the coverage ramp.
layout(constant_id = 0) const bool kCoverageAA = true;

// A polyline is one continuous tube: opaque capsules overlap at the joints
// and their true depths decide each pixel; blended ones are trimmed at their
// joints' bisecting planes so no joint is blended twice. Opaque tubes are anti-aliased by alpha-to-coverage (the alpha written is
// the pixel's coverage of the outline; the colour write mask keeps the
// target's alpha); blended layers multiply their alpha by it.
void main() {
  float len = in_shape.x, r = in_shape.y;
  float s = in_local.x, t = in_local.y;
  float ds = s < 0.0 ? s : (s > len ? s - len : 0.0);
  float d = sqrt(ds * ds + t * t) / r;  // 0 on the axis, 1 on the outline
  float coverage = 1.0;
  if (kCoverageAA) {
    coverage = clamp((1.0 - d) / max(fwidth(d), 1e-6) + 0.5, 0.0, 1.0);
    if (coverage <= 0.0) discard;
  } else if (d > 1.0) {
    discard;
  }
  float dc = min(d, 1.0);
  float h = sqrt(1.0 - dc * dc) * r;  // the tube's height toward the eye above its axis
  // The tube's surface point, from a and from b, in the segment's frame. The
  // neighbours see a pixel from slightly different frames (each faces the eye
  // from its own middle), so each reaches a little past the plane: a sliver
  // of overlap rather than pinholes of background.
  if ((push.flags & 1u) != 0u) {
    float overlap = 0.06 * r;
    if (dot(vec3(s, t, h), in_joint_a) < -overlap || dot(vec3(s - len, t, h), in_joint_b) > overlap) discard;
  }
  // The tube's depth: the quad's clip z and w pushed back along the eye
  // direction by how far the tube lies behind the quad there. (The quad's
  // clip coordinates are interpolated: rebuilding them from gl_FragCoord
  // loses the precision that decides which capsule wins at a joint.)
  float back = r - h;
  gl_FragDepth = clamp((in_clip_zw.x - back * in_push_zw.x) / (in_clip_zw.y - back * in_push_zw.y), 0.0, 1.0);
  vec3 rgb = in_color.rgb;
  if ((in_flags & 1u) == 0u) {
    // A tube in the studio: the key light, a headlight and a broad highlight.
    // At a joint the cap's along-axis tilt is dropped: the neighbour's tube
    // continues there, and whichever capsule wins a pixel is shaded alike.
    // Only the polyline's true ends are shaded round.
    bool joint_here = s < 0.0 ? in_joint_a != vec3(0.0) : (s > len && in_joint_b != vec3(0.0));
    float along = joint_here ? 0.0 : ds;
    vec3 n = normalize(vec3(along, t, max(h, sqrt(max(r * r - along * along - t * t, 0.0)))));
    float key = max(dot(n, in_key), 0.0);
    float head = n.z;
    float spec = pow(max(dot(n, in_half), 0.0), 16.0);
    rgb = rgb * (0.38 + 0.34 * head + 0.4 * key) + vec3(0.25 * spec);
  }
  out_color = vec4(rgb, in_color.a * coverage);
}
