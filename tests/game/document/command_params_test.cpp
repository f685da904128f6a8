// Typed command parameters (game/document/command_params.h): decoding with
// refusals that name the field, defaults and optionals, the generated
// schemas, and every registered command typed.
#include "game/document/command_params.h"
#include "game/document/drawing_commands.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include "game/document/editor.h"

namespace spatial::document {
namespace {

using nlohmann::json;

struct Example {
  ObjectId target = 0;
  std::vector<ObjectId> others;
  std::size_t index = 0;
  double width_mm = 1.0;
  std::optional<int> degree;
  geom::Vec3 at{0.0};
  std::vector<geom::Vec3> path;
  param::Rgba colour{0.1, 0.1, 0.1, 1.0};
  std::vector<PenSample> samples;
  bool closed = false;
  std::string name = "untitled";
  static constexpr auto fields() {
    using P = Example;
    return std::tuple{param::id("target", &P::target, "the object").required(),
                      param::ids("others", &P::others, "more objects"),
                      param::index("index", &P::index, "a point"),
                      param::number("width_mm", &P::width_mm, "a width", 0.0, 10.0, /*above_lo=*/true),
                      param::integer("degree", &P::degree, "a degree", 1, 7),
                      param::point("at", &P::at, "a place"),
                      param::points("path", &P::path, "a path", 3),
                      param::colour("colour", &P::colour, "a colour"),
                      param::samples("samples", &P::samples, "pen samples"),
                      param::flag("closed", &P::closed, "closed or not"),
                      param::text("name", &P::name, "a name")};
  }
};

std::string refusal(const json& j) {
  auto r = param::decode_params<Example>(j);
  return r ? std::string("(accepted)") : r.error().message;
}

#define EXPECT_REFUSED_WITH(params, text)                                                                   \
  do {                                                                                                     \
    const std::string m = refusal(params);                                                                 \
    EXPECT_NE(m.find(text), std::string::npos) << "for " << json(params).dump() << ": " << m;              \
  } while (0)

TEST(CommandParams, DecodesEveryKindAndKeepsDefaults) {
  auto r = param::decode_params<Example>({{"target", 7},
                                          {"others", 9},
                                          {"width_mm", 2.5},
                                          {"at", {1, 2, 3}},
                                          {"samples", {{0.0, 1, 2, 3}, {0.1, 1, 2, 4, 1, 0, 0, 0}}},
                                          {"closed", true}});
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->target, 7u);
  EXPECT_EQ(r->others, std::vector<ObjectId>{9});  // one id is a list of one
  EXPECT_EQ(r->width_mm, 2.5);
  EXPECT_FALSE(r->degree.has_value()) << "an absent optional stays absent";
  EXPECT_EQ(r->at, geom::Vec3(1, 2, 3));
  ASSERT_EQ(r->samples.size(), 2u);
  EXPECT_EQ(r->samples[1].position.z, 4.0);
  EXPECT_TRUE(r->closed);
  EXPECT_EQ(r->name, "untitled") << "an absent field keeps the struct's default";
  EXPECT_EQ(r->index, 0u);
  auto list = param::decode_params<Example>({{"target", 1}, {"others", {2, 3}}, {"degree", 5}});
  ASSERT_TRUE(list);
  EXPECT_EQ(list->others, (std::vector<ObjectId>{2, 3}));
  EXPECT_EQ(list->degree, 5);
}

TEST(CommandParams, RefusalsNameTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  EXPECT_REFUSED_WITH(json::object(), "missing parameter 'target' (the object)");
  EXPECT_REFUSED_WITH(json({{"target", 1}, {"wdth_mm", 2}}), "unknown parameter 'wdth_mm' (it takes: target, others");
  EXPECT_REFUSED_WITH(json({{"target", -1}}), "target must be an object id");
  EXPECT_REFUSED_WITH(json({{"target", 1.5}}), "target must be an object id");
  EXPECT_REFUSED_WITH(json({{"target", 1}, {"others", {1, "two"}}}), "others must be an object id");
  EXPECT_REFUSED_WITH(json({{"target", 1}, {"index", 2.5}}), "index must be a non-negative integer, got 2.5");
  EXPECT_REFUSED_WITH(json({{"target", 1}, {"width_mm", 0}}), "width_mm must be in (0, 10], got 0");
  EXPECT_REFUSED_WITH(json({{"target", 1}, {"width_mm", nan}}), "width_mm must be in (0, 10]");
  EXPECT_REFUSED_WITH(json({{"target", 1}, {"width_mm", "wide"}}), "width_mm must be a number");
  EXPECT_REFUSED_WITH(json({{"target", 1}, {"degree", 9}}), "degree must be an integer in [1, 7], got 9");
  EXPECT_REFUSED_WITH(json({{"target", 1}, {"at", {1, 2}}}), "at must be [x, y, z]");
  EXPECT_REFUSED_WITH(json({{"target", 1}, {"at", {1, inf, 2}}}), "at must have finite coordinates");
  EXPECT_REFUSED_WITH(json({{"target", 1}, {"path", {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}}}}),
                      "path has 4 points, more than the 3 allowed");
  EXPECT_REFUSED_WITH(json({{"target", 1}, {"path", {{0, 0, 0}, {1, 0}}}}), "path[1] must be [x, y, z]");
  EXPECT_REFUSED_WITH(json({{"target", 1}, {"colour", {1, 0, 0, 2}}}), "colour must be [r, g, b, a], each in [0, 1]");
  EXPECT_REFUSED_WITH(json({{"target", 1}, {"samples", {{0, 1, 2}}}}), "samples[0] is [0,1,2]");
  EXPECT_REFUSED_WITH(json({{"target", 1}, {"samples", {{0, 1, 2, 3, 0, 0, 0, 0}}}}),
                      "samples[0]'s orientation is a zero quaternion");
  EXPECT_REFUSED_WITH(json({{"target", 1}, {"closed", 1}}), "closed must be true or false");
  EXPECT_REFUSED_WITH(json({{"target", 1}, {"name", 3}}), "name must be a string");
  EXPECT_REFUSED_WITH(json::array(), "parameters must be a JSON object");
}

TEST(CommandParams, TheSchemaDescribesTheStruct) {
  const json s = param::params_schema<Example>();
  EXPECT_EQ(s["type"], "object");
  EXPECT_EQ(s["additionalProperties"], false);
  EXPECT_EQ(s["required"], json::array({"target"}));
  ASSERT_EQ(s["properties"].size(), 11u);
  EXPECT_EQ(s["properties"]["width_mm"]["exclusiveMinimum"], 0.0);
  EXPECT_EQ(s["properties"]["width_mm"]["maximum"], 10.0);
  EXPECT_EQ(s["properties"]["degree"]["minimum"], 1);
  EXPECT_EQ(s["properties"]["degree"]["maximum"], 7);
  EXPECT_EQ(s["properties"]["at"]["minItems"], 3);
  EXPECT_EQ(s["properties"]["path"]["maxItems"], 3);
  EXPECT_EQ(s["properties"]["name"]["description"], "a name");
  EXPECT_TRUE(s["properties"]["others"].contains("oneOf"));
}

// Every command the editor knows is typed: it has a schema, refuses a
// parameter it does not take and names a missing required one.
TEST(CommandParams, EveryCommandIsTypedAndRefusesWhatItDoesNotTake) {
  ecs::Registry reg;
  Document doc(reg);
  Editor editor(doc);
  std::set<std::string> seen;
  for (const CommandInfo& c : CommandRegistry::entries()) {
    SCOPED_TRACE(std::string(c.id));
    EXPECT_TRUE(seen.insert(std::string(c.id)).second) << "registered twice";
    ASSERT_NE(c.schema, nullptr) << "its parameters are not typed";
    const json schema = c.schema();
    ASSERT_TRUE(schema["properties"].is_object());
    for (auto it = schema["properties"].begin(); it != schema["properties"].end(); ++it)
      EXPECT_FALSE(it->value("description", "").empty()) << it.key() << " has no description";
    auto unknown = editor.execute(c.id, {{"no_such_parameter", 1}});
    ASSERT_FALSE(unknown);
    EXPECT_NE(unknown.error().message.find("unknown parameter 'no_such_parameter'"), std::string::npos)
        << unknown.error().message;
    if (schema.contains("required")) {
      auto missing = editor.execute(c.id, json::object());
      ASSERT_FALSE(missing);
      EXPECT_NE(missing.error().message.find("missing parameter '"), std::string::npos) << missing.error().message;
    }
  }
  EXPECT_GE(seen.size(), 30u);
  EXPECT_EQ(doc.size(), 0u) << "a refused command changes nothing";
  EXPECT_EQ(editor.history().size(), 0u);
}

}  // namespace
}  // namespace spatial::document

namespace spatial::document {
namespace {

// Typed submission (drawing_commands.h): a tool's struct encodes to the JSON its command decodes
// back into an equal struct; fields left at their defaults stay out of the JSON.
TEST(TypedCommands, EncodeThenDecodeGivesTheSameParameters) {
  CurveCreate c;
  c.points = {{0, 0, 0}, {10, 5, 0}, {20, 0, 3}};
  c.degree = 1;
  c.colour = param::Rgba{0.85, 0.15, 0.1, 1.0};
  c.width_mm = 4.0;
  const nlohmann::json j = param::encode_params(c);
  EXPECT_EQ(j, nlohmann::json::parse(R"({"points": [[0,0,0],[10,5,0],[20,0,3]], "degree": 1,
                                         "colour": [0.85,0.15,0.1,1.0], "width_mm": 4.0})"));
  auto back = param::decode_params<CurveCreate>(j);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->points, c.points);
  EXPECT_EQ(back->degree, 1);
  EXPECT_EQ(back->colour, c.colour);
  EXPECT_EQ(back->width_mm, c.width_mm);
  EXPECT_EQ(back->layer, 0u);
  // The defaults: only the required points.
  CurveCreate plain;
  plain.points = {{0, 0, 0}, {1, 0, 0}};
  EXPECT_EQ(param::encode_params(plain), nlohmann::json::parse(R"({"points": [[0,0,0],[1,0,0]]})"));
  // The command takes it as any request.
  ecs::Registry registry;
  Document doc(registry);
  Editor editor(doc);
  auto done = editor.execute(std::string(CurveCreate::kCommand), param::encode_params(c));
  ASSERT_TRUE(done) << done.error().message;
  EXPECT_EQ(doc.registry().get<Curve>(doc.entity(done->created.at(0))).degree, 1);
}

}  // namespace
}  // namespace spatial::document
