#pragma once
// CSV text as CsvTable (csv_writer.h) writes it, read back field for field: the exact inverse of its
// quoting, for files lightnav wrote and a person may have edited since.
//   - records end at '\n'; fields are separated by ','.
//   - a field that starts with '"' is quoted: it ends at the next '"' not doubled, "" stands for one
//     '"', and ',' and '\n' inside it are part of the field (the writer quotes a field holding a
//     newline rather than splitting the record, so a record may span several lines);
//   - any other field is taken as it is, spaces and '\r' included (the writer quotes only fields with
//     ',', '"' or '\n'), so a CRLF file's last field ends in '\r';
//   - an empty line is a record of one empty field (what a one-column table writes for ""); the text's
//     last '\n' ends the last record, it does not start an empty one.
// Malformed text is a lightnav::Error "SOURCE:LINE: ...": a quote that is never closed, a character
// other than ',' or the end of the line after a closing quote, a '"' inside an unquoted field.
#include <string>
#include <vector>

namespace lightnav {

struct CsvRecord {
  int line = 0;  // the line (from 1) the record starts on, for messages
  std::vector<std::string> fields;
};

std::vector<CsvRecord> parseCsv(const std::string& text, const std::string& source);

}  // namespace lightnav
