#include "game/registration/registration_system.h"

#include <gtest/gtest.h>

#include "calib/paper_correction.h"
#include "engine/ecs/registry.h"

namespace spatial::game {
namespace {

calib::Mat4 rigid(double angle, const calib::Vec3& axis, const calib::Vec3& t) {
  calib::Mat4 m = glm::mat4_cast(glm::angleAxis(angle, glm::normalize(axis)));
  m[3] = glm::dvec4(t, 1.0);
  return m;
}

TEST(RegistrationSystem, TurnsRawReadingsIntoScreenFramePenAndEyes) {
  // A: a mild affine correction; B: a rigid optical -> screen transform.
  calib::Mat4 a = rigid(0.2, {0, 0, 1}, {50, -20, 300});
  a[0] *= 1.01;
  const calib::Mat4 b = rigid(-0.5, {1, 1, 0}, {-100, 40, -2000});
  calib::EyeModel eyes;
  eyes.ipd = 64.0;
  eyes.midpoint_in_head = {-10, 0, -20};
  calib::DepthCorrection depth{{1, 2, 3}, {-1, 0, 2}, 4.5};
  auto reg = std::make_shared<calib::Registration>(std::make_shared<calib::AffineCorrection>(a), b, eyes, depth);

  frame::Resources resources;
  resources.emplace<RegistrationSettings>(RegistrationSettings{reg});
  frame::FrameGraphBuilder builder;
  install_registration(builder, resources);
  auto graph = builder.compile();
  ASSERT_TRUE(graph) << graph.error().message;

  const glm::dvec3 pen_raw(100, 200, 300), head_raw(-50, 80, 400);
  const glm::dquat pen_q = glm::angleAxis(0.4, glm::dvec3(0, 1, 0));
  auto& raw = resources.get<input::RawTrackerFrame>();
  raw.readings = {{input::Sensor::Pen, 1.0, pen_raw, pen_q, true},
                  {input::Sensor::Head, 1.0, head_raw, {1, 0, 0, 0}, true}};
  raw.pen_buttons = input::kPenPrimary;
  ecs::Registry registry;
  graph->run_frame(registry, resources, {0, 1.0, 0.0});

  const auto& pen = resources.get<input::PenState>();
  EXPECT_TRUE(pen.tracked);
  EXPECT_TRUE(pen.pressed(input::kPenPrimary));
  const glm::dvec3 expect = glm::dvec3(b * (a * glm::dvec4(pen_raw, 1.0)));
  EXPECT_LE(glm::length(pen.position_mm - expect), 1e-9);
  const glm::dquat expect_q =
      glm::quat_cast(calib::Mat3(b)) * glm::quat_cast(calib::nearest_rotation(calib::Mat3(a))) * pen_q;
  EXPECT_NEAR(std::abs(glm::dot(pen.orientation, expect_q)), 1.0, 1e-9);

  const auto& e = resources.get<input::EyePoints>();
  EXPECT_TRUE(e.tracked);
  EXPECT_NEAR(glm::length((e.right_mm - depth.right_offset) - (e.left_mm - depth.left_offset)), 64.0, 1e-9);
  EXPECT_EQ(e.screen_offset_mm, 4.5);

  // Losing the pen keeps its last pose and says so.
  raw.readings = {{input::Sensor::Pen, 2.0, {0, 0, 0}, {1, 0, 0, 0}, false}};
  graph->run_frame(registry, resources, {1, 2.0, 1.0});
  EXPECT_FALSE(pen.tracked);
  EXPECT_LE(glm::length(pen.position_mm - expect), 1e-9);
}

TEST(RegistrationSystem, ANonFinitePoseIsNeverTracked) {
  // A correction that scales by 10: a finite 1e308 mm reading becomes infinite once registered.
  calib::Mat4 a(10.0);
  a[3][3] = 1.0;
  auto reg = std::make_shared<calib::Registration>(std::make_shared<calib::AffineCorrection>(a), calib::Mat4(1.0),
                                                   calib::EyeModel{}, calib::DepthCorrection{});
  frame::Resources resources;
  resources.emplace<RegistrationSettings>(RegistrationSettings{reg});
  frame::FrameGraphBuilder builder;
  install_registration(builder, resources);
  auto graph = builder.compile();
  ASSERT_TRUE(graph) << graph.error().message;
  ecs::Registry registry;
  auto& raw = resources.get<input::RawTrackerFrame>();
  const auto& pen = resources.get<input::PenState>();
  const auto& eyes = resources.get<input::EyePoints>();
  const auto& report = resources.get<RegistrationReport>();

  raw.readings = {{input::Sensor::Pen, 1.0, {1, 2, 3}, {1, 0, 0, 0}, true},
                  {input::Sensor::Head, 1.0, {0, 0, 80}, {1, 0, 0, 0}, true},
                  {input::Sensor::Aux, 1.0, {5, 0, 0}, {1, 0, 0, 0}, true}};
  graph->run_frame(registry, resources, {0, 1.0, 0.0});
  ASSERT_TRUE(pen.tracked && eyes.tracked && pen.aux_tracked);
  const glm::dvec3 good = pen.position_mm, left = eyes.left_mm;

  raw.readings = {{input::Sensor::Pen, 1.01, {1e308, 2, 3}, {1, 0, 0, 0}, true},
                  {input::Sensor::Head, 1.01, {0, -1e308, 80}, {1, 0, 0, 0}, true},
                  {input::Sensor::Aux, 1.01, {0, 0, 1e308}, {1, 0, 0, 0}, true}};
  graph->run_frame(registry, resources, {1, 1.01, 0.01});
  EXPECT_FALSE(pen.tracked);
  EXPECT_FALSE(eyes.tracked);
  EXPECT_FALSE(pen.aux_tracked);
  EXPECT_EQ(report.non_finite, 3u);
  EXPECT_EQ(pen.position_mm, good);  // the last good pose is kept, never the infinite one
  EXPECT_EQ(eyes.left_mm, left);

  // NaN straight in (a source without guards): the same; then a good reading tracks again
  // without the NaN having reached the filters.
  raw.readings = {{input::Sensor::Pen, 1.02, {NAN, 2, 3}, {1, 0, 0, 0}, true},
                  {input::Sensor::Head, 1.02, {0, 0, 80}, {NAN, 0, 0, 0}, true}};
  graph->run_frame(registry, resources, {2, 1.02, 0.01});
  EXPECT_FALSE(pen.tracked);
  EXPECT_FALSE(eyes.tracked);
  EXPECT_EQ(report.non_finite, 5u);
  raw.readings = {{input::Sensor::Pen, 1.03, {1, 2, 4}, {1, 0, 0, 0}, true}};
  graph->run_frame(registry, resources, {3, 1.03, 0.01});
  EXPECT_TRUE(pen.tracked);
  EXPECT_EQ(pen.position_mm, glm::dvec3(10, 20, 40));  // filters restarted at the good reading
}

TEST(Registration, LoadNamesTheMissingFile) {
  auto r = calib::Registration::load("/nonexistent/calib.json", "", "", "");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("/nonexistent/calib.json"), std::string::npos);
  auto identity = calib::Registration::load("", "", "", "");
  ASSERT_TRUE(identity);
  EXPECT_EQ(identity->to_screen({{1, 2, 3}, {1, 0, 0, 0}}).position, calib::Vec3(1, 2, 3));
}

}  // namespace
}  // namespace spatial::game
