// Per-view data shared by every pass that draws in the eye views.
// Entries: 0 left eye, 1 right eye, 2 the cyclopean eye (mono output).
// The multiview variant (SPATIAL_MULTIVIEW=1, compiled by shaders/CMakeLists.txt)
// picks its entry with gl_ViewIndex; the per-eye variant with a push constant.
#if SPATIAL_MULTIVIEW
#extension GL_EXT_multiview : require
#define VIEW_INDEX gl_ViewIndex
#else
#define VIEW_INDEX int(push.view_index)
#endif

struct ViewData {
  mat4 view_projection;  // screen frame (mm) -> Vulkan clip space, this eye
  vec4 eye_position_mm;  // xyz: the eye point in the screen frame
  vec4 params;           // x: pixels per mm at 1 mm depth; y: minimum radius in pixels;
                         // z: the anti-aliased edge's reach beyond a tube's outline, pixels (0: no AA)
};

layout(set = 0, binding = 0) uniform Views { ViewData views[3]; };

layout(push_constant) uniform ScenePush {
  uint view_index;      // per-eye variant only
  uint material;        // unused (mesh materials are pipelines); kept for the layout
  float stripe_density; // zebra stripes per radian of reflected direction
  uint flags;
} push;

