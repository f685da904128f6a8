#version 450
#extension GL_GOOGLE_include_directive : require
#define SPATIAL_MULTIVIEW 0
#include "view_uniforms.glsl"

layout(location = 0) in vec3 in_normal;
layout(location = 1) in vec4 in_color;
layout(location = 2) in vec3 in_to_eye;

layout(location = 0) out vec4 out_color;

// The material is a specialisation constant, one pipeline per material: a
// software rasteriser runs both sides of a branch on a uniform value, so a
// run-time switch made every surface pay for the zebra and specular maths.
layout(constant_id = 0) const uint kMaterial = 0u;  // 0 shaded, 1 zebra, 2 unlit

void main() {
  if (kMaterial == 2u) {  // unlit
    out_color = in_color;
    return;
  }
  vec3 e = normalize(in_to_eye);
  vec3 n = normalize(in_normal);
  if (dot(n, e) < 0.0) n = -n;  // two-sided: sketch surfaces are seen from both sides
  if (kMaterial == 1u) {
    // Reflection lines: the surface mirrors an environment of horizontal light
    // tubes; a stripe is where the reflected ray's elevation falls in a band.
    vec3 refl = reflect(-e, n);
    float u = asin(clamp(refl.z, -1.0, 1.0)) * push.stripe_density / 3.14159265;
    float w = max(fwidth(u), 1e-4);
    float tri = abs(fract(u) - 0.5) * 2.0;  // 0 at stripe centres, 1 between them
    float band = smoothstep(0.5 - w, 0.5 + w, tri);
    float diffuse = 0.35 + 0.65 * dot(n, e);
    out_color = vec4(mix(vec3(0.05), vec3(0.95), band) * diffuse, in_color.a);
    return;
  }
  // Headlight: diffuse from the eye, a soft specular, and some ambient.
  float diffuse = dot(n, e);
  vec3 h = normalize(e + vec3(0.3, 0.2, 0.9));
  float specular = pow(max(dot(n, h), 0.0), 40.0);
  vec3 rgb = in_color.rgb * (0.22 + 0.78 * diffuse) + vec3(0.25 * specular);
  out_color = vec4(rgb, in_color.a);
}
