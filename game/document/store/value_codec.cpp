#include "game/document/store/value_codec.h"

#include <bit>
#include <cstring>

namespace spatial::document::store {

using nlohmann::json;

namespace {

static_assert(std::endian::native == std::endian::little, "the packed layout is written as the machine holds it");

bool all_floats(const json& a) {
  for (const json& x : a)
    if (!x.is_number_float()) return false;
  return true;
}

// 0: not packable; otherwise 1 + the row length (1 for a flat vector).
std::size_t packable(const json& a) {
  if (!a.is_array() || a.size() < 2) return 0;
  if (a.front().is_number_float()) return all_floats(a) ? 1 : 0;
  if (!a.front().is_array() || a.front().empty()) return 0;
  const std::size_t k = a.front().size();
  for (const json& row : a)
    if (!row.is_array() || row.size() != k || !all_floats(row)) return 0;
  return 1 + k;
}

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
  out.insert(out.end(), p, p + 4);
}

json pack(const json& v) {
  if (v.is_object()) {
    json out = json::object();
    for (auto it = v.begin(); it != v.end(); ++it) out[it.key()] = pack(it.value());
    return out;
  }
  if (!v.is_array()) return v;
  if (const std::size_t p = packable(v)) {
    const std::uint32_t cols = p == 1 ? 0u : static_cast<std::uint32_t>(p - 1);
    std::vector<std::uint8_t> bytes;
    bytes.reserve(4 + 8 * v.size() * (cols == 0 ? 1 : cols));
    put_u32(bytes, cols);
    auto put = [&](double d) {
      const auto* b = reinterpret_cast<const std::uint8_t*>(&d);
      bytes.insert(bytes.end(), b, b + 8);
    };
    for (const json& x : v) {
      if (cols == 0) {
        put(x.get<double>());
      } else {
        for (const json& y : x) put(y.get<double>());
      }
    }
    return json::binary(std::move(bytes), kPackedDoublesTag);
  }
  json out = json::array();
  for (const json& x : v) out.push_back(pack(x));
  return out;
}

Result<json> unpack(const json& v, const std::string& what, bool keep_packed) {
  if (v.is_string() && !is_utf8(v.get_ref<const std::string&>()))
    return make_error(what + ": a text that is not UTF-8");
  if (v.is_object()) {
    json out = json::object();
    for (auto it = v.begin(); it != v.end(); ++it) {
      if (!is_utf8(it.key())) return make_error(what + ": a field name that is not UTF-8");
      auto x = unpack(it.value(), what, keep_packed);
      if (!x) return x.error();
      out[it.key()] = std::move(*x);
    }
    return out;
  }
  if (v.is_array()) {
    json out = json::array();
    for (const json& x : v) {
      auto y = unpack(x, what, keep_packed);
      if (!y) return y.error();
      out.push_back(std::move(*y));
    }
    return out;
  }
  if (!v.is_binary()) return v;
  const json::binary_t& b = v.get_binary();
  if (!b.has_subtype() || b.subtype() != kPackedDoublesTag)
    return make_error(what + ": a byte string that is not packed numbers (tag " +
                      (b.has_subtype() ? std::to_string(b.subtype()) : std::string("none")) + ")");
  if (b.size() < 4) return make_error(what + ": packed numbers without their header");
  std::uint32_t cols = 0;
  std::memcpy(&cols, b.data(), 4);
  const std::size_t count = (b.size() - 4) / 8;
  if ((b.size() - 4) % 8 != 0) return make_error(what + ": packed numbers of a length that is not 8 bytes each");
  if (cols > 0 && count % cols != 0)
    return make_error(what + ": " + std::to_string(count) + " packed numbers do not fill rows of " +
                      std::to_string(cols));
  if (keep_packed) return v;  // checked; read by Document::put as it is (packed_doubles.h)
  json out = json::array();
  const std::uint8_t* p = b.data() + 4;
  auto next = [&] {
    double d;
    std::memcpy(&d, p, 8);
    p += 8;
    return d;
  };
  if (cols == 0) {
    for (std::size_t k = 0; k < count; ++k) out.push_back(next());
  } else {
    for (std::size_t r = 0; r < count / cols; ++r) {
      json row = json::array();
      for (std::uint32_t c = 0; c < cols; ++c) row.push_back(next());
      out.push_back(std::move(row));
    }
  }
  return out;
}

}  // namespace

std::vector<std::uint8_t> encode_value(const json& value) { return json::to_cbor(pack(value)); }

Result<json> decode_value(std::span<const std::uint8_t> bytes, const std::string& what, bool keep_packed) {
  json raw;
  try {
    raw = json::from_cbor(bytes.begin(), bytes.end(), true, true, json::cbor_tag_handler_t::store);
  } catch (const json::exception& e) {
    return make_error(what + ": not a stored value (" + std::string(e.what()) + ")");
  }
  return unpack(raw, what, keep_packed);
}

bool is_utf8(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t n = 0;
    std::uint32_t cp = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xe0) == 0xc0) {
      n = 1, cp = c & 0x1f;
    } else if ((c & 0xf0) == 0xe0) {
      n = 2, cp = c & 0x0f;
    } else if ((c & 0xf8) == 0xf0) {
      n = 3, cp = c & 0x07;
    } else {
      return false;
    }
    if (i + n >= s.size()) return false;  // cut short
    for (std::size_t k = 1; k <= n; ++k) {
      const auto d = static_cast<unsigned char>(s[i + k]);
      if ((d & 0xc0) != 0x80) return false;
      cp = (cp << 6) | (d & 0x3f);
    }
    // Overlong forms, surrogates and code points past U+10FFFF are not UTF-8.
    if ((n == 1 && cp < 0x80) || (n == 2 && cp < 0x800) || (n == 3 && cp < 0x10000) || cp > 0x10ffff ||
        (cp >= 0xd800 && cp <= 0xdfff))
      return false;
    i += n + 1;
  }
  return true;
}

std::uint64_t value_hash(std::span<const std::uint8_t> bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::uint8_t b : bytes) h = (h ^ b) * 1099511628211ull;
  return h;
}

}  // namespace spatial::document::store
