#version 450
// Composes the two eye images (layers 0 and 1 of the eye target) into one
// stereo output. Where an eye's region of the output has the eye image's own
// size the texel is copied exactly (texelFetch); squeezed layouts (half width
// or half height) are filtered.
layout(set = 0, binding = 0) uniform sampler2DArray eyes;

layout(push_constant) uniform CompositePush {
  uint mode;  // 0 copy `layer`, 1 side by side, 2 top-bottom, 3 red-cyan anaglyph
  uint layer;
  ivec2 out_size;
} push;

layout(location = 0) in vec2 in_uv;
layout(location = 0) out vec4 out_color;

vec4 fetch(int layer, ivec2 region_origin, ivec2 region_size) {
  ivec2 eye_size = textureSize(eyes, 0).xy;
  ivec2 pixel = ivec2(gl_FragCoord.xy) - region_origin;
  if (region_size == eye_size) return texelFetch(eyes, ivec3(pixel, layer), 0);
  vec2 uv = (vec2(pixel) + 0.5) / vec2(region_size);
  return textureLod(eyes, vec3(uv, float(layer)), 0.0);
}

void main() {
  ivec2 full = push.out_size;
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  if (push.mode == 0u) {
    out_color = fetch(int(push.layer), ivec2(0), full);
  } else if (push.mode == 1u) {
    ivec2 region = ivec2(full.x / 2, full.y);
    int eye = pixel.x < region.x ? 0 : 1;
    out_color = fetch(eye, ivec2(eye * region.x, 0), region);
  } else if (push.mode == 2u) {
    ivec2 region = ivec2(full.x, full.y / 2);
    int eye = pixel.y < region.y ? 0 : 1;  // the left eye on top
    out_color = fetch(eye, ivec2(0, eye * region.y), region);
  } else {
    vec4 l = fetch(0, ivec2(0), full), r = fetch(1, ivec2(0), full);
    // Half-colour anaglyph: the left eye's luminance in red (less retinal
    // rivalry than full colour), the right eye's green and blue.
    float lum = dot(l.rgb, vec3(0.299, 0.587, 0.114));
    out_color = vec4(lum, r.g, r.b, 1.0);
  }
}
