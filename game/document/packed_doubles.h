#pragma once
// Packed float64 arrays in JSON: a json::binary with subtype 68 ('D') holding
// a little-endian u32 (0 for a flat vector, k for rows of k) and the numbers
// as IEEE-754 binary64, little-endian, row-major: the form the document
// database stores pen samples, points, knots and weights in
// (store/value_codec.h). The database loader hands such arrays to
// Document::put still packed (decode_value's `keep_packed`), which reads the
// numbers straight into its components, so opening a document builds no JSON
// tree per number. Everywhere else (history states, exports, hashes) the
// arrays are plain JSON.
#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>
#include <optional>

namespace spatial::document {

inline constexpr std::uint8_t kPackedDoublesTag = 68;  // 'D'

// A view of a packed array (valid while the JSON value lives).
struct PackedDoubles {
  std::uint32_t columns = 0;  // 0: a flat vector
  std::size_t count = 0;      // numbers in all
  const std::uint8_t* data = nullptr;
  [[nodiscard]] std::size_t rows() const { return columns == 0 ? count : count / columns; }
  [[nodiscard]] double at(std::size_t k) const {
    double d;
    std::memcpy(&d, data + 8 * k, 8);
    return d;
  }
};

// The packed array `j` is, if it is one (well formed: whole numbers, whole rows).
inline std::optional<PackedDoubles> packed_doubles(const nlohmann::json& j) {
  if (!j.is_binary()) return std::nullopt;
  const nlohmann::json::binary_t& b = j.get_binary();
  if (!b.has_subtype() || b.subtype() != kPackedDoublesTag || b.size() < 4 || (b.size() - 4) % 8 != 0)
    return std::nullopt;
  PackedDoubles p;
  std::memcpy(&p.columns, b.data(), 4);
  p.count = (b.size() - 4) / 8;
  if (p.columns > 0 && p.count % p.columns != 0) return std::nullopt;
  p.data = b.data() + 4;
  return p;
}

// `j` with every packed array in it made plain JSON again (arrays of numbers,
// or of rows of numbers); false if it holds a binary that is not a packed array.
inline bool unpack_doubles(nlohmann::json& j) {
  if (j.is_object() || j.is_array()) {
    for (auto& x : j)
      if (!unpack_doubles(x)) return false;
    return true;
  }
  if (!j.is_binary()) return true;
  const auto p = packed_doubles(j);
  if (!p) return false;
  nlohmann::json out = nlohmann::json::array();
  std::size_t k = 0;
  if (p->columns == 0) {
    for (; k < p->count; ++k) out.push_back(p->at(k));
  } else {
    for (std::size_t r = 0; r < p->rows(); ++r) {
      nlohmann::json row = nlohmann::json::array();
      for (std::uint32_t c = 0; c < p->columns; ++c) row.push_back(p->at(k++));
      out.push_back(std::move(row));
    }
  }
  j = std::move(out);
  return true;
}

}  // namespace spatial::document
