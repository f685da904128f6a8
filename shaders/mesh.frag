#version 450
#extension GL_GOOGLE_include_directive : require
#define SPATIAL_MULTIVIEW 0
#include "view_uniforms.glsl"
#include "studio_lighting.glsl"

layout(location = 0) in vec3 in_normal;
layout(location = 1) in vec4 in_color;
layout(location = 2) in vec3 in_to_eye;

layout(location = 0) out vec4 out_color;

// The material is a specialisation constant, one pipeline per material: a
// software rasteriser runs both sides of a branch on a uniform value, so a
// run-time switch made every surface pay for the zebra and studio maths.
layout(constant_id = 0) const uint kMaterial = 0u;  // 0 shaded (studio), 1 zebra, 2 unlit

// The back side of a surface (seen against its normal) is drawn dimmer and
// warmer, and matte, so a designer sees at once which way a patch faces
// while its colour stays recognisable.
vec3 back_side(vec3 albedo) { return albedo * vec3(0.80, 0.72, 0.66) + vec3(0.07, 0.035, 0.0); }

void main() {
  if (kMaterial == 2u) {  // unlit
    out_color = in_color;
    return;
  }
  vec3 e = normalize(in_to_eye);
  vec3 n = normalize(in_normal);
  bool back = dot(n, e) < 0.0;
  if (back) n = -n;  // two-sided: sketch surfaces are seen from both sides
  if (kMaterial == 1u) {
    // Reflection lines: the surface mirrors an environment of horizontal light
    // tubes; a stripe is where the reflected ray's elevation falls in a band.
    vec3 refl = reflect(-e, n);
    float u = asin(clamp(refl.z, -1.0, 1.0)) * push.stripe_density / 3.14159265;
    float w = max(fwidth(u), 1e-4);
    float tri = abs(fract(u) - 0.5) * 2.0;  // 0 at stripe centres, 1 between them
    float band = smoothstep(0.5 - w, 0.5 + w, tri);
    float diffuse = 0.35 + 0.65 * dot(n, e);
    vec3 rgb = mix(vec3(0.05), vec3(0.95), band) * diffuse;
    if (back) rgb = back_side(rgb);
    out_color = vec4(rgb, in_color.a);
    return;
  }
  vec3 albedo = back ? back_side(in_color.rgb) : in_color.rgb;
  out_color = vec4(studio(albedo, n, e, back ? 0.2 : 1.0), in_color.a);
}
