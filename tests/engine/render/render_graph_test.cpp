// Barrier planning of the render graph, without a device.
#include "engine/render/render_graph.h"

#include <gtest/gtest.h>

namespace spatial::render {
namespace {

RenderGraph::ImageInfo fake_image() { return {VK_NULL_HANDLE, VK_NULL_HANDLE, {}, VK_IMAGE_ASPECT_COLOR_BIT, 2}; }

TEST(RenderGraph, DerivesLayoutTransitionsFromDeclarations) {
  ResourceState color_state, out_state;
  RenderGraph g;
  const GraphImage color = g.import_image("eye colour", fake_image(), &color_state);
  const GraphImage out = g.import_image("output", fake_image(), &out_state);
  g.add_pass("scene", nullptr).use(color, Use::ColorWrite);
  g.add_pass("composite", nullptr).use(color, Use::Sampled).use(out, Use::ColorWrite);
  g.add_pass("readback", nullptr).use(out, Use::TransferSrc);
  ASSERT_TRUE(g.compile().ok());
  ASSERT_EQ(g.barriers_before(0).size(), 1u);
  EXPECT_EQ(g.barriers_before(0)[0].old_layout, VK_IMAGE_LAYOUT_UNDEFINED);
  EXPECT_EQ(g.barriers_before(0)[0].new_layout, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  // composite: colour attachment -> shader read (RAW), output undefined -> attachment.
  const auto& b = g.barriers_before(1);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0].resource, "eye colour");
  EXPECT_EQ(b[0].src_stages, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT);
  EXPECT_EQ(b[0].src_access, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
  EXPECT_EQ(b[0].dst_stages, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT);
  EXPECT_EQ(b[0].new_layout, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  ASSERT_EQ(g.barriers_before(2).size(), 1u);
  EXPECT_EQ(g.barriers_before(2)[0].new_layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  // The owner's state now records the last use, for the next frame.
  EXPECT_EQ(color_state.layout, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  EXPECT_EQ(out_state.layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
}

TEST(RenderGraph, WriteAfterReadAcrossFramesIsOrdered) {
  ResourceState pool;
  pool.has_contents = true;
  for (int frame = 0; frame < 2; ++frame) {
    RenderGraph g;
    const GraphBuffer b = g.import_buffer("segments", VK_NULL_HANDLE, &pool);
    g.add_pass("upload", nullptr).use(b, Use::TransferDst);
    g.add_pass("scene", nullptr).use(b, Use::VertexRead);
    ASSERT_TRUE(g.compile().ok());
    if (frame == 1) {
      // The copy waits for last frame's vertex reads (write after read) and its copy (write after write).
      ASSERT_EQ(g.barriers_before(0).size(), 1u);
      EXPECT_NE(g.barriers_before(0)[0].src_stages & VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT, 0u);
      EXPECT_EQ(g.barriers_before(0)[0].src_access, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    }
    ASSERT_EQ(g.barriers_before(1).size(), 1u);
    EXPECT_EQ(g.barriers_before(1)[0].src_access, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    EXPECT_EQ(g.barriers_before(1)[0].dst_access, VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT);
  }
}

TEST(RenderGraph, RepeatedReadsNeedNoSecondBarrier) {
  ResourceState s;
  RenderGraph g;
  const GraphBuffer b = g.import_buffer("vertices", VK_NULL_HANDLE, &s);
  g.add_pass("upload", nullptr).use(b, Use::TransferDst);
  g.add_pass("left", nullptr).use(b, Use::VertexRead);
  g.add_pass("right", nullptr).use(b, Use::VertexRead);
  ASSERT_TRUE(g.compile().ok());
  EXPECT_EQ(g.barriers_before(1).size(), 1u);
  EXPECT_EQ(g.barriers_before(2).size(), 0u);
}

TEST(RenderGraph, RefusesReadingWhatNothingWrote) {
  ResourceState s;
  RenderGraph g;
  const GraphImage img = g.import_image("shadow map", fake_image(), &s);
  g.add_pass("composite", nullptr).use(img, Use::Sampled);
  auto r = g.compile();
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("'composite' reads 'shadow map'"), std::string::npos);
}

TEST(RenderGraph, RefusesDeclaringAResourceTwiceInOnePass) {
  ResourceState s;
  RenderGraph g;
  const GraphImage img = g.import_image("target", fake_image(), &s);
  g.add_pass("odd", nullptr).use(img, Use::ColorWrite).use(img, Use::TransferDst);
  EXPECT_FALSE(g.compile().ok());
}

TEST(RenderGraphDeathTest, UndeclaredAccessNamesPassAndResource) {
  ResourceState a, b;
  RenderGraph g;
  const GraphImage declared = g.import_image("declared", fake_image(), &a);
  const GraphImage sneaky = g.import_image("eye depth", fake_image(), &b);
  (void)declared;
  // (No declared uses, so executing records no barrier into the null command buffer.)
  g.add_pass("scene", [sneaky](PassContext& ctx) { (void)ctx.image(sneaky); });
  ASSERT_TRUE(g.compile().ok());
  EXPECT_DEATH(g.execute(VK_NULL_HANDLE), "render pass 'scene' touches image 'eye depth' without declaring it");
}

}  // namespace
}  // namespace spatial::render
