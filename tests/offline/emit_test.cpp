// The emitters: the C++ plan reads like a good LLM's; the Python program runs with Debian's
// python3 + networkx and gives the same answer as nsp::solve on the same Problem.
#include <doctest/doctest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>

#include <nlohmann/json.hpp>

#include "nsp/runtime.hpp"
#include "offline_test_util.hpp"
#include "render.hpp"

using namespace nsp;
using namespace nsp::offline;
using namespace nsp::offline::testing;

namespace {

struct PyResult {
  bool ran = false;
  std::optional<Path> path;
  std::string infeasible;
  std::string output;
};

bool have_networkx() {
  const std::string cmd = std::string(NSP_PYTHON3) + " -c 'import networkx' 2>/dev/null";
  return std::system(cmd.c_str()) == 0;
}

PyResult run_python(const std::string& program, const std::string& tag) {
  const auto file = std::filesystem::temp_directory_path() / ("nsp-offline-" + tag + ".py");
  std::ofstream(file) << program;
  PyResult r;
  const std::string cmd = std::string(NSP_PYTHON3) + " " + file.string() + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  REQUIRE(pipe);
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), pipe)) r.output += buf.data();
  r.ran = pclose(pipe) == 0;
  std::filesystem::remove(file);
  const auto at = r.output.rfind("NSP-RESULT: ");
  if (!r.ran || at == std::string::npos) return r;
  const auto j = nlohmann::json::parse(r.output.substr(at + 12));
  if (j.contains("infeasible")) {
    r.infeasible = j["infeasible"].get<std::string>();
  } else {
    Path p(j["path"].get<std::vector<std::string>>(), j["cost"].get<double>());
    r.path = p;
  }
  return r;
}

Graph build(const Problem& p) {
  Graph g;
  g.add_rooms(p.rooms);
  for (const auto& d : p.doors) g.add_door(d.a, d.b, d.weight);
  return g;
}

void python_matches_runtime(const Problem& p, const std::string& tag) {
  const Graph g = build(p);
  std::optional<Path> want;
  try {
    want = solve(g, p.task);
  } catch (const no_solution&) {
  }
  const PyResult got = run_python(emit_python(p), tag);
  REQUIRE_MESSAGE(got.ran, got.output);
  if (!want) {
    CHECK_MESSAGE(!got.infeasible.empty(), tag << ": runtime says infeasible, python printed " << got.output);
    return;
  }
  REQUIRE_MESSAGE(got.path.has_value(), tag << ": python printed " << got.output);
  CHECK_MESSAGE(check_path(g, p.task, *got.path).empty(), tag << ": python path invalid: " << got.output);
  CHECK_MESSAGE(std::abs(*got.path->cost - path_cost(g, *want)) < 1e-6,
                tag << ": python cost " << *got.path->cost << " vs runtime " << path_cost(g, *want));
}

}  // namespace

TEST_CASE("EmitCpp.ReadableIdiomaticPlan") {
  const Problem p = must_translate(
      "Rooms: Hall, Kitchen, Study. Hall is connected to Kitchen with a distance of 2 and Study with a distance of 4.5.\n"
      "Start in Kitchen and go to Study without passing through Hall. Avoid moving from Study directly into Kitchen.");
  const std::string code = emit_cpp(p);
  CHECK(code.find("#include \"nsp/runtime.hpp\"") != std::string::npos);
  CHECK(code.find("nsp::Graph create_graph() {") != std::string::npos);
  CHECK(code.find("kRooms[] = {\"Hall\", \"Kitchen\", \"Study\"};") != std::string::npos);
  CHECK(code.find("{\"Hall\", \"Study\", 4.5},") != std::string::npos);
  CHECK(code.find("graph.add_door(d.a, d.b, d.weight);") != std::string::npos);
  CHECK(code.find("nsp::Task task = nsp::Task::shortest_path(\"Kitchen\", \"Study\");") != std::string::npos);
  CHECK(code.find("task.avoid_room(\"Hall\");") != std::string::npos);
  CHECK(code.find("task.avoid_move(\"Study\", \"Kitchen\");") != std::string::npos);
  CHECK(code.find("nsp::Path solve_problem(const nsp::Graph& graph, const nsp::Task& task) {") != std::string::npos);
  CHECK(code.find("return nsp::solve(graph, task);") != std::string::npos);
}

TEST_CASE("EmitCpp.HostileNamesStayInsideTheirLiterals") {
  Problem p;
  p.rooms = {"a\"); system(\"x", "back\\", "new\nline", "?\?=tri?\?/", "caf\xC3\xA9"};
  p.doors = {{p.rooms[0], p.rooms[1], 1.0}};
  p.task = Task::shortest_path(p.rooms[0], p.rooms[4]);
  const std::string code = emit_cpp(p);
  CHECK(code.find("\"a\\\"); system(\\\"x\"") != std::string::npos);
  CHECK(code.find("\"back\\\\\"") != std::string::npos);
  CHECK(code.find("\"new\\nline\"") != std::string::npos);
  CHECK(code.find("\"\\?\\?=tri\\?\\?/\"") != std::string::npos);
  CHECK(code.find("\"caf\\303\\251\"") != std::string::npos);
  // No raw newline inside any literal: every line with a quote has an even number of
  // unescaped quotes.
  std::istringstream lines(code);
  for (std::string line; std::getline(lines, line);) {
    int quotes = 0;
    for (std::size_t i = 0; i < line.size(); ++i) {
      if (line[i] == '\\') { ++i; continue; }
      if (line[i] == '"') ++quotes;
    }
    CHECK_MESSAGE(quotes % 2 == 0, line);
  }
}

TEST_CASE("EmitPython.MatchesTheRuntimeOnSamples") {
  if (!have_networkx()) {
    MESSAGE("skipped: " << NSP_PYTHON3 << " cannot import networkx (install python3-networkx)");
    return;
  }
  std::vector<std::string> texts = {
      "Rooms: Hall, Kitchen, Study, Den. Hall is connected to Kitchen with a distance of 2 and Study with a distance of 4.5. "
      "Kitchen is connected to Den with a distance of 1. Den is connected to Study with a distance of 1.25.\n"
      "Start in Kitchen and go to Study without passing through Hall.",
      "Rooms: Hall, Kitchen, Study, Den. Hall is connected to Kitchen, Study and Den. Kitchen opens into Den.\n"
      "Get from Kitchen to Study. Avoid moving from Kitchen directly into Hall.",
      "Rooms: A1, B2, C3, D4. A1 is connected to B2 with a distance of 1. B2 is connected to C3 with a distance of 2. "
      "C3 is connected to D4 with a distance of 3. D4 is connected to A1 with a distance of 4. A1 is connected to C3 with a distance of 1.5.\n"
      "Visit every room exactly once, starting and ending in A1.",
      "Rooms: A1, B2, C3, D4. A1 is connected to B2 with a distance of 1. B2 is connected to C3 with a distance of 2. "
      "B2 is connected to D4 with a distance of 3.\nStarting in A1, pass through each room at least once and return.",
      "Rooms: A1, B2, C3, D4. A1 is connected to B2. B2 is connected to C3.\nVisit every room exactly once, starting and ending in A1.",
      "Rooms: A1, B2, C3, D4. A1 is connected to B2. B2 is connected to C3. C3 is connected to D4.\n"
      "Start in A1, visit C3, B2 in that order, and end in D4.",
      "Rooms: A1, B2, C3. A1 is connected to B2. B2 is connected to C3. Start in A1 and go to C3 without passing through B2.",
  };
  int n = 0;
  for (const auto& t : texts) python_matches_runtime(must_translate(t), "sample" + std::to_string(n++));
  // And the first scenarios of the authors' files (up to 12 rooms for tours: exact in both).
  for (const char* f : {"test_dataset_dist15_20.json", "tsp_dataset.json", "test_dataset_TSP.json"}) {
    std::ifstream in(std::filesystem::path(NSP_SHARED_DIR) / "peer-data" / "nsp-authors" / f);
    if (!in) continue;
    const auto data = nlohmann::json::parse(in);
    int taken = 0;
    for (const auto& s : data) {
      if (s["num_rooms"].get<int>() > 12 && std::string(f).find("TSP") != std::string::npos) continue;
      if (s["num_rooms"].get<int>() > 12 && std::string(f) == "tsp_dataset.json") continue;
      std::string text = s["description"].get<std::string>();
      if (s.contains("constraints")) text += "\n" + s["constraints"].get<std::string>();
      python_matches_runtime(must_translate(text), std::string(f) + std::to_string(taken));
      if (++taken == 4) break;
    }
  }
}

TEST_CASE("EmitPython.HostileNamesRoundTripThroughPython") {
  if (!have_networkx()) {
    MESSAGE("skipped: " << NSP_PYTHON3 << " cannot import networkx");
    return;
  }
  Problem p;
  p.rooms = {"a\"b'c", "back\\slash", "new\nline", "caf\xC3\xA9", "{x}"};
  p.doors = {{p.rooms[0], p.rooms[1], 1.0}, {p.rooms[1], p.rooms[2], 2.0}, {p.rooms[2], p.rooms[3], 3.0}, {p.rooms[3], p.rooms[4], 1.0}};
  p.task = Task::shortest_path(p.rooms[0], p.rooms[4]);
  const PyResult r = run_python(emit_python(p), "hostile");
  REQUIRE_MESSAGE(r.path.has_value(), r.output);
  CHECK(r.path->rooms == p.rooms);
}
