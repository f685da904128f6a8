// Per-view data shared by every pass that draws in the stereo views.
// One entry per eye; gl_ViewIndex (VK_KHR_multiview) picks it, and the
// per-eye fallback draws with a push constant selecting the view instead.
struct ViewData {
  mat4 view_projection;   // screen frame (mm) -> Vulkan clip space, this eye
  vec4 eye_position_mm;   // xyz: the eye point in the screen frame
};
