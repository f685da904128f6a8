#pragma once
// The bytes a document value is stored as in a .ssk database (document_store.h).
//
// Layout (docs/FILE_FORMAT.md, "Values"): CBOR (RFC 8949) of the JSON value,
// except that every array of two or more floating-point numbers, and every
// array of two or more arrays of floating-point numbers all of the same length
// k >= 1, is a CBOR byte string tagged 68 ('D'): a little-endian u32 (0 for a
// flat vector, k for rows of k) followed by the numbers as IEEE-754 binary64,
// little-endian, row-major. Pen samples ([[t, x, y, z, qw, qx, qy, qz], ...]),
// control points, knots and weights are such arrays, so they are stored as
// plain doubles: 8 bytes a number instead of about 18 characters of JSON text.
//
// Exact: decode(encode(v)) == v, and it dumps to the same JSON text (numbers
// keep their type; only arrays whose every number is floating point are packed).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/result.h"
#include "game/document/packed_doubles.h"

namespace spatial::document::store {

inline constexpr std::uint8_t kPackedDoublesTag = document::kPackedDoublesTag;  // 'D'

std::vector<std::uint8_t> encode_value(const nlohmann::json& value);
// An error (naming `what`) for bytes that are not such a value. keep_packed:
// the packed arrays stay packed (json::binary, packed_doubles.h), for
// Document::put to read directly.
Result<nlohmann::json> decode_value(std::span<const std::uint8_t> bytes, const std::string& what,
                                    bool keep_packed = false);

// Whether `text` is well-formed UTF-8 (what JSON text must be: a document's
// strings are dumped as JSON, so a stored string of any other bytes is damage).
bool is_utf8(std::string_view text);

// FNV-1a 64 of the bytes (the store finds equal values by it, then compares).
std::uint64_t value_hash(std::span<const std::uint8_t> bytes);

}  // namespace spatial::document::store
