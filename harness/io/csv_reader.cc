#include "harness/io/csv_reader.h"

#include <fmt/format.h>

#include <charconv>

namespace salsa::harness {
namespace {

std::vector<std::string_view> Split(std::string_view line) {
  std::vector<std::string_view> out;
  for (std::size_t start = 0;;) {
    const std::size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma == std::string_view::npos ? comma : comma - start));
    if (comma == std::string_view::npos) return out;
    start = comma + 1;
  }
}

// At most 40 printable characters of a field, for messages.
std::string Shown(std::string_view s) {
  std::string out;
  for (const char c : s.substr(0, 40)) out += (c >= 0x20 && c < 0x7f) ? c : '?';
  return s.size() > 40 ? out + "..." : out;
}

}  // namespace

CsvTable CsvTable::Parse(std::string_view text, std::string_view expected_header) {
  CsvTable t;
  if (text.empty()) throw CsvFormatError("the file is empty");
  if (text.back() != '\n') throw CsvFormatError("it ends in the middle of a line (truncated?)");
  std::size_t line_no = 1;
  for (std::size_t start = 0; start < text.size(); ++line_no) {
    const std::size_t end = text.find('\n', start);
    const std::string_view line = text.substr(start, end - start);
    start = end + 1;
    if (line_no == 1) {
      if (line != expected_header)
        throw CsvFormatError(fmt::format("line 1: the header is '{}', expected '{}'", Shown(line),
                                         Shown(expected_header)));
      t.header_ = Split(line);
      continue;
    }
    std::vector<std::string_view> fields = Split(line);
    if (fields.size() != t.header_.size())
      throw CsvFormatError(fmt::format("line {}: {} fields, the header has {}", line_no,
                                       fields.size(), t.header_.size()));
    t.rows_.push_back(std::move(fields));
  }
  return t;
}

std::string_view CsvTable::Text(std::size_t row, std::size_t column) const {
  return rows_.at(row).at(column);
}

void CsvTable::Fail(std::size_t row, std::size_t column, const std::string& what) const {
  throw CsvFormatError(fmt::format("line {}: {} '{}' {}", Line(row), header_.at(column),
                                   Shown(Text(row, column)), what));
}

double CsvTable::Double(std::size_t row, std::size_t column) const {
  const std::string_view s = Text(row, column);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size())
    Fail(row, column, "is not a number");
  return v;
}

std::int64_t CsvTable::Int(std::size_t row, std::size_t column, std::int64_t min,
                           std::int64_t max) const {
  const std::string_view s = Text(row, column);
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size())
    Fail(row, column, "is not an integer");
  if (v < min || v > max) Fail(row, column, fmt::format("is outside [{}, {}]", min, max));
  return v;
}

}  // namespace salsa::harness
