#include "engine/render/geometry_store.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "engine/core/assert.h"

namespace spatial::render {

std::uint32_t pack_rgba(const glm::vec4& c) {
  auto byte = [](float v) { return static_cast<std::uint32_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
  return byte(c.r) | (byte(c.g) << 8) | (byte(c.b) << 16) | (byte(c.a) << 24);
}

std::uint32_t pack_unit_vector(const glm::vec3& n) {
  const float l1 = std::abs(n.x) + std::abs(n.y) + std::abs(n.z);
  float x = l1 > 0.0f ? n.x / l1 : 0.0f, y = l1 > 0.0f ? n.y / l1 : 0.0f;
  if (n.z < 0.0f) {  // fold the lower half over the diagonals
    const float fx = (1.0f - std::abs(y)) * (x >= 0.0f ? 1.0f : -1.0f);
    const float fy = (1.0f - std::abs(x)) * (y >= 0.0f ? 1.0f : -1.0f);
    x = fx;
    y = fy;
  }
  auto snorm = [](float v) {
    return static_cast<std::uint32_t>(static_cast<std::uint16_t>(
        static_cast<std::int16_t>(std::lround(std::clamp(v, -1.0f, 1.0f) * 32767.0f))));
  };
  return snorm(x) | (snorm(y) << 16);  // GLSL unpackSnorm2x16: x in the low half
}

std::uint64_t PoolChanges::elements(std::uint64_t capacity) const {
  if (full) return capacity;
  std::uint64_t n = 0;
  for (const ElementRange& r : ranges) n += r.count;
  return n;
}

template <class T>
std::uint64_t GeometryStore::Pool<T>::allocate(std::uint64_t count) {
  auto at = slots.allocate(count);
  if (!at) {
    const std::uint64_t old = data.size();
    const std::uint64_t wanted = std::max<std::uint64_t>({1024, 2 * old, old + count});
    slots.grow(wanted);
    data.resize(wanted, T{});
    changes.full = true;
    at = slots.allocate(count);
    SPATIAL_ASSERT(at.has_value(), "geometry pool: allocation failed after growing");
  }
  mark(*at, count);
  return *at;
}

template <class T>
void GeometryStore::Pool<T>::release(std::uint64_t first, std::uint64_t count, const T& empty) {
  if (count == 0) return;
  slots.free(first);
  std::fill(data.begin() + static_cast<std::ptrdiff_t>(first), data.begin() + static_cast<std::ptrdiff_t>(first + count),
            empty);
  mark(first, count);
}

template <class T>
void GeometryStore::Pool<T>::mark(std::uint64_t first, std::uint64_t count) {
  if (!changes.full && count > 0) changes.ranges.push_back({first, count});
}

GeometryStore::GeometryStore() = default;

void GeometryStore::free_segments(Owner& o) {
  if (o.segment_count == 0) return;
  segments_[static_cast<std::size_t>(o.segment_layer)].release(o.segment_first, o.segment_count, SegmentInstance{});
  o.segment_count = 0;
}

void GeometryStore::free_mesh(Owner& o) {
  if (o.vertex_count > 0) vertices_.release(o.vertex_first, o.vertex_count, MeshVertex{});
  if (o.index_count > 0) indices_.release(o.index_first, o.index_count, 0u);
  o.vertex_count = o.index_count = 0;
}

void GeometryStore::set_segments(OwnerKey key, DrawLayer layer, std::span<const SegmentInstance> segments) {
  Owner& o = owners_[key];
  free_segments(o);
  if (segments.empty()) return;
  auto& pool = segments_[static_cast<std::size_t>(layer)];
  o.segment_layer = layer;
  o.segment_first = pool.allocate(segments.size());
  o.segment_count = segments.size();
  std::copy(segments.begin(), segments.end(), pool.data.begin() + static_cast<std::ptrdiff_t>(o.segment_first));
}

void GeometryStore::set_mesh(OwnerKey key, DrawLayer layer, Material material, std::span<const MeshVertex> vertices,
                             std::span<const std::uint32_t> indices) {
  for (std::uint32_t i : indices)
    SPATIAL_ASSERT(i < vertices.size(), "set_mesh: index " + std::to_string(i) + " past the vertices");
  Owner& o = owners_[key];
  free_mesh(o);
  if (vertices.empty() || indices.empty()) return;
  o.mesh_layer = layer;
  o.material = material;
  o.vertex_first = vertices_.allocate(vertices.size());
  o.vertex_count = vertices.size();
  std::copy(vertices.begin(), vertices.end(), vertices_.data.begin() + static_cast<std::ptrdiff_t>(o.vertex_first));
  o.index_first = indices_.allocate(indices.size());
  o.index_count = indices.size();
  std::copy(indices.begin(), indices.end(), indices_.data.begin() + static_cast<std::ptrdiff_t>(o.index_first));
}

void GeometryStore::remove(OwnerKey key) {
  auto it = owners_.find(key);
  if (it == owners_.end()) return;
  free_segments(it->second);
  free_mesh(it->second);
  owners_.erase(it);
}

std::vector<OwnerKey> GeometryStore::keys() const {
  std::vector<OwnerKey> out;
  out.reserve(owners_.size());
  for (const auto& [k, o] : owners_) out.push_back(k);
  return out;
}

std::span<const SegmentInstance> GeometryStore::segments(DrawLayer layer) const {
  const auto& pool = segments_[static_cast<std::size_t>(layer)];
  return std::span<const SegmentInstance>(pool.data).first(pool.slots.high_water());
}

std::span<const SegmentInstance> GeometryStore::segment_pool(DrawLayer layer) const {
  return segments_[static_cast<std::size_t>(layer)].data;
}

std::vector<MeshDraw> GeometryStore::mesh_draws(DrawLayer layer) const {
  std::vector<std::pair<std::uint32_t, MeshDraw>> parts;  // (owner part, draw)
  for (const auto& [k, o] : owners_)
    if (o.index_count > 0 && o.mesh_layer == layer)
      parts.push_back({k.part, {static_cast<std::uint32_t>(o.index_first), static_cast<std::uint32_t>(o.index_count),
                                static_cast<std::int32_t>(o.vertex_first), o.material, o.mesh_layer}});
  // A stable order (the map's is not): by part, so an owner's text (a higher
  // part, render_prep.h) comes after every mesh of its layer — a menu label is
  // drawn on its icon in the Overlay layer, whatever their places in the pools
  // — then by position in the pools.
  std::sort(parts.begin(), parts.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first < b.first : a.second.first_index < b.second.first_index;
  });
  std::vector<MeshDraw> out;
  out.reserve(parts.size());
  for (const auto& p : parts) out.push_back(p.second);
  return out;
}

std::size_t GeometryStore::live_segments() const {
  std::size_t n = 0;
  for (const auto& [k, o] : owners_) n += o.segment_count;
  return n;
}

namespace {
void coalesce(PoolChanges& c) {
  if (c.full) {
    c.ranges.clear();
    return;
  }
  std::sort(c.ranges.begin(), c.ranges.end(), [](const ElementRange& a, const ElementRange& b) { return a.first < b.first; });
  std::vector<ElementRange> merged;
  for (const ElementRange& r : c.ranges) {
    if (!merged.empty() && r.first <= merged.back().first + merged.back().count) {
      const std::uint64_t end = std::max(merged.back().first + merged.back().count, r.first + r.count);
      merged.back().count = end - merged.back().first;
    } else {
      merged.push_back(r);
    }
  }
  c.ranges = std::move(merged);
}
}  // namespace

StoreChanges GeometryStore::take_changes() {
  StoreChanges out;
  for (std::size_t l = 0; l < kDrawLayerCount; ++l) {
    coalesce(segments_[l].changes);
    out.segments[l] = std::exchange(segments_[l].changes, PoolChanges{});
  }
  coalesce(vertices_.changes);
  coalesce(indices_.changes);
  out.vertices = std::exchange(vertices_.changes, PoolChanges{});
  out.indices = std::exchange(indices_.changes, PoolChanges{});
  return out;
}

}  // namespace spatial::render
