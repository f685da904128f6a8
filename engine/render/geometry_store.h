#pragma once
// GeometryStore: the CPU side of what the GPU draws, kept in pools that mirror
// the GPU buffers slot for slot, so that only what changed is uploaded.
//
// Each owner (an entity's drawable part) has at most one block of segment
// instances in one layer and one mesh (vertices + indices). Replacing an
// owner's data frees its old block (the slots become empty instances the
// vertex shader discards) and writes a new one; take_changes() hands the
// renderer the element ranges written since the last call, coalesced, or
// "full" after a pool grew. Pure CPU code, unit-tested without a device.
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "engine/gpu/offset_allocator.h"

namespace spatial::render {

// A capsule: the segment a-b swept by a sphere of radius a.w (mm), drawn as a
// camera-facing quad, shaded like a tube. a == b draws a disc (a point).
// a.w < 0 marks an empty slot. Where the segment joins its polyline's
// neighbour, joint_a / joint_b hold the joint's bisecting plane (the normal
// dir_before + dir_after, octahedral, snorm16 x 2): blended layers cut each
// capsule there, so neighbours cover their shared joint exactly once (no
// darker dot at every joint of a semi-transparent line). Opaque tubes need
// no cut: their fragments' true depths resolve the overlap.
struct SegmentInstance {
  glm::vec4 a{0.0f, 0.0f, 0.0f, -1.0f};
  glm::vec4 b{0.0f};
  std::uint32_t rgba = 0;   // R in the low byte (VK_FORMAT_R8G8B8A8_UNORM)
  std::uint32_t flags = 0;  // SegmentFlags
  std::uint32_t joint_a = 0, joint_b = 0;
};
static_assert(sizeof(SegmentInstance) == 48);

enum SegmentFlags : std::uint32_t {
  kSegmentFlat = 1u << 0,     // no tube shading (HUD, menu)
  kSegmentMinPixel = 1u << 1, // never thinner than the view's minimum pixel radius
  kSegmentJointA = 1u << 2,   // joint_a holds a joint's plane
  kSegmentJointB = 1u << 3,   // joint_b holds a joint's plane
};

// A unit vector as two snorm16 (octahedral mapping; GLSL: unpackSnorm2x16 + decode).
std::uint32_t pack_unit_vector(const glm::vec3& n);

struct MeshVertex {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};
  std::uint32_t rgba = 0xffffffffu;
};
static_assert(sizeof(MeshVertex) == 28);

enum class DrawLayer : std::uint8_t { Opaque = 0, Transparent = 1, Overlay = 2 };
inline constexpr std::size_t kDrawLayerCount = 3;

enum class Material : std::uint32_t {
  Shaded = 0,  // two-sided headlight Lambert + specular
  Zebra = 1,   // reflection lines (stripes of a striped environment reflected in the surface)
  Unlit = 2,   // flat colour (text, icons)
};

struct MeshDraw {
  std::uint32_t first_index = 0;
  std::uint32_t index_count = 0;
  std::int32_t vertex_offset = 0;
  Material material = Material::Shaded;
  DrawLayer layer = DrawLayer::Opaque;
};

std::uint32_t pack_rgba(const glm::vec4& color);

struct OwnerKey {
  std::uint64_t owner = 0;
  std::uint32_t part = 0;
  friend bool operator==(const OwnerKey&, const OwnerKey&) = default;
};
struct OwnerKeyHash {
  std::size_t operator()(const OwnerKey& k) const noexcept { return std::hash<std::uint64_t>{}(k.owner * 31 + k.part); }
};

struct ElementRange {
  std::uint64_t first = 0;
  std::uint64_t count = 0;
};

struct PoolChanges {
  bool full = false;                  // the pool grew: upload everything up to capacity
  std::vector<ElementRange> ranges;   // else these, sorted and coalesced
  [[nodiscard]] bool empty() const { return !full && ranges.empty(); }
  [[nodiscard]] std::uint64_t elements(std::uint64_t capacity) const;
};

struct StoreChanges {
  PoolChanges segments[kDrawLayerCount];
  PoolChanges vertices;
  PoolChanges indices;
};

class GeometryStore {
 public:
  GeometryStore();

  void set_segments(OwnerKey key, DrawLayer layer, std::span<const SegmentInstance> segments);
  void set_mesh(OwnerKey key, DrawLayer layer, Material material, std::span<const MeshVertex> vertices,
                std::span<const std::uint32_t> indices);
  void remove(OwnerKey key);
  [[nodiscard]] bool contains(OwnerKey key) const { return owners_.contains(key); }
  [[nodiscard]] std::vector<OwnerKey> keys() const;

  // The pool's slots up to the highest one in use (empty slots are discarded instances).
  [[nodiscard]] std::span<const SegmentInstance> segments(DrawLayer layer) const;
  [[nodiscard]] std::span<const SegmentInstance> segment_pool(DrawLayer layer) const;  // whole capacity
  [[nodiscard]] std::span<const MeshVertex> vertex_pool() const { return vertices_.data; }
  [[nodiscard]] std::span<const std::uint32_t> index_pool() const { return indices_.data; }
  [[nodiscard]] std::vector<MeshDraw> mesh_draws(DrawLayer layer) const;
  [[nodiscard]] std::size_t live_segments() const;

  StoreChanges take_changes();

 private:
  template <class T>
  struct Pool {
    std::vector<T> data;
    gpu::OffsetAllocator slots{0};
    PoolChanges changes;
    std::uint64_t allocate(std::uint64_t count);
    void release(std::uint64_t first, std::uint64_t count, const T& empty);
    void mark(std::uint64_t first, std::uint64_t count);
  };
  struct Owner {
    DrawLayer segment_layer = DrawLayer::Opaque;
    std::uint64_t segment_first = 0, segment_count = 0;
    std::uint64_t vertex_first = 0, vertex_count = 0;
    std::uint64_t index_first = 0, index_count = 0;
    DrawLayer mesh_layer = DrawLayer::Opaque;
    Material material = Material::Shaded;
  };
  void free_segments(Owner& o);
  void free_mesh(Owner& o);

  Pool<SegmentInstance> segments_[kDrawLayerCount];
  Pool<MeshVertex> vertices_;
  Pool<std::uint32_t> indices_;
  std::unordered_map<OwnerKey, Owner, OwnerKeyHash> owners_;
};

}  // namespace spatial::render
