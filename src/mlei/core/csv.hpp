#pragma once
// A small CSV writer (RFC 4180 quoting) for results that pandas and spreadsheets read as is.
#include <ostream>
#include <string>
#include <vector>

namespace mlei {

class CsvWriter {
 public:
  CsvWriter(std::ostream& out, std::vector<std::string> header);
  /// Writes one row; throws InputError if the number of fields differs from the header's.
  void row(const std::vector<std::string>& fields);
  std::size_t columns() const { return columns_; }

  /// Shortest text that reads back as the same double ("nan", "inf" for non-finite values).
  static std::string number(double value);

 private:
  void write_fields(const std::vector<std::string>& fields);
  std::ostream& out_;
  std::size_t columns_;
};

}  // namespace mlei
