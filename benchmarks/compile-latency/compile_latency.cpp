// Measures what a planner attempt pays for the plan's code: building the runtime PCH, compiling
// a 25-room plan (~100 add_door calls + nsp::solve) without and with the PCH, linking it with
// ORC, and running it in-process. Prints medians (and p10/p90) of N runs of each.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <unistd.h>
#include <utility>
#include <vector>

#include "jit/plan_loader.hpp"
#include "nsp/compiler.hpp"
#include "nsp/runtime.hpp"

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// 25 rooms on a 5x5 grid plus deterministic extra doors: exactly 100 add_door calls.
std::string plan_25_rooms() {
  std::string p = "#include \"nsp/runtime.hpp\"\n\nnsp::Graph create_graph() {\n  nsp::Graph g;\n";
  p += "  g.add_rooms({";
  for (int i = 1; i <= 25; ++i) p += (i > 1 ? ", " : "") + std::string("\"Room") + std::to_string(i) + "\"";
  p += "});\n";
  std::set<std::pair<int, int>> doors;
  auto add = [&](int a, int b) {
    if (a == b) return;
    if (a > b) std::swap(a, b);
    if (!doors.insert({a, b}).second) return;
    p += "  g.add_door(\"Room" + std::to_string(a) + "\", \"Room" + std::to_string(b) + "\", " +
         std::to_string(1 + (a * 7 + b * 3) % 9) + ".5);\n";
  };
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 5; ++c) {
      int id = r * 5 + c + 1;
      if (c < 4) add(id, id + 1);
      if (r < 4) add(id, id + 5);
    }
  for (unsigned x = 12345; doors.size() < 100;) {
    x = x * 1103515245u + 12345u;
    add(1 + (x >> 8) % 25, 1 + (x >> 20) % 25);
  }
  p += "  return g;\n}\n\n";
  p += "nsp::Task make_task() {\n  return nsp::Task::shortest_path(\"Room1\", \"Room25\")\n"
       "      .avoid_room(\"Room13\")\n      .avoid_move(\"Room24\", \"Room25\");\n}\n\n";
  p += "nsp::Path solve_problem(const nsp::Graph& graph, const nsp::Task& task) {\n"
       "  return nsp::solve(graph, task);\n}\n";
  return p;
}

struct PlanSink final : nsp::detail::PlanSink {
  bool got_path = false;
  std::string error;
  void enter(nsp::detail::Stage) override {}
  void graph(const nsp::Graph&) override {}
  void task(const nsp::Task&) override {}
  void path(const nsp::Path& p) override { got_path = !p.empty(); }
  void exception(nsp::detail::Stage, const char* type, const char* what, bool) override {
    error = std::string(type) + ": " + what;
  }
};

struct Stats {
  double median, p10, p90, min;
};
Stats stats(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  auto at = [&](double q) { return v[static_cast<std::size_t>(q * (v.size() - 1) + 0.5)]; };
  return {at(0.5), at(0.1), at(0.9), v.front()};
}
void print(const char* what, const std::vector<double>& v) {
  if (v.empty()) {  // e.g. --cold-runs 0: say so instead of indexing an empty sample
    std::printf("  %-44s skipped (0 runs requested)\n", what);
    return;
  }
  Stats s = stats(v);
  std::printf("  %-44s median %8.1f ms   p10 %8.1f   p90 %8.1f   min %8.1f   (n=%zu)\n", what,
              s.median, s.p10, s.p90, s.min, v.size());
}

// CPU time of this thread: on a shared, overloaded machine it shows the cost without the wait.
double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

[[noreturn]] void die(const std::string& why) {
  std::fprintf(stderr, "compile_latency: %s\n", why.c_str());
  std::exit(1);
}

// include: another copy of the runtime headers (--include, to measure a header change before
// making it); empty: the build's own runtime headers.
std::unique_ptr<nsp::Compiler> make_compiler(const std::filesystem::path& include,
                                             const std::filesystem::path& cache, bool pch,
                                             nsp::OptLevel opt = nsp::OptLevel::O0) {
  nsp::CompileOptions o;
  o.runtime_include_dir = include;
  o.cache_dir = cache;
  o.use_pch = pch;
  o.opt = opt;
  auto c = nsp::Compiler::create(o);
  if (!c) die(c.error().message);
  return std::move(*c);
}

nsp::CompiledPlan compile(const nsp::Compiler& c, const std::string& plan) {
  auto r = c.compile(plan);
  if (!r) die("compile failed: " + r.error().message);
  return std::move(*r);
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 20, pch_runs = 3, cold_runs = 20, o1_runs = -1;  // o1_runs -1: as many as --runs
  std::string plan_file;
  std::filesystem::path include;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--o1-runs" && i + 1 < argc) o1_runs = std::atoi(argv[++i]);
    else if (a == "--plan" && i + 1 < argc) plan_file = argv[++i];
    else if (a == "--include" && i + 1 < argc) include = argv[++i];
    else
    if (a == "--runs" && i + 1 < argc) runs = std::atoi(argv[++i]);
    else if (a == "--pch-runs" && i + 1 < argc) pch_runs = std::atoi(argv[++i]);
    else if (a == "--cold-runs" && i + 1 < argc) cold_runs = std::atoi(argv[++i]);
    else
      die("usage: compile_latency [--runs N] [--cold-runs N] [--pch-runs N] [--o1-runs N] [--plan FILE.cpp] "
          "[--include RUNTIME_INCLUDE_DIR]");
  }
  if (pch_runs < 1) die("--pch-runs must be >= 1 (the warm runs use the first PCH built)");
  std::string plan = plan_25_rooms();
  if (!plan_file.empty()) {
    std::ifstream in(plan_file);
    if (!in) die("cannot read " + plan_file);
    plan.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const auto root = std::filesystem::path(NSP_BINARY_DIR) / "compile-latency-cache" /
                    std::to_string(::getpid());
  std::filesystem::remove_all(root);
  std::printf("compile latency, %s (%zu bytes), -O0 -gline-tables-only, %d runs each\n",
              plan_file.empty() ? "25-room plan" : plan_file.c_str(), plan.size(), runs);

  // PCH build: a fresh cache directory each time.
  std::vector<double> pch_build, pch_build_cpu;
  for (int i = 0; i < pch_runs; ++i) {
    auto c = make_compiler(include, root / ("pch-" + std::to_string(i)), true);
    const double c0 = thread_cpu_ms();
    auto t0 = Clock::now();
    if (auto r = c->warm_up(); !r) die(r.error().message);
    pch_build.push_back(ms_since(t0));
    pch_build_cpu.push_back(thread_cpu_ms() - c0);
  }
  const auto cache = root / "pch-0";

  std::vector<double> cold, warm, warm_new, link, run, warm_link, warm_o1, warm_cpu, link_cpu,
      cold_cpu;
  auto cold_compiler = make_compiler(include, cache, false);
  for (int i = 0; i < cold_runs; ++i) {
    const double c0 = thread_cpu_ms();
    cold.push_back(compile(*cold_compiler, plan).compile_ms);
    cold_cpu.push_back(thread_cpu_ms() - c0);
  }

  // A new Compiler per attempt reads the PCH from the disk cache (what a CLI process pays).
  for (int i = 0; i < runs; ++i) {
    auto t0 = Clock::now();
    auto c = make_compiler(include, cache, true);
    auto r = compile(*c, plan);
    if (!r.used_pch || r.built_pch) die("expected a cached PCH");
    warm_new.push_back(ms_since(t0));
  }

  auto warm_compiler = make_compiler(include, cache, true);
  compile(*warm_compiler, plan);  // loads the PCH into memory
  for (int i = 0; i < runs; ++i) {
    double c0 = thread_cpu_ms();
    auto compiled = compile(*warm_compiler, plan);
    warm.push_back(compiled.compile_ms);
    warm_cpu.push_back(thread_cpu_ms() - c0);
    c0 = thread_cpu_ms();
    auto t0 = Clock::now();
    auto loaded = nsp::jit::load_plan(compiled.object);
    if (!loaded && !include.empty()) {
      // Headers from --include may declare what the built runtime does not define yet.
      if (i == 0) std::printf("  (link and run skipped: %s)\n", loaded.error().message.c_str());
      continue;
    }
    if (!loaded) die(loaded.error().message);
    link.push_back(ms_since(t0));
    link_cpu.push_back(thread_cpu_ms() - c0);
    warm_link.push_back(compiled.compile_ms + link.back());
    PlanSink sink;
    t0 = Clock::now();
    (*loaded)->run_static_constructors();
    (*loaded)->entry()(&sink);
    run.push_back(ms_since(t0));
    if (!sink.got_path) die("plan produced no path: " + sink.error);
  }
  if (o1_runs < 0) o1_runs = runs;
  auto o1 = make_compiler(include, root / "o1", true, nsp::OptLevel::O1);
  if (o1_runs > 0)
    if (auto r = o1->warm_up(); !r) die(r.error().message);
  for (int i = 0; i < o1_runs; ++i) warm_o1.push_back(compile(*o1, plan).compile_ms);

  print("PCH build (once per cache key)", pch_build);
  print("cold compile (no PCH)", cold);
  print("warm compile (PCH in memory)", warm);
  print("warm compile, new Compiler (PCH from disk)", warm_new);
  print("link (load_plan)", link);
  print("run (static ctors + nsp_plan_main)", run);
  print("warm compile + link", warm_link);
  print("warm compile -O1 (PCH in memory)", warm_o1);
  std::printf("CPU time of the compiling thread (excludes waiting for a busy machine):\n");
  print("PCH build CPU", pch_build_cpu);
  print("cold compile CPU", cold_cpu);
  print("warm compile CPU", warm_cpu);
  print("link CPU", link_cpu);
  if (warm_link.empty()) {
    std::printf("targets: not judged (no plan was linked)\n");
  } else {
    const bool ok = stats(warm_link).median <= 150 && stats(pch_build).median <= 5000;
    std::printf("targets: warm compile + link <= 150 ms median, PCH build <= 5 s: %s\n",
                ok ? "met" : "NOT met");
  }
  std::filesystem::remove_all(root);
  return 0;
}
