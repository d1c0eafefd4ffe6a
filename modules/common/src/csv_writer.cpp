#include "lightnav/common/csv_writer.h"

#include <stdexcept>

#include "lightnav/common/text.h"

namespace lightnav {

CsvTable::CsvTable(std::vector<std::string> header) : header_(std::move(header)) {}

CsvTable& CsvTable::row() {
  rows_.emplace_back();
  rows_.back().reserve(header_.size());
  return *this;
}

CsvTable& CsvTable::cell(double v) {
  rows_.back().push_back(formatNumber(v));
  return *this;
}

CsvTable& CsvTable::cell(const std::string& v) {
  const bool quote = v.find_first_of(",\"\n") != std::string::npos;
  if (!quote) {
    rows_.back().push_back(v);
  } else {
    std::string q = "\"";
    for (char c : v) q += (c == '"') ? std::string("\"\"") : std::string(1, c);
    rows_.back().push_back(q + "\"");
  }
  return *this;
}

CsvTable& CsvTable::cell(bool v) {
  rows_.back().push_back(v ? "true" : "false");
  return *this;
}

std::string CsvTable::str() const {
  auto join = [](const std::vector<std::string>& f) {
    std::string line;
    for (std::size_t i = 0; i < f.size(); ++i) line += (i ? "," : "") + f[i];
    return line + "\n";
  };
  std::string out = join(header_);
  for (const auto& r : rows_) {
    if (r.size() != header_.size()) throw std::logic_error("CsvTable: row with wrong cell count");
    out += join(r);
  }
  return out;
}

}  // namespace lightnav
