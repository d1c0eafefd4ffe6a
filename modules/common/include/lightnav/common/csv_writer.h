#pragma once
// CSV text built row by row; numbers via formatNumber so output is reproducible byte for byte.
// Fields holding a comma, a quote or a newline are quoted (quotes doubled); csv_reader.h reads it back.
#include <string>
#include <vector>

namespace lightnav {

class CsvTable {
 public:
  explicit CsvTable(std::vector<std::string> header);
  // Starts a row; then call cell() once per column.
  CsvTable& row();
  CsvTable& cell(double v);
  CsvTable& cell(const std::string& v);
  CsvTable& cell(bool v);
  std::string str() const;  // throws std::logic_error if a row has the wrong number of cells
  std::size_t columns() const { return header_.size(); }

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace lightnav
