// Projection properties, no GPU: corners, zero parallax on the plane, crossed
// and uncrossed disparity, motion parallax with the head.
#include "engine/render/stereo_projection.h"

#include <gtest/gtest.h>

#include <random>

namespace spatial::render {
namespace {

constexpr ScreenRect kScreen{1800.0, 1350.0, 0.0};

TEST(StereoProjection, ScreenCornersMapToNdcCornersForAnyEye) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(200.0, 3000.0), yz(-1500.0, 1500.0), off(-100.0, 100.0);
  for (int trial = 0; trial < 200; ++trial) {
    ScreenRect screen = kScreen;
    screen.plane_offset_mm = off(rng);
    const glm::dvec3 eye(screen.plane_offset_mm + x(rng), yz(rng), yz(rng));
    const EyeView v = off_axis_view(screen, eye);
    const double s = screen.plane_offset_mm, hw = screen.width_mm / 2, hh = screen.height_mm / 2;
    const glm::dvec3 ul = project_ndc(v, {s, -hw, hh}), ur = project_ndc(v, {s, hw, hh});
    const glm::dvec3 ll = project_ndc(v, {s, -hw, -hh}), lr = project_ndc(v, {s, hw, -hh});
    EXPECT_NEAR(ul.x, -1.0, 1e-9);
    EXPECT_NEAR(ul.y, -1.0, 1e-9);  // Vulkan: y down, the upper edge is -1
    EXPECT_NEAR(ur.x, 1.0, 1e-9);
    EXPECT_NEAR(ur.y, -1.0, 1e-9);
    EXPECT_NEAR(ll.x, -1.0, 1e-9);
    EXPECT_NEAR(ll.y, 1.0, 1e-9);
    EXPECT_NEAR(lr.x, 1.0, 1e-9);
    EXPECT_NEAR(lr.y, 1.0, 1e-9);
    for (const glm::dvec3& c : {ul, ur, ll, lr}) {
      EXPECT_GT(c.z, 0.0);
      EXPECT_LT(c.z, 1.0);
    }
  }
}

TEST(StereoProjection, PointsOnTheScreenPlaneHaveZeroParallax) {
  const StereoViews v = stereo_views(kScreen, {650, -32, 40}, {655, 31, 45});
  for (const glm::dvec3 p : {glm::dvec3(0, 0, 0), glm::dvec3(0, 700, -500), glm::dvec3(0, -300, 600)}) {
    const glm::dvec3 l = project_ndc(v.left, p), r = project_ndc(v.right, p);
    EXPECT_NEAR(l.x, r.x, 1e-12);
    EXPECT_NEAR(l.y, r.y, 1e-12);
  }
}

TEST(StereoProjection, InFrontIsCrossedBehindIsUncrossed) {
  const StereoViews v = stereo_views(kScreen, {700, -32, 0}, {700, 32, 0});
  const glm::dvec3 front(300, 50, 100), behind(-400, 50, 100);
  // Crossed: the left eye's image lies right of the right eye's.
  EXPECT_GT(project_ndc(v.left, front).x, project_ndc(v.right, front).x + 1e-3);
  EXPECT_LT(project_ndc(v.left, behind).x, project_ndc(v.right, behind).x - 1e-3);
  // Nearer points are in front in depth, too.
  EXPECT_LT(project_ndc(v.left, front).z, project_ndc(v.left, {0, 50, 100}).z);
  EXPECT_LT(project_ndc(v.left, {0, 50, 100}).z, project_ndc(v.left, behind).z);
}

TEST(StereoProjection, HeadMotionMovesOffScreenImagesTheRightWay) {
  // On the physical screen, a point behind it moves with the head; one in front moves against it.
  auto screen_y = [](const EyeView& view, const glm::dvec3& p) { return project_ndc(view, p).x * kScreen.width_mm / 2; };
  const EyeView a = off_axis_view(kScreen, {700, 0, 0}), b = off_axis_view(kScreen, {700, 100, 0});
  const EyeView up = off_axis_view(kScreen, {700, 0, 100});
  const glm::dvec3 behind(-500, 0, 0), front(350, 0, 0), on_plane(0, 200, 0);
  EXPECT_NEAR(screen_y(b, behind) - screen_y(a, behind), 100.0 * 500 / 1200, 1e-9);
  EXPECT_NEAR(screen_y(b, front) - screen_y(a, front), -100.0 * 350 / 350, 1e-9);
  EXPECT_NEAR(screen_y(b, on_plane), screen_y(a, on_plane), 1e-9);
  // Raising the head raises (NDC y decreases) the image of a point behind the screen.
  EXPECT_LT(project_ndc(up, behind).y, project_ndc(a, behind).y);
}

TEST(StereoProjection, MovedProjectionPlaneIsWhereImagesAreTaken) {
  // With the plane at X = 50, a point on that plane has zero parallax.
  const ScreenRect moved{kScreen.width_mm, kScreen.height_mm, 50.0};
  const StereoViews v = stereo_views(moved, {700, -32, 0}, {700, 32, 0});
  EXPECT_NEAR(project_ndc(v.left, {50, 10, 20}).x, project_ndc(v.right, {50, 10, 20}).x, 1e-12);
}

TEST(StereoProjection, PixelScaleMatchesProjectedLength) {
  const EyeView v = off_axis_view(kScreen, {700, 0, 0});
  const double scale = v.pixels_per_mm_at_unit_depth(480.0);
  const glm::dvec3 a = project_ndc(v, {0, 0, 0}), b = project_ndc(v, {0, 0, 10});
  EXPECT_NEAR(std::abs(b.y - a.y) * 240.0, 10.0 * scale / 700.0, 1e-9);
}

TEST(StereoProjectionDeathTest, EyeBehindThePlaneIsAContractViolation) {
  EXPECT_DEATH((void)off_axis_view(kScreen, {-10, 0, 0}), "not in front");
}

}  // namespace
}  // namespace spatial::render
