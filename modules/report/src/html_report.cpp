#include "lightnav/report/html_report.h"

#include <sstream>

#include "lightnav/common/text.h"
#include "lightnav/report/replay.h"

namespace lightnav::report {
namespace {

const char* kStyle =
    "body{font-family:system-ui,-apple-system,'Segoe UI',sans-serif;margin:2em auto;max-width:1100px;color:#222;"
    "padding:0 1em}"
    "h1{font-size:1.5em;margin-bottom:.2em}h2{font-size:1.2em;margin-top:1.6em;border-bottom:1px solid #ddd}"
    ".subtitle{color:#555;margin-top:0}"
    ".outcome{font-size:1.15em;padding:.5em .8em;border-radius:4px;display:inline-block}"
    ".outcome.ok{background:#e3f4e1;color:#1d5e16}.outcome.fail{background:#fbe3e1;color:#8a1c12}"
    "table{border-collapse:collapse;margin:.5em 0}th,td{border:1px solid #ccc;padding:.25em .6em;text-align:left}"
    "th{background:#f3f3f3}td.value{font-family:ui-monospace,monospace;text-align:right}"
    "figure{margin:1em 0}img{max-width:100%;height:auto;border:1px solid #ddd}figcaption{color:#555;font-size:.9em}"
    "pre{background:#f7f7f7;border:1px solid #ddd;padding:.8em;overflow-x:auto;font-size:.85em}"
    ".replay-controls{display:flex;gap:.8em;align-items:center;margin:.5em 0}#replay-slider{flex:1}"
    ".replay-view{display:flex;gap:1em;align-items:flex-start;flex-wrap:wrap}"
    "#replay-canvas{border:1px solid #ddd;max-width:100%;height:auto}#replay-camera{margin:0}"
    "#replay-frame{width:288px;border:1px solid #ddd}#replay-frame-clock{font-size:.9em;color:#333}.replay-legend{font-size:.9em;color:#333}"
    "footer{margin-top:2em;color:#666;font-size:.9em;border-top:1px solid #ddd;padding-top:.5em}";

// Counts the figures that decoded (naturalWidth > 0) once the page has loaded (the replay's camera
// frame is no figure: it changes with the slider, and a run without a recording has none).
const char* kFigureCheckScript =
    "<script>\n"
    "window.addEventListener('load', function () {\n"
    "  var images = document.querySelectorAll('img:not(#replay-frame)'), loaded = 0;\n"
    "  for (var i = 0; i < images.length; ++i) if (images[i].complete && images[i].naturalWidth > 0) ++loaded;\n"
    "  document.getElementById('figures-status').textContent = 'figures: ' + loaded + ' of ' + images.length + ' loaded';\n"
    "});\n"
    "</script>\n";

std::string pageStart(const std::string& title) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + htmlEscape(title) +
         "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
}

std::string pageEnd() {
  return std::string("<footer><p id=\"figures-status\">figures: not checked (scripts disabled)</p>"
                     "<p>written by lightnav; self-contained: no file or network access needed</p></footer>\n") +
         kFigureCheckScript + "</body>\n</html>\n";
}

std::string figuresHtml(const std::vector<HtmlFigure>& figures) {
  std::string o;
  for (const auto& f : figures)
    o += "<figure><img id=\"" + htmlEscape(f.name) + "\" alt=\"" + htmlEscape(f.name) + "\" src=\"data:image/png;base64," +
         base64Encode(f.png) + "\"><figcaption>" + htmlEscape(f.name + ": " + f.caption) + "</figcaption></figure>\n";
  return o;
}

// A metrics.json literal for reading: strings without quotes and escapes (as jsonQuote wrote them).
std::string displayValue(const std::string& literal) {
  if (literal.size() < 2 || literal.front() != '"') return literal;
  std::string out;
  for (std::size_t i = 1; i + 1 < literal.size(); ++i) {
    char c = literal[i];
    if (c == '\\' && i + 2 < literal.size()) {
      const char e = literal[++i];
      if (e == 'n') c = '\n';
      else if (e == 't') c = '\t';
      else if (e == 'r') c = '\r';
      else if (e == 'u' && i + 4 < literal.size()) {
        c = char(std::stoi(literal.substr(i + 1, 4), nullptr, 16));
        i += 4;
      } else c = e;
    }
    out += c;
  }
  return out;
}

std::string metricsTable(const JsonObject& metrics) {
  std::string o = "<table id=\"metrics\">\n<tr><th>field</th><th>value</th><th>unit</th></tr>\n";
  for (const auto& [key, literal] : metrics.fields())
    o += "<tr id=\"metric-" + htmlEscape(key) + "\"><td>" + htmlEscape(key) + "</td><td class=\"value\">" +
         htmlEscape(displayValue(literal)) + "</td><td>" + htmlEscape(metricUnit(key)) + "</td></tr>\n";
  return o + "</table>\n";
}

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// The cells of one Markdown table line "| a | b |".
std::vector<std::string> tableCells(const std::string& line) {
  std::string body = trim(line);
  if (!body.empty() && body.front() == '|') body.erase(0, 1);
  if (!body.empty() && body.back() == '|') body.pop_back();
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(body);
  while (std::getline(in, cell, '|')) cells.push_back(trim(cell));
  return cells;
}

bool isSeparatorRow(const std::string& line) { return line.find_first_not_of("|-: \t") == std::string::npos; }

std::string tableHtml(const std::vector<std::string>& lines) {
  std::string o = "<table>\n";
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i == 1 && isSeparatorRow(lines[i])) continue;
    const char* tag = i == 0 ? "th" : "td";
    o += "<tr>";
    for (const auto& c : tableCells(lines[i])) o += std::string("<") + tag + ">" + htmlEscape(c) + "</" + tag + ">";
    o += "</tr>\n";
  }
  return o + "</table>\n";
}

}  // namespace

std::string htmlEscape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string base64Encode(const std::string& bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8 | (unsigned char)bytes[i + 2];
    out += {kAlphabet[v >> 18], kAlphabet[(v >> 12) & 63], kAlphabet[(v >> 6) & 63], kAlphabet[v & 63]};
  }
  const std::size_t rest = bytes.size() - i;
  if (rest == 1) {
    const unsigned v = (unsigned char)bytes[i] << 16;
    out += {kAlphabet[v >> 18], kAlphabet[(v >> 12) & 63], '=', '='};
  } else if (rest == 2) {
    const unsigned v = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8;
    out += {kAlphabet[v >> 18], kAlphabet[(v >> 12) & 63], kAlphabet[(v >> 6) & 63], '='};
  }
  return out;
}

std::string metricUnit(const std::string& key) {
  if (key == "min_h") return "m\u00b2";
  if (key == "max_abs_omega") return "rad/s";
  if (key == "rms_omega_rate") return "rad/s\u00b2";
  if (key == "real_time_factor") return "sim s / wall s";
  if (endsWith(key, "_ms")) return "ms";
  if (endsWith(key, "_s")) return "s";
  if (endsWith(key, "_m")) return "m";
  if (endsWith(key, "_deg")) return "deg";
  return "";
}

std::string effectiveScenarioIni(const world::Scenario& s) {
  std::string ini = "; " + s.source + " as this run read it: --set and command-line overrides applied;\n"
                    "; keys not listed take their documented defaults (docs/scenario-format.md)\n";
  for (const auto& sec : s.config.sections()) {
    ini += "\n[" + sec + "]\n";
    for (const auto& k : s.config.keys(sec)) ini += k + " = " + s.config.value(sec, k) + "\n";
  }
  return ini;
}

std::string runReportHtml(const world::Scenario& s, const rig::RunResult& r, const JsonObject& metrics,
                          const std::vector<HtmlFigure>& figures) {
  const std::string title = "lightnav run: " + r.scenario + ", target " + r.target;
  std::string o = pageStart(title);
  o += "<h1>" + htmlEscape(title) + "</h1>\n";
  o += "<p class=\"subtitle\">planner " + htmlEscape(r.planner) + " &middot; localization " + htmlEscape(r.localization) +
       " &middot; local planner " + htmlEscape(r.local_planner) + " &middot; seed " + std::to_string(s.seed) + "</p>\n";
  o += std::string("<p id=\"outcome\" class=\"outcome ") + (r.goal_reached ? "ok" : "fail") + "\">" +
       (r.goal_reached ? "goal reached" : "goal not reached") + " (reason: " + htmlEscape(r.reason) + ")</p>\n";
  o += "<h2>Metrics</h2>\n" + metricsTable(metrics);
  o += "<p>Timing fields (plan_time_ms, wall_time_s, real_time_factor) are wall clock; every other value is the same on "
       "every run with this seed.</p>\n";
  o += "<h2>Replay</h2>\n" + replaySectionHtml(replayJson(s, r));
  o += "<h2>Figures</h2>\n" + figuresHtml(figures);
  o += "<h2>Parameters</h2>\n<pre id=\"parameters\">" + htmlEscape(effectiveScenarioIni(s)) + "</pre>\n";
  return o + pageEnd();
}

std::string markdownToHtml(const std::string& markdown) {
  std::vector<std::string> lines;
  {
    std::istringstream in(markdown);
    std::string l;
    while (std::getline(in, l)) lines.push_back(l);
  }
  std::string o, paragraph;
  auto endParagraph = [&] {
    if (!paragraph.empty()) o += "<p>" + htmlEscape(paragraph) + "</p>\n";
    paragraph.clear();
  };
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string line = trim(lines[i]);
    if (line.rfind("|", 0) == 0) {
      endParagraph();
      std::vector<std::string> table;
      while (i < lines.size() && trim(lines[i]).rfind("|", 0) == 0) table.push_back(trim(lines[i++]));
      --i;
      o += tableHtml(table);
    } else if (line.rfind("## ", 0) == 0) {
      endParagraph();
      o += "<h2>" + htmlEscape(line.substr(3)) + "</h2>\n";
    } else if (line.rfind("# ", 0) == 0) {
      endParagraph();
      o += "<h1>" + htmlEscape(line.substr(2)) + "</h1>\n";
    } else if (line.empty()) {
      endParagraph();
    } else {
      paragraph += (paragraph.empty() ? "" : " ") + line;
    }
  }
  endParagraph();
  return o;
}

std::string benchReportHtml(const std::string& bench_markdown, const std::vector<HtmlFigure>& figures) {
  std::string o = pageStart("lightnav bench report");
  o += markdownToHtml(bench_markdown);
  if (!figures.empty()) o += "<h2>Figures</h2>\n" + figuresHtml(figures);
  return o + pageEnd();
}

}  // namespace lightnav::report
