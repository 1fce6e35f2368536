#include "mlei/core/csv.hpp"

#include <charconv>
#include <cmath>

#include "mlei/core/error.hpp"

namespace mlei {

CsvWriter::CsvWriter(std::ostream& out, std::vector<std::string> header) : out_(out), columns_(header.size()) {
  require(columns_ > 0, "csv: the header needs at least one column");
  write_fields(header);
}

void CsvWriter::row(const std::vector<std::string>& fields) {
  require(fields.size() == columns_, "csv: row has " + std::to_string(fields.size()) + " fields, header has " +
                                         std::to_string(columns_));
  write_fields(fields);
}

void CsvWriter::write_fields(const std::vector<std::string>& fields) {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) out_ << ',';
    const std::string& f = fields[i];
    if (f.find_first_of(",\"\n\r") == std::string::npos) {
      out_ << f;
    } else {
      out_ << '"';
      for (char c : f) out_ << (c == '"' ? "\"\"" : std::string(1, c));
      out_ << '"';
    }
  }
  out_ << '\n';
}

std::string CsvWriter::number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, end);
}

}  // namespace mlei
