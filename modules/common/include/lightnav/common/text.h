#pragma once
// Small string helpers shared by the INI reader and the command line.
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace lightnav {

std::string trim(const std::string& s);

// Calls visit(lineNumber, line) for each line of `text` that is neither blank nor a '#' comment,
// trimmed (so a CRLF file reads as LF); line numbers count every line from 1, for messages.
void forEachContentLine(const std::string& text, const std::function<void(int, const std::string&)>& visit);

// Splits on spaces, tabs and commas; empty fields are dropped.
std::vector<std::string> splitFields(const std::string& s);

// Parses the whole string as a finite double; nullopt if any character is left over.
std::optional<double> parseDouble(const std::string& s);

// Parses the whole string as a base-10 integer; nullopt on junk or overflow.
std::optional<long long> parseInteger(const std::string& s);

// Edit distance between two strings (Levenshtein), for "did you mean" hints.
std::size_t editDistance(const std::string& a, const std::string& b);

// The candidate closest to `word` if it is close enough to be a plausible typo, else "".
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);

// " (did you mean 'x'?)" or "" when nothing is close.
std::string didYouMeanHint(const std::string& word, const std::vector<std::string>& candidates);

// Formats a double the same way on every run and platform (shortest round-trip, max 10 significant).
std::string formatNumber(double value);
// The shortest decimal text that reads back (strtod) as exactly `value` ("0.1", "1e-07", "nan").
std::string formatNumberExact(double value);

}  // namespace lightnav
