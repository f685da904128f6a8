#include "calib/csv.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "calib/field_reader.h"
#include "engine/core/format.h"
#include "engine/core/json_text.h"

namespace spatial::calib {

namespace {
std::string trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return std::string(s);
}

std::vector<std::string> split(std::string_view line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= line.size(); ++i)
    if (i == line.size() || line[i] == ',') {
      out.push_back(trim(line.substr(start, i - start)));
      start = i + 1;
    }
  return out;
}
}  // namespace

Result<std::size_t> CsvTable::column(std::string_view wanted) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == wanted) return i;
  std::string have;
  for (const std::string& h : header) have += (have.empty() ? "" : ",") + h;
  return make_error(name + ": no column '" + std::string(wanted) + "' (header: " + have + ")");
}

Result<CsvTable> parse_csv(std::string_view text, std::string name) {
  CsvTable table;
  table.name = std::move(name);
  int line_no = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') {
      if (end == text.size()) break;
      continue;
    }
    std::vector<std::string> fields = split(line);
    if (table.header.empty()) {
      table.header = std::move(fields);
    } else {
      if (fields.size() != table.header.size())
        return make_error(table.name + ":" + std::to_string(line_no) + ": " + std::to_string(fields.size()) +
                          " fields, the header has " + std::to_string(table.header.size()));
      table.rows.push_back(std::move(fields));
      table.lines.push_back(line_no);
    }
    if (end == text.size()) break;
  }
  if (table.header.empty()) return make_error(table.name + ": empty file (no header row)");
  return table;
}

Result<CsvTable> read_csv(const std::string& path) {
  auto text = core::read_text_file(path, kMaxCsvBytes);
  if (!text) return text.error();
  return parse_csv(*text, path);
}

Result<std::vector<std::vector<double>>> numeric_columns(const CsvTable& table,
                                                         std::span<const std::string_view> names) {
  std::vector<std::size_t> index;
  for (std::string_view n : names) {
    auto c = table.column(n);
    if (!c) return c.error();
    index.push_back(*c);
  }
  std::vector<std::vector<double>> out;
  out.reserve(table.rows.size());
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    std::vector<double> row;
    for (std::size_t k = 0; k < index.size(); ++k) {
      const std::string& field = table.rows[r][index[k]];
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(field.c_str(), &end);
      if (field.empty() || end != field.c_str() + field.size() || errno == ERANGE || !std::isfinite(v))
        return make_error(table.name + ":" + std::to_string(table.lines[r]) + ": column '" + std::string(names[k]) +
                          "' is not a finite number ('" + field + "')");
      if (!limits::kLengthMm.contains(v))
        return make_error(table.name + ":" + std::to_string(table.lines[r]) + ": column '" + std::string(names[k]) +
                          "' is " + format_number(v) + ", outside " + describe_range(limits::kLengthMm, "") +
                          " (measurements are millimetres within 100 m)");
      row.push_back(v);
    }
    out.push_back(std::move(row));
  }
  return out;
}

}  // namespace spatial::calib
