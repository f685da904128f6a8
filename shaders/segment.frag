#version 450

layout(location = 0) in vec2 in_local;
layout(location = 1) flat in vec2 in_shape;
layout(location = 2) flat in vec4 in_color;
layout(location = 3) flat in uint in_flags;

layout(location = 0) out vec4 out_color;

void main() {
  float len = in_shape.x, r = in_shape.y;
  float s = in_local.x, t = in_local.y;
  float ds = s < 0.0 ? s : (s > len ? s - len : 0.0);
  float d2 = (ds * ds + t * t) / (r * r);
  if (d2 > 1.0) discard;
  // A tube lit from the eye: brightest along its axis.
  float shade = (in_flags & 1u) != 0u ? 1.0 : 0.55 + 0.45 * sqrt(1.0 - d2);
  out_color = vec4(in_color.rgb * shade, in_color.a);
}
