#pragma once
// Small CSV reader for calibration data: a header row, comma-separated
// fields, '#' comment lines and blank lines ignored. Errors name the file, the
// line and the column.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/result.h"

namespace spatial::calib {

struct CsvTable {
  std::string name;  // for messages (the file path)
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;  // 1-based source line of each row

  // Index of a column, or an error naming the missing column and the header.
  Result<std::size_t> column(std::string_view name) const;
};

Result<CsvTable> parse_csv(std::string_view text, std::string name);
inline constexpr std::size_t kMaxCsvBytes = std::size_t{256} << 20;
Result<CsvTable> read_csv(const std::string& path);

// The named columns as finite numbers within limits::kLengthMm (+-1e5: every
// calibration measurement is millimetres, a grid index or a quaternion
// component), rows x names.size().
Result<std::vector<std::vector<double>>> numeric_columns(const CsvTable& table,
                                                         std::span<const std::string_view> names);

}  // namespace spatial::calib
