// The module graph: docs/architecture.md draws the one the CMake targets declare (module_graph.txt,
// written at configure time), it has no cycle, and no module's source includes a header of a module
// it does not depend on (directly or through others).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace {

using Graph = std::map<std::string, std::set<std::string>>;

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Lines "name: dep dep ..." into a graph.
Graph parseGraph(const std::string& text) {
  Graph g;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::istringstream deps(line.substr(colon + 1));
    auto& d = g[line.substr(0, colon)];
    for (std::string x; deps >> x;) d.insert(x);
  }
  return g;
}

// The fenced block after the "<!-- module graph -->" marker of docs/architecture.md.
Graph documentedGraph() {
  const std::string doc = readFile(std::string(LIGHTNAV_SOURCE_DIR) + "/docs/architecture.md");
  const auto marker = doc.find("<!-- module graph -->");
  if (marker == std::string::npos) return {};
  const auto open = doc.find("```", marker);
  const auto body = doc.find('\n', open) + 1;
  const auto close = doc.find("```", body);
  return parseGraph(doc.substr(body, close - body));
}

Graph declaredGraph() { return parseGraph(readFile(LIGHTNAV_MODULE_GRAPH)); }

std::set<std::string> reachable(const Graph& g, const std::string& from) {
  std::set<std::string> seen;
  std::vector<std::string> todo{from};
  while (!todo.empty()) {
    const std::string m = todo.back();
    todo.pop_back();
    const auto it = g.find(m);
    if (it == g.end()) continue;
    for (const auto& d : it->second)
      if (seen.insert(d).second) todo.push_back(d);
  }
  return seen;
}

}  // namespace

TEST(ModuleGraph, TheDocsDrawTheGraphTheTargetsDeclare) {
  const Graph declared = declaredGraph();
  ASSERT_GE(declared.size(), 10u) << "no module graph in " << LIGHTNAV_MODULE_GRAPH;
  const Graph documented = documentedGraph();
  ASSERT_FALSE(documented.empty()) << "docs/architecture.md has no <!-- module graph --> block";
  EXPECT_EQ(documented, declared) << "update docs/architecture.md's module graph to:\n" << readFile(LIGHTNAV_MODULE_GRAPH);
}

TEST(ModuleGraph, HasNoCycle) {
  const Graph g = declaredGraph();
  for (const auto& [m, deps] : g) EXPECT_EQ(reachable(g, m).count(m), 0u) << m << " depends on itself";
}

TEST(ModuleGraph, EverySourceIncludesOnlyModulesItDependsOn) {
  const Graph g = declaredGraph();
  const std::regex include("#include [<\"]lightnav/([a-z_]+)/");
  const std::filesystem::path root = std::filesystem::path(LIGHTNAV_SOURCE_DIR) / "modules";
  int files = 0;
  for (const auto& [module, deps] : g) {
    const std::set<std::string> allowed = reachable(g, module);
    for (const auto& e : std::filesystem::recursive_directory_iterator(root / module)) {
      if (!e.is_regular_file()) continue;
      const std::string ext = e.path().extension().string();
      if (ext != ".h" && ext != ".cpp") continue;
      ++files;
      const std::string text = readFile(e.path().string());
      for (std::sregex_iterator it(text.begin(), text.end(), include), end; it != end; ++it) {
        const std::string used = (*it)[1];
        EXPECT_TRUE(used == module || allowed.count(used))
            << e.path().string() << " includes lightnav/" << used << "/ but " << module << " does not depend on " << used;
      }
    }
  }
  EXPECT_GT(files, 100);
}
