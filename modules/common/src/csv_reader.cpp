#include "lightnav/common/csv_reader.h"

#include "lightnav/common/error.h"

namespace lightnav {
namespace {

// A character for a message: 'x', or its code when it does not print ("byte 0x0d").
std::string shown(char c) {
  if (c >= 0x20 && c < 0x7f) return "'" + std::string(1, c) + "'";
  static const char* hex = "0123456789abcdef";
  const auto u = static_cast<unsigned char>(c);
  return std::string("byte 0x") + hex[u >> 4] + hex[u & 15];
}

}  // namespace

std::vector<CsvRecord> parseCsv(const std::string& text, const std::string& source) {
  std::vector<CsvRecord> records;
  int line = 1;
  auto fail = [&](int at, const std::string& why) { throw Error(source + ":" + std::to_string(at) + ": " + why); };
  std::size_t i = 0;
  while (i < text.size()) {
    CsvRecord record;
    record.line = line;
    for (;;) {  // one field, then the ',' or '\n' (or the end) after it
      std::string field;
      if (i < text.size() && text[i] == '"') {
        const int opened = line;
        const std::size_t column = record.fields.size() + 1;
        for (++i;; ++i) {
          if (i >= text.size())
            fail(opened, "field " + std::to_string(column) + ": the quote opened here is never closed");
          if (text[i] == '"') {
            if (i + 1 < text.size() && text[i + 1] == '"') {
              field += '"';
              ++i;
              continue;
            }
            ++i;
            break;
          }
          if (text[i] == '\n') ++line;
          field += text[i];
        }
        if (i < text.size() && text[i] != ',' && text[i] != '\n')
          fail(line, "field " + std::to_string(column) + ": " + shown(text[i]) +
                         " after the closing quote (expected ',' or the end of the line)");
      } else {
        const std::size_t end = text.find_first_of(",\n", i);
        field = text.substr(i, end == std::string::npos ? std::string::npos : end - i);
        if (field.find('"') != std::string::npos)
          fail(line, "field " + std::to_string(record.fields.size() + 1) +
                         ": a quote inside an unquoted field (a field with quotes must be quoted, \"\" for each quote)");
        i = end == std::string::npos ? text.size() : end;
      }
      record.fields.push_back(std::move(field));
      if (i < text.size() && text[i] == ',') {
        ++i;
        continue;
      }
      if (i < text.size()) {  // '\n'
        ++i;
        ++line;
      }
      break;
    }
    records.push_back(std::move(record));
  }
  return records;
}

}  // namespace lightnav
