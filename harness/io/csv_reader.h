// Reading back the numeric CSV tables salsa writes (a dataset's ticks.csv,
// scans.csv, ...): a header line that must be the expected one, then rows of
// comma-separated fields, each row as many as the header. Numbers parse whole
// (std::from_chars: the shortest exact form reads back bit for bit; "nan",
// "inf" accepted where a double is), or CsvFormatError names the line, the
// column and the text. No quoting: these tables hold no text fields but the
// ones the caller reads as plain names.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace salsa::harness {

struct CsvFormatError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class CsvTable {
 public:
  // `expected_header` without its line break. An empty text, another header,
  // a row with another field count or a missing final line break: CsvFormatError
  // ("line 3: ...").
  static CsvTable Parse(std::string_view text, std::string_view expected_header);

  std::size_t rows() const { return rows_.size(); }
  std::size_t columns() const { return header_.size(); }
  // The field as written; its line number in the file (the header is line 1).
  std::string_view Text(std::size_t row, std::size_t column) const;
  int Line(std::size_t row) const { return static_cast<int>(row) + 2; }
  double Double(std::size_t row, std::size_t column) const;
  // An integer in [min, max].
  std::int64_t Int(std::size_t row, std::size_t column, std::int64_t min, std::int64_t max) const;

 private:
  [[noreturn]] void Fail(std::size_t row, std::size_t column, const std::string& what) const;
  std::vector<std::string_view> header_;
  std::vector<std::vector<std::string_view>> rows_;
};

}  // namespace salsa::harness
