// The studio every lit thing is shaded in (surfaces, ribbons, tubes): a few
// broad lights plus a procedural environment reflected in the surface, as a
// clay model is judged under a design studio's softboxes. Everything is in
// the screen frame (X toward the viewer, Y right, Z up) and fixed to the
// room, so turning the workspace moves the reflections over the model like
// turning it on a turntable. No images: the environment is a function.
//
//   env(d)    the studio seen along direction d: a dark floor, a bright
//             horizon band, a soft sky, three long softbox strips overhead
//             (along Y, the car's length at the wall) and one tall strip at
//             the viewer's left
//   studio(albedo, n, e, gloss)  the lit colour of a point with unit normal n
//             seen along unit e (point -> eye)

const vec3 kKeyLight = normalize(vec3(0.55, -0.45, 0.70));   // upper front left
const vec3 kFillLight = normalize(vec3(0.60, 0.70, 0.15));   // front right, low
const vec3 kRimLight = normalize(vec3(-0.70, 0.10, 0.70));   // behind, above

vec3 studio_env(vec3 d) {
  float z = d.z;
  // Floor (dark, slightly warm) -> horizon band -> sky (cool, brighter up).
  vec3 floor_c = vec3(0.34, 0.33, 0.32);
  vec3 horizon_c = vec3(0.86, 0.87, 0.88);
  vec3 sky_c = mix(vec3(0.62, 0.66, 0.72), vec3(0.80, 0.82, 0.86), clamp(z, 0.0, 1.0));
  vec3 c = z < 0.0 ? mix(horizon_c * 0.55, floor_c, smoothstep(0.0, 0.25, -z)) : mix(horizon_c, sky_c, smoothstep(0.0, 0.12, z));
  // A thin bright horizon line, the strongest cue for reading a surface's curvature.
  c += vec3(0.35) * (1.0 - smoothstep(0.0, 0.025, abs(z)));
  // Softboxes overhead: straight strips along Y, at three tilts toward/away from the viewer.
  if (z > 0.2) {
    float t = d.x / z;  // tilt of the direction toward the viewer, per unit height
    float strips = 0.0;
    strips += 1.0 - smoothstep(0.10, 0.14, abs(t - 0.55));
    strips += 1.0 - smoothstep(0.10, 0.14, abs(t + 0.05));
    strips += 1.0 - smoothstep(0.07, 0.10, abs(t + 0.75));
    // The strips end before the far left and right, like real boxes.
    float along = abs(d.y / z);
    strips *= 1.0 - smoothstep(1.6, 1.9, along);
    c = mix(c, vec3(1.6), clamp(strips, 0.0, 1.0) * smoothstep(0.2, 0.35, z));
  }
  // A tall strip light at the viewer's left.
  if (d.y < -0.3) {
    float a = abs(d.x - 0.35);
    float s = (1.0 - smoothstep(0.12, 0.16, a)) * (1.0 - smoothstep(0.45, 0.55, abs(z - 0.15)));
    c = mix(c, vec3(1.3), s);
  }
  return c;
}

vec3 studio(vec3 albedo, vec3 n, vec3 e, float gloss) {
  float ndl_key = max(dot(n, kKeyLight), 0.0);
  float ndl_fill = max(dot(n, kFillLight), 0.0);
  float ndl_rim = max(dot(n, kRimLight), 0.0);
  // Hemisphere ambient: more from above than from the floor.
  float ambient = 0.30 + 0.12 * n.z;
  vec3 diffuse = albedo * (ambient + 0.62 * ndl_key + 0.26 * ndl_fill + 0.12 * ndl_rim + 0.18 * max(dot(n, e), 0.0));
  // Broad highlights from the key and fill lights (Blinn-Phong, wide lobes).
  vec3 hk = normalize(kKeyLight + e), hf = normalize(kFillLight + e);
  float spec = 0.35 * pow(max(dot(n, hk), 0.0), 60.0) + 0.15 * pow(max(dot(n, hf), 0.0), 30.0);
  // The reflected studio, stronger at grazing angles (Schlick's Fresnel).
  float ndv = clamp(dot(n, e), 0.0, 1.0);
  float fresnel = 0.04 + 0.96 * pow(1.0 - ndv, 5.0);
  vec3 refl = studio_env(reflect(-e, n));
  float k = gloss * mix(0.14, 0.8, fresnel);
  return mix(diffuse, refl * mix(vec3(1.0), albedo, 0.35), k) + vec3(spec * gloss);
}
