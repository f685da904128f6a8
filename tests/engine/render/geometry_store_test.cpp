// GeometryStore and the drawable sync: what changes is what gets uploaded.
#include "engine/render/geometry_store.h"

#include <gtest/gtest.h>

#include "engine/render/drawables.h"
#include "engine/render/render_prep.h"
#include "engine/render/stereo_output.h"

namespace spatial::render {
namespace {

std::vector<SegmentInstance> segs(int n, float x) {
  std::vector<SegmentInstance> v(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) v[static_cast<std::size_t>(i)] = {{x, float(i), 0, 1}, {x, float(i + 1), 0, 1}, 0xff0000ffu, 0};
  return v;
}

TEST(GeometryStore, ReplacingAnOwnerMarksOnlyItsSlots) {
  GeometryStore store;
  store.set_segments({1, 0}, DrawLayer::Opaque, segs(10, 0));
  store.set_segments({2, 0}, DrawLayer::Opaque, segs(20, 1));
  StoreChanges first = store.take_changes();
  EXPECT_TRUE(first.segments[0].full);  // the pool was created
  EXPECT_TRUE(store.take_changes().segments[0].empty());
  store.set_segments({1, 0}, DrawLayer::Opaque, segs(10, 5));
  StoreChanges c = store.take_changes();
  ASSERT_FALSE(c.segments[0].full);
  std::uint64_t n = 0;
  for (const ElementRange& r : c.segments[0].ranges) n += r.count;
  EXPECT_EQ(n, 10u);  // the new 10 reuse the freed slots: one range of 10
  EXPECT_EQ(store.live_segments(), 30u);
  EXPECT_TRUE(c.segments[1].empty());
  EXPECT_TRUE(c.vertices.empty());
}

TEST(GeometryStore, RemovedSlotsBecomeEmptyInstances) {
  GeometryStore store;
  store.set_segments({1, 0}, DrawLayer::Opaque, segs(4, 0));
  store.set_segments({2, 0}, DrawLayer::Opaque, segs(4, 1));
  store.remove({1, 0});
  auto live = store.segments(DrawLayer::Opaque);
  ASSERT_EQ(live.size(), 8u);  // up to the high-water mark
  for (int i = 0; i < 4; ++i) EXPECT_LT(live[static_cast<std::size_t>(i)].a.w, 0.0f);
  for (int i = 4; i < 8; ++i) EXPECT_GT(live[static_cast<std::size_t>(i)].a.w, 0.0f);
}

TEST(GeometryStore, MeshDrawsCarryMaterialAndOffsets) {
  GeometryStore store;
  const std::vector<MeshVertex> v(4);
  const std::vector<std::uint32_t> idx = {0, 1, 2, 0, 2, 3};
  store.set_mesh({7, 2}, DrawLayer::Transparent, Material::Zebra, v, idx);
  store.set_mesh({8, 2}, DrawLayer::Transparent, Material::Shaded, v, idx);
  auto draws = store.mesh_draws(DrawLayer::Transparent);
  ASSERT_EQ(draws.size(), 2u);
  EXPECT_EQ(draws[0].material, Material::Zebra);
  EXPECT_EQ(draws[1].vertex_offset, 4);
  EXPECT_EQ(draws[1].first_index, 6u);
  EXPECT_TRUE(store.mesh_draws(DrawLayer::Opaque).empty());
}

TEST(GeometryStore, TextIsDrawnAfterTheMeshesOfItsLayerWhereverItLies) {
  // A menu label made before its icon's background (lower in the pools) still comes after it.
  GeometryStore store;
  const std::vector<MeshVertex> v(4);
  const std::vector<std::uint32_t> idx = {0, 1, 2, 0, 2, 3};
  store.set_mesh({5, kPartLabel}, DrawLayer::Overlay, Material::Unlit, v, idx);
  store.set_mesh({5, kPartMesh}, DrawLayer::Overlay, Material::Unlit, v, idx);
  store.set_mesh({6, kPartMesh}, DrawLayer::Overlay, Material::Unlit, v, idx);
  const auto draws = store.mesh_draws(DrawLayer::Overlay);
  ASSERT_EQ(draws.size(), 3u);
  EXPECT_EQ(draws[0].first_index, 6u);   // the background of owner 5
  EXPECT_EQ(draws[1].first_index, 12u);  // owner 6's mesh
  EXPECT_EQ(draws[2].first_index, 0u);   // the label, last
}

TEST(Drawables, LinesBecomeCapsulesAndPointsDiscs) {
  LineDrawable line;
  line.points_mm = {{0, 0, 0}, {10, 0, 0}, {10, 10, 0}};
  line.width_mm = 4;
  EXPECT_EQ(line_segments(line).size(), 2u);
  line.closed = true;
  auto closed = line_segments(line);
  ASSERT_EQ(closed.size(), 3u);
  EXPECT_FLOAT_EQ(closed[0].a.w, 2.0f);
  EXPECT_EQ(closed[2].b, glm::vec4(0, 0, 0, 2));
  PointsDrawable p;
  p.points_mm = {{1, 2, 3}};
  auto disc = point_discs(p);
  ASSERT_EQ(disc.size(), 1u);
  EXPECT_EQ(disc[0].a, disc[0].b);
}

TEST(Drawables, LabelsAreUnlitQuadsOnTheirPlane) {
  LabelDrawable label;
  label.text = "HI";
  label.origin_mm = {5, 0, 0};
  std::vector<MeshVertex> v;
  std::vector<std::uint32_t> idx;
  label_mesh(label, v, idx);
  ASSERT_FALSE(v.empty());
  EXPECT_EQ(idx.size() * 4, v.size() * 6);
  for (const MeshVertex& m : v) {
    EXPECT_FLOAT_EQ(m.position.x, 5.0f);  // on the plane X = 5 (right = +Y, up = +Z)
    EXPECT_LE(m.position.z, 0.0f);        // below the top-left origin
  }
  EXPECT_GT(label_width_mm("HI", 20.0f), 10.0f);
}

TEST(DrawableSync, RebuildsOnlyChangedEntitiesAndDropsRemovedOnes) {
  ecs::Registry r;
  const ecs::Entity a = r.create(), b = r.create();
  LineDrawable line;
  line.points_mm = {{0, 0, 0}, {0, 10, 0}};
  r.emplace<LineDrawable>(a, line);
  r.emplace<LineDrawable>(b, line);
  MeshDrawable mesh;
  mesh.positions_mm = {{0, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  mesh.indices = {0, 1, 2};
  r.emplace<MeshDrawable>(b, mesh);
  GeometryStore store;
  DrawableSync sync;
  auto run = [&] {
    return sync.sync(store, r.view<const LineDrawable>(), r.view<const PointsDrawable>(), r.view<const MeshDrawable>(),
                     r.view<const LabelDrawable>());
  };
  EXPECT_EQ(run(), 3u);
  (void)store.take_changes();
  EXPECT_EQ(run(), 0u);
  EXPECT_TRUE(store.take_changes().segments[0].empty());
  r.get<LineDrawable>(a).revision = 1;
  EXPECT_EQ(run(), 1u);
  r.remove<MeshDrawable>(b);
  EXPECT_EQ(run(), 1u);
  EXPECT_FALSE(store.contains({b.raw(), kPartMesh}));
  r.get<LineDrawable>(a).visible = false;
  EXPECT_EQ(run(), 1u);
  EXPECT_EQ(store.live_segments(), 1u);
  r.destroy(a);
  EXPECT_EQ(run(), 1u);
  EXPECT_EQ(store.live_segments(), 1u);
}

TEST(DrawableSync, HudSitsOnTheScreenPlaneTopLeft) {
  GeometryStore store;
  DrawableSync sync;
  HudText hud;
  hud.lines = {"MODE: ROUGH SKETCH"};
  const ScreenRect screen{1600, 1200, 0};
  sync.sync_hud(store, hud, screen);
  ASSERT_TRUE(store.contains({kHudOwner, kPartLabel}));
  for (const MeshVertex& v : store.vertex_pool().first(8)) {
    EXPECT_FLOAT_EQ(v.position.x, 0.0f);
    EXPECT_LT(v.position.y, -600.0f);
    EXPECT_GT(v.position.z, 400.0f);
  }
  (void)store.take_changes();
  sync.sync_hud(store, hud, screen);  // same text: nothing to do
  EXPECT_TRUE(store.take_changes().vertices.empty());
}

TEST(ViewsFor, UntrackedEyesFallBackToTheDefaultViewingPosition) {
  input::EyePoints eyes;  // untracked
  const RenderViews v = views_for(eyes, ViewSetup{});
  EXPECT_FALSE(v.head_tracked);
  EXPECT_DOUBLE_EQ(v.views.left.eye_mm.x, kDefaultViewingDistanceMm);
  eyes.tracked = true;
  eyes.left_mm = {800, -30, 100};
  eyes.right_mm = {800, 34, 100};
  const RenderViews t = views_for(eyes, ViewSetup{});
  EXPECT_TRUE(t.head_tracked);
  EXPECT_DOUBLE_EQ(t.views.centre.eye_mm.y, 2.0);
}

TEST(StereoOutputs, LayoutsAndNames) {
  EXPECT_EQ(output_layout(StereoOutput::SideBySide, 640, 480).width, 1280u);
  EXPECT_EQ(output_layout(StereoOutput::SideBySideHalf, 640, 480).width, 640u);
  EXPECT_EQ(output_layout(StereoOutput::TopBottom, 640, 480).height, 960u);
  EXPECT_EQ(output_layout(StereoOutput::QuadBuffer, 640, 480).layers, 2u);
  for (StereoOutput o : kAllStereoOutputs) EXPECT_EQ(*parse_stereo_output(to_string(o)), o);
  auto bad = parse_stereo_output("3d");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("side-by-side"), std::string::npos);
}

}  // namespace
}  // namespace spatial::render
