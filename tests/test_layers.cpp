/*
 * test_layers.cpp: the parts of icrender stack one way. Reads every source file under src/
 * and tasks/, maps it to its part (its folder: src/<part>/ or tasks/) and each
 * `#include "part/file.h"` to an edge between parts, then checks that
 *  - every included project header exists in the part its path names, and
 *  - the graph of parts has no cycle (a cycle is printed part by part when found).
 * The CMake build enforces the direction (a part sees only the parts it depends on); this
 * test states the property itself, independent of how the build is written.
 */
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support.h"

namespace fs = std::filesystem;
using Graph = std::map<std::string, std::set<std::string>>;

namespace {

std::string part_of(const fs::path& file) {
  const fs::path rel = fs::relative(file, icr::test::source_dir());
  const std::string top = rel.begin()->string();
  return top == "src" ? std::next(rel.begin())->string() : top;
}

fs::path header_path(const std::string& include) {
  const std::string part = include.substr(0, include.find('/'));
  return icr::test::source_dir() / (part == "tasks" ? "" : "src") / include;
}

// Project includes ("part/file.h") of every source file, as part -> parts edges.
Graph include_graph(std::vector<std::string>& missing) {
  const std::regex include_line(R"(^\s*#\s*include\s*"([a-z_]+)/[^"]+")");
  Graph graph;
  for (const char* root : {"src", "tasks"}) {
    for (const auto& entry : fs::recursive_directory_iterator(icr::test::source_dir() / root)) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".h" && ext != ".cpp") continue;
      const std::string from = part_of(entry.path());
      graph[from];
      std::ifstream in(entry.path());
      for (std::string line; std::getline(in, line);) {
        std::smatch m;
        if (!std::regex_search(line, m, include_line)) continue;
        const std::string include = line.substr(line.find('"') + 1, line.rfind('"') - line.find('"') - 1);
        if (!fs::is_regular_file(header_path(include))) missing.push_back(entry.path().string() + ": " + include);
        if (m[1] != from) graph[from].insert(m[1]);
      }
    }
  }
  return graph;
}

// Depth-first search for a cycle; returns it as "a -> b -> a", or "" when there is none.
std::string find_cycle(const Graph& graph) {
  std::map<std::string, int> state;  // 0 unvisited, 1 on the current path, 2 done
  std::vector<std::string> path;
  std::string cycle;
  std::function<bool(const std::string&)> visit = [&](const std::string& part) {
    state[part] = 1;
    path.push_back(part);
    const auto it = graph.find(part);
    if (it != graph.end())
      for (const std::string& next : it->second) {
        if (state[next] == 1) {
          for (auto p = std::find(path.begin(), path.end(), next); p != path.end(); ++p) cycle += *p + " -> ";
          cycle += next;
          return true;
        }
        if (state[next] == 0 && visit(next)) return true;
      }
    path.pop_back();
    state[part] = 2;
    return false;
  };
  for (const auto& [part, edges] : graph)
    if (state[part] == 0 && visit(part)) return cycle;
  return "";
}

}  // namespace

TEST(Layers, EveryProjectIncludeNamesAnExistingHeaderOfItsPart) {
  std::vector<std::string> missing;
  include_graph(missing);
  for (const auto& m : missing) ADD_FAILURE() << "no such header: " << m;
}

TEST(Layers, PartsIncludeEachOtherWithoutCycles) {
  std::vector<std::string> missing;
  const Graph graph = include_graph(missing);
  ASSERT_GE(graph.size(), 8u) << "the source tree was not found at " << icr::test::source_dir();
  EXPECT_EQ(find_cycle(graph), "") << "an include cycle between parts";
}

TEST(Layers, TheCycleFinderFindsACycle) {
  const Graph acyclic = {{"render", {"tasks", "core"}}, {"tasks", {"core"}}, {"core", {}}};
  EXPECT_EQ(find_cycle(acyclic), "");
  const Graph cyclic = {{"render", {"tasks"}}, {"tasks", {"film"}}, {"film", {"render"}}};
  EXPECT_EQ(find_cycle(cyclic), "film -> render -> tasks -> film");
}
