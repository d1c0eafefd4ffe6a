#pragma once
// Self-contained HTML reports (report.html): inline CSS, figures embedded as base64 PNG data URIs, no
// network. A small inline script fills the footer with "figures: N of M loaded" (images whose
// naturalWidth is > 0), so a reader sees at once whether every figure decoded. Everything that comes
// from input (names, INI text, Markdown cells) is HTML-escaped.
#include <string>
#include <vector>

#include "lightnav/common/json_writer.h"
#include "lightnav/rig/scenario_run.h"
#include "lightnav/world/scenario.h"

namespace lightnav::report {

// & < > " ' as character references.
std::string htmlEscape(const std::string& text);
// RFC 4648 base64 with padding.
std::string base64Encode(const std::string& bytes);

// One embedded figure: its file name (the image's alt text and id), a caption and the PNG bytes.
struct HtmlFigure {
  std::string name, caption, png;
};

// The unit of a metrics.json field ("" when it has none), for the run report's metrics table.
std::string metricUnit(const std::string& key);

// The run's parameters as INI text: the scenario's sections and keys as given, with the --set and
// command-line overrides applied (so the values shown are the ones the run used; absent keys take
// their documented defaults).
std::string effectiveScenarioIni(const world::Scenario& s);

// The run report: title, outcome, a table of every field of `metrics` (the metrics.json object) with
// units, the replay (replay.h), the figures and the effective parameters. Same run, same bytes (but
// for the timing fields that metrics.json already holds).
std::string runReportHtml(const world::Scenario& s, const rig::RunResult& r, const JsonObject& metrics,
                          const std::vector<HtmlFigure>& figures);

// The subset of Markdown that bench.md uses as HTML: "#"/"##" headings, paragraphs and pipe tables.
std::string markdownToHtml(const std::string& markdown);

// The bench report: bench.md's tables and, when given, the comparison figure.
std::string benchReportHtml(const std::string& bench_markdown, const std::vector<HtmlFigure>& figures);

}  // namespace lightnav::report
