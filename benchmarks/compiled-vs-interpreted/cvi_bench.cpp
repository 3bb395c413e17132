// Compiled vs interpreted plans: the same problems as C++ plans (Clang in-process + ORC in the
// zygote's sandbox) and as the NSP paper's Python + NetworkX programs (/usr/bin/python3 in the
// same sandbox), measured in one process, alternating. Writes DIR/results.json; report.py
// turns it into DIR/report.md. See README.md for the command and what each part measures.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "generate.hpp"
#include "nsp/compiler.hpp"
#include "nsp/executor.hpp"
#include "nsp/runtime.hpp"
#include "offline/offline_model.hpp"

using namespace nsp;
using Clock = std::chrono::steady_clock;
using nlohmann::json;

namespace {

double ms_since(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

std::string replace_all(std::string s, const std::string& from, const std::string& to);

// A scale plan from its template: rooms, seed, and whether the task is a tour.
std::string plan_text(const std::string& tmpl, int rooms, const std::string& seed, bool tour,
                      bool python) {
  const char* t = tour ? (python ? "True" : "true") : (python ? "False" : "false");
  return replace_all(replace_all(replace_all(tmpl, "@ROOMS@", std::to_string(rooms)), "@SEED@", seed),
                     "@TOUR@", t);
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// "NSP-TIME build_ms solve_ms cost" printed by the scale plans themselves.
bool plan_times(const std::string& out, double& build, double& solve, double& cost) {
  const auto at = out.rfind("NSP-TIME ");
  if (at == std::string::npos) return false;
  std::istringstream in(out.substr(at + 9));
  return static_cast<bool>(in >> build >> solve >> cost);
}

Limits big_limits() {
  Limits l;
  l.wall = std::chrono::milliseconds(600'000);
  l.cpu = std::chrono::seconds(600);
  l.memory_bytes = std::size_t{6} << 30;
  l.output_bytes = std::size_t{256} << 20;
  return l;
}

}  // namespace

int main(int argc, char** argv) {
  auto zygote_t0 = Clock::now();
  auto zygote = Zygote::start();  // first, as in nsp-jit's main
  const double zygote_start_ms = ms_since(zygote_t0);
  if (!zygote) return std::cerr << zygote.error().message << "\n", 1;
  std::string out_dir = ".", here = NSP_CVI_DIR;
  int per_cell = 2;
  std::vector<int> sizes{100, 1000, 10000, 100000};
  std::vector<int> tour_sizes{100, 1000};
  int scale_reps = 3;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--out") out_dir = next();
    else if (a == "--per-cell") per_cell = std::stoi(next());
    else if (a == "--scale-reps") scale_reps = std::stoi(next());
    else if (a == "--sizes" || a == "--tour-sizes") {
      auto& list = a == "--sizes" ? sizes : tour_sizes;
      list.clear();
      std::stringstream ss(next());
      for (std::string x; std::getline(ss, x, ',');) list.push_back(std::stoi(x));
    } else {
      std::cerr << "usage: cvi_bench [--out DIR] [--per-cell N] [--sizes 100,1000,...] "
                   "[--tour-sizes 100,1000] [--scale-reps R]\n";
      return 2;
    }
  }
  auto executor = Executor::create(*zygote);
  if (!executor) return std::cerr << executor.error().message << "\n", 1;
  json results;
  results["zygote_start_ms"] = zygote_start_ms;

  // Cold C++: compiler set-up, first compile (PCH from the disk cache or built), first run.
  CompileOptions o0, o2;
  o2.opt = OptLevel::O2;
  auto t = Clock::now();
  auto compiler = Compiler::create(o0);
  const double compiler_create_ms = ms_since(t);
  auto compiler_o2 = Compiler::create(o2);
  if (!compiler || !compiler_o2) return std::cerr << "no compiler\n", 1;
  results["compiler_create_ms"] = compiler_create_ms;

  // ---- (a) per attempt on the paper's scenarios ----
  bench::GenerateOptions go;
  go.seed = 1;
  std::vector<bench::Scenario> scenarios;
  for (int rooms : go.room_counts)
    for (auto kind : {bench::ScenarioKind::shortest_constrained, bench::ScenarioKind::shortest_unconstrained,
                      bench::ScenarioKind::tour})
      for (bool weighted : {true, false})
        for (int k = 0; k < per_cell; ++k) scenarios.push_back(bench::generate_scenario(kind, weighted, rooms, k, go));
  json attempts = json::array();
  std::vector<std::string> python_programs;
  bool first = true;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const auto& s = scenarios[i];
    const std::string cpp = offline::emit_cpp(s.problem), py = offline::emit_python(s.problem);
    python_programs.push_back(py);
    json row{{"id", s.id}, {"rooms", s.num_rooms}, {"tour", s.is_tour()}};
    auto run_cpp = [&] {
      const auto t0 = Clock::now();
      auto compiled = (*compiler)->compile(cpp);
      if (!compiled) {
        row["cpp_error"] = compiled.error().message;
        return;
      }
      const RunOutcome r = (*executor)->run(*compiled, Limits{});
      row["cpp_total_ms"] = ms_since(t0);
      row["cpp_compile_ms"] = compiled->compile_ms;
      row["cpp_used_pch"] = compiled->used_pch;
      row["cpp_link_ms"] = r.link_ms;
      row["cpp_run_ms"] = r.run_ms;
      row["cpp_ok"] = r.kind == OutcomeKind::ok;
      row["cpp_rss_kb"] = r.max_rss_kb;
      if (r.output && r.output->path) row["cpp_cost"] = path_cost(r.output->graph, *r.output->path);
    };
    auto run_py = [&] {
      const auto t0 = Clock::now();
      const RunOutcome r = (*executor)->run_python(py, Limits{});
      row["py_total_ms"] = ms_since(t0);
      row["py_startup_ms"] = r.link_ms;
      row["py_run_ms"] = r.run_ms;
      row["py_ok"] = r.kind == OutcomeKind::ok;
      row["py_rss_kb"] = r.max_rss_kb;
      if (r.kind != OutcomeKind::ok) row["py_error"] = r.message;
      if (r.output && r.output->path) row["py_cost"] = path_cost(r.output->graph, *r.output->path);
    };
    if (i % 2 == 0) run_cpp(), run_py();  // alternate who goes first
    else run_py(), run_cpp();
    if (first) row["cold"] = true;  // the first C++ compile also loads the PCH
    first = false;
    attempts.push_back(row);
    std::cerr << "\rper-attempt " << i + 1 << "/" << scenarios.size() << std::flush;
  }
  std::cerr << "\n";
  results["attempts"] = attempts;

  // ---- (c) warm Python: one long-lived interpreter reusing its imported NetworkX ----
  {
    const std::string dir = out_dir + "/warm-programs";
    std::system(("mkdir -p '" + dir + "'").c_str());
    for (std::size_t i = 0; i < python_programs.size(); ++i) {
      std::ofstream f(dir + "/" + std::to_string(i) + ".py");
      f << python_programs[i];
    }
    const std::string cmd = "/usr/bin/python3 '" + here + "/warm_python.py' '" + dir + "' " +
                            std::to_string(python_programs.size()) + " > '" + out_dir + "/warm.json'";
    if (std::system(cmd.c_str()) == 0) results["warm_python"] = json::parse(read_file(out_dir + "/warm.json"));
  }

  // ---- (b) scale: the same plan logic on generated houses ----
  const std::string cpp_template = read_file(here + "/scale_plan.cpp.in");
  const std::string py_template = read_file(here + "/scale_plan.py.in");
  // Warm both PCHs (the -O2 one is built on first use) so scale compiles are warm ones.
  {
    const std::string warm = plan_text(cpp_template, 2, "1", false, false);
    auto a = (*compiler)->compile(warm);
    auto b = (*compiler_o2)->compile(warm);
    results["o2_pch_warmup_ms"] = b ? b->compile_ms : -1;
    (void)a;
  }
  // One repetition at one size: C++ at -O0 and -O2 (paths) or -O0 only (tours: the work is in
  // the runtime's heuristic), and Python, in alternating order.
  auto measure = [&](int n, int rep, bool tour) {
    const std::string seed = std::to_string(1000 + rep);
    const std::string cpp = plan_text(cpp_template, n, seed, tour, false);
    const std::string py = plan_text(py_template, n, seed, tour, true);
    json row{{"rooms", n}, {"rep", rep}};
    auto run_cpp = [&](const Compiler& c, const char* tag) {
      auto t0 = Clock::now();
      auto compiled = c.compile(cpp);
      if (!compiled) {
        row[std::string(tag) + "_error"] = compiled.error().message;
        return;
      }
      const RunOutcome r = (*executor)->run(*compiled, big_limits());
      double build = 0, solve = 0, cost = 0;
      row[std::string(tag) + "_compile_ms"] = compiled->compile_ms;
      row[std::string(tag) + "_total_ms"] = ms_since(t0);
      row[std::string(tag) + "_rss_kb"] = r.max_rss_kb;
      row[std::string(tag) + "_ok"] = r.kind == OutcomeKind::ok;
      if (r.kind != OutcomeKind::ok) row[std::string(tag) + "_error"] = r.message;
      if (plan_times(r.captured_stdout, build, solve, cost)) {
        row[std::string(tag) + "_build_ms"] = build;
        row[std::string(tag) + "_solve_ms"] = solve;
        row[std::string(tag) + "_cost"] = cost;
      }
    };
    auto run_py = [&] {
      auto t0 = Clock::now();
      const RunOutcome r = (*executor)->run_python(py, big_limits());
      double build = 0, solve = 0, cost = 0;
      row["py_total_ms"] = ms_since(t0);
      row["py_rss_kb"] = r.max_rss_kb;
      row["py_ok"] = r.kind == OutcomeKind::ok;
      if (r.kind != OutcomeKind::ok) row["py_error"] = r.message;
      if (plan_times(r.captured_stdout, build, solve, cost)) {
        row["py_build_ms"] = build;
        row["py_solve_ms"] = solve;
        row["py_cost"] = cost;
      }
    };
    if (tour) {
      if (rep % 2 == 0) run_cpp(**compiler, "o0"), run_py();
      else run_py(), run_cpp(**compiler, "o0");
    } else if (rep % 2 == 0) {
      run_cpp(**compiler, "o0"), run_py(), run_cpp(**compiler_o2, "o2");
    } else {
      run_py(), run_cpp(**compiler_o2, "o2"), run_cpp(**compiler, "o0");
    }
    std::cerr << (tour ? "tour " : "scale ") << n << " rep " << rep << ": " << row.dump() << "\n";
    return row;
  };
  json scale = json::array();
  for (int n : sizes)
    for (int rep = 0; rep < scale_reps; ++rep) scale.push_back(measure(n, rep, false));
  json tours = json::array();
  for (int n : tour_sizes)
    for (int rep = 0; rep < scale_reps; ++rep) tours.push_back(measure(n, rep, true));
  results["tour_scale"] = tours;
  results["scale"] = scale;
  // Baselines: the same plans on a 1-room house, for memory above the process's own.
  {
    const std::string cpp = plan_text(cpp_template, 2, "1", false, false);
    const std::string py = plan_text(py_template, 2, "1", false, true);
    auto compiled = (*compiler)->compile(cpp);
    if (compiled) results["cpp_baseline_rss_kb"] = (*executor)->run(*compiled, big_limits()).max_rss_kb;
    results["py_baseline_rss_kb"] = (*executor)->run_python(py, big_limits()).max_rss_kb;
  }
  std::ofstream(out_dir + "/results.json") << results.dump(1) << "\n";
  std::cerr << "wrote " << out_dir << "/results.json\n";
  return 0;
}
