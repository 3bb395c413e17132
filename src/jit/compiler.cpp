// nsp::Compiler: plan source -> ELF relocatable object in memory, with Clang 19 in-process.
// One CompilerInstance and LLVMContext per compile (thread-safe); the driver runs once per
// Compiler to find the system include paths; the runtime PCH is built from that same invocation,
// cached on disk, and served to each compile from memory.
#include "nsp/compiler.hpp"

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <sstream>
#include <system_error>
#include <thread>

#include <unistd.h>

#include <clang/AST/ASTConsumer.h>
#include <clang/AST/Decl.h>
#include <clang/AST/DeclGroup.h>
#include <clang/Basic/DiagnosticOptions.h>
#include <clang/Basic/SourceManager.h>
#include <clang/CodeGen/CodeGenAction.h>
#include <clang/Frontend/CompilerInstance.h>
#include <clang/Frontend/CompilerInvocation.h>
#include <clang/Frontend/FrontendActions.h>
#include <clang/Frontend/MultiplexConsumer.h>
#include <clang/Frontend/Utils.h>
#include <clang/Lex/HeaderSearchOptions.h>
#include <clang/Lex/PreprocessorOptions.h>
#include <llvm/ADT/SmallString.h>
#include <llvm/IR/LLVMContext.h>
#include <llvm/Support/MemoryBuffer.h>
#include <llvm/Support/VirtualFileSystem.h>
#include <llvm/Support/raw_ostream.h>

#include "diagnostics.hpp"
#include "header_access.hpp"
#include "memory_files.hpp"
#include "pch_cache.hpp"
#include "plan_loader.hpp"

#ifndef NSP_CLANG_EXECUTABLE
#define NSP_CLANG_EXECUTABLE "/usr/lib/llvm-19/bin/clang++"
#endif
#ifndef NSP_BUILD_RUNTIME_INCLUDE_DIR
#define NSP_BUILD_RUNTIME_INCLUDE_DIR ""
#endif
#ifndef NSP_INSTALL_RUNTIME_INCLUDE_DIR
#define NSP_INSTALL_RUNTIME_INCLUDE_DIR ""
#endif

namespace nsp {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// The plan's buffer name: diagnostics, DWARF and jit::locate_plan_address use it.
constexpr const char* kPlanName = "plan.cpp";
// Paths that exist only in the compiler's in-memory file system.
constexpr const char* kDriverPlanPath = "/nsp-jit/plan.cpp";
constexpr const char* kPreludePath = "/nsp-jit/pch/prelude.hpp";
constexpr const char* kPchPath = "/nsp-jit/pch/runtime.pch";

// What the PCH holds: the runtime API, the entry trampoline, the std/BGL headers plans use, and
// (built with -fpch-instantiate-templates) the template instantiations almost every plan needs:
// measured, they halve a warm compile of a 25-room plan.
constexpr std::string_view kPrelude = R"(// nsp-jit precompiled prelude
#include <nsp/runtime.hpp>
#include <nsp/runtime/plan_entry.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <queue>
#include <set>
#include <sstream>
#include <stack>
#include <stdexcept>
#include <string>
#include <tuple>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>
#include <boost/graph/breadth_first_search.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
namespace nsp::detail::pch_warm {
// Never called: its body makes the PCH hold the template instantiations nearly every plan
// needs (Graph/Task/Path copies and destructors are BGL and std containers underneath), so a
// plan's compile does not instantiate them again.
inline void instantiate_common(nsp::Graph& g, nsp::Task& t, nsp::Path& p, std::string& s) {
  nsp::Graph g2 = g;
  g2 = g;
  nsp::Graph g3 = std::move(g2);
  g3 = std::move(g);
  nsp::Task t2 = t;
  t2 = t;
  nsp::Task t3 = std::move(t2);
  nsp::Path p2 = p;
  p2 = p;
  nsp::Path p3{std::vector<std::string>{s, s + "x", std::to_string(1)}, 1.0};
  p3.push_back(s);
  std::vector<std::string> names{"a", "b"};
  names.push_back(s);
  names.emplace_back("c");
  std::vector<int> ints{1, 2};
  ints.push_back(3);
  std::vector<double> doubles(3, 0.0);
  doubles.push_back(1.0);
  std::map<std::string, int> m{{"a", 1}};
  m[s] = m.at("a");
  std::map<std::string, double> md;
  md[s] = 1.0;
  std::set<std::string> set{s};
  std::unordered_map<std::string, int> um{{"a", 1}};
  um[s] = 2;
  std::unordered_set<std::string> us{s};
  std::priority_queue<std::pair<double, std::string>, std::vector<std::pair<double, std::string>>,
                      std::greater<>> pq;
  pq.push({1.0, s});
  std::reverse(names.begin(), names.end());
  std::sort(names.begin(), names.end());
  const nsp::Graph::Bgl& b = g.bgl();
  std::vector<nsp::Graph::Vertex> pred(boost::num_vertices(b));
  std::vector<double> dist(boost::num_vertices(b));
  boost::dijkstra_shortest_paths(
      b, nsp::Graph::Vertex{0},
      boost::predecessor_map(boost::make_iterator_property_map(
                                 pred.begin(), boost::get(boost::vertex_index, b)))
          .distance_map(boost::make_iterator_property_map(dist.begin(),
                                                          boost::get(boost::vertex_index, b))));
  nsp::detail::run_entry_points<nsp::Graph (*)(), nsp::Task (*)(),
                                nsp::Path (*)(const nsp::Graph&, const nsp::Task&)>(
      nullptr, nullptr, nullptr, nullptr);
}
}  // namespace nsp::detail::pch_warm
)";

// Appended after every plan: exports nsp_plan_main and type-checks the three entry points.
// The #line names this part, so nothing here is ever reported as a plan line.
constexpr std::string_view kEntrySuffix =
    "\n#line 1 \"nsp-entry-point-check\"\n"
    "#include <nsp/runtime/plan_entry.hpp>\n"
    "NSP_PLAN_ENTRY\n";

bool has_runtime_header(const std::filesystem::path& dir) {
  std::error_code ec;
  return !dir.empty() && std::filesystem::is_regular_file(dir / "nsp" / "runtime.hpp", ec);
}

Expected<std::filesystem::path> find_runtime_include_dir(const CompileOptions& o) {
  std::error_code ec;
  if (!o.runtime_include_dir.empty()) {
    if (!has_runtime_header(o.runtime_include_dir))
      return fail("runtime include dir " + o.runtime_include_dir.string() +
                  " has no nsp/runtime.hpp");
    return std::filesystem::canonical(o.runtime_include_dir, ec);
  }
  std::vector<std::filesystem::path> candidates;
  if (const char* env = std::getenv("NSP_RUNTIME_INCLUDE_DIR"); env && *env)
    candidates.emplace_back(env);
  candidates.emplace_back(NSP_BUILD_RUNTIME_INCLUDE_DIR);
  candidates.emplace_back(NSP_INSTALL_RUNTIME_INCLUDE_DIR);
  for (const auto& c : candidates) {
    if (has_runtime_header(c)) {
      auto canon = std::filesystem::canonical(c, ec);
      if (!ec) return canon;
    }
  }
  return fail("cannot find the nsp runtime headers (nsp/runtime.hpp); set "
              "CompileOptions::runtime_include_dir or NSP_RUNTIME_INCLUDE_DIR");
}

std::vector<std::string> frontend_flags(const CompileOptions& o,
                                        const std::filesystem::path& runtime_include) {
  std::vector<std::string> f = {
      o.cxx_standard == 17 ? "-std=c++17" : "-std=c++20",
      "-fexceptions",
      "-fcxx-exceptions",
      o.opt == OptLevel::O0 ? "-O0" : o.opt == OptLevel::O1 ? "-O1" : "-O2",
      "-isystem",
      runtime_include.string(),
      "-ftemplate-depth=" + std::to_string(o.template_depth),
      "-fconstexpr-depth=" + std::to_string(o.constexpr_depth),
      "-fconstexpr-steps=" + std::to_string(o.constexpr_steps),
      "-ferror-limit=" + std::to_string(o.error_limit),
      "-fbracket-depth=256",
      "-ftemplate-backtrace-limit=6",
      "-fmacro-backtrace-limit=6",
      "-fno-color-diagnostics",
      "-fno-caret-diagnostics",  // also turns off the "N errors generated." summary
  };
  // Line tables are all fault -> line mapping needs, and cost far less than full -g.
  if (o.debug_info) f.emplace_back("-gline-tables-only");
  return f;
}

// Records where the plan defines its entry points, so a failed entry check can name the line.
class EntryDeclRecorder : public clang::ASTConsumer {
 public:
  EntryDeclRecorder(clang::SourceManager& sm, jit::EntryPointLines& lines)
      : sm_(sm), lines_(lines) {}
  bool HandleTopLevelDecl(clang::DeclGroupRef group) override {
    for (clang::Decl* d : group) {
      auto* fn = llvm::dyn_cast<clang::FunctionDecl>(d);
      if (!fn || !fn->getIdentifier()) continue;
      llvm::StringRef name = fn->getName();
      if (name != "create_graph" && name != "make_task" && name != "solve_problem") continue;
      clang::SourceLocation loc = sm_.getFileLoc(fn->getLocation());
      clang::FileID fid = sm_.getFileID(loc);
      if (fid != sm_.getMainFileID()) continue;
      lines_.emplace(std::string(name),
                     static_cast<int>(sm_.getLineNumber(fid, sm_.getFileOffset(loc))));
    }
    return true;
  }

 private:
  clang::SourceManager& sm_;
  jit::EntryPointLines& lines_;
};

// EmitObj, plus the entry-point recorder in front of code generation.
class PlanObjectAction : public clang::EmitObjAction {
 public:
  explicit PlanObjectAction(jit::EntryPointLines& lines) : lines_(lines) {}

 protected:
  std::unique_ptr<clang::ASTConsumer> CreateASTConsumer(clang::CompilerInstance& ci,
                                                        llvm::StringRef in_file) override {
    auto codegen = EmitObjAction::CreateASTConsumer(ci, in_file);
    if (!codegen) return nullptr;
    std::vector<std::unique_ptr<clang::ASTConsumer>> consumers;
    consumers.push_back(std::make_unique<EntryDeclRecorder>(ci.getSourceManager(), lines_));
    consumers.push_back(std::move(codegen));
    return std::make_unique<clang::MultiplexConsumer>(std::move(consumers));
  }

 private:
  jit::EntryPointLines& lines_;
};

}  // namespace

struct Compiler::Impl {
  CompileOptions options;
  std::filesystem::path runtime_include;
  std::filesystem::path cache_dir;
  // The driver's result for a plan compile; copied per compile (read-only after create()).
  std::shared_ptr<const clang::CompilerInvocation> base;
  std::string pch_key;
  llvm::IntrusiveRefCntPtr<llvm::vfs::FileSystem> header_fs;

  // The PCH bytes, shared with compiles in flight; replaced when rebuilt.
  mutable std::mutex pch_mutex;
  mutable std::shared_ptr<const jit::PchBlob> pch;

  struct PchResult {
    std::shared_ptr<const jit::PchBlob> bytes;
    bool built = false;
    std::string error;
  };
  PchResult ensure_pch(bool rebuild) const;
  std::shared_ptr<const jit::PchBlob> build_pch(std::string& error) const;

  // A fresh invocation for one compile or PCH build.
  std::shared_ptr<clang::CompilerInvocation> invocation() const {
    return std::make_shared<clang::CompilerInvocation>(*base);
  }
  llvm::IntrusiveRefCntPtr<llvm::vfs::FileSystem> file_system(
      const std::shared_ptr<const jit::PchBlob>& pch_bytes) const {
    std::vector<std::pair<std::string, llvm::MemoryBufferRef>> files = {
        {kPreludePath, llvm::MemoryBufferRef(llvm::StringRef(kPrelude.data(), kPrelude.size()),
                                             kPreludePath)}};
    if (pch_bytes) files.emplace_back(kPchPath, llvm::MemoryBufferRef(pch_bytes->payload, kPchPath));
    return jit::make_memory_files_file_system(header_fs, std::move(files));
  }
};

std::shared_ptr<const jit::PchBlob> Compiler::Impl::build_pch(std::string& error) const {
  auto inv = invocation();
  auto& fe = inv->getFrontendOpts();
  fe.Inputs.clear();
  fe.Inputs.emplace_back(kPreludePath, clang::InputKind(clang::Language::CXX).getHeader());
  fe.ProgramAction = clang::frontend::GeneratePCH;
  // Clang writes the PCH to a file; put it next to the cache (or in /tmp) and read it back.
  std::error_code ec;
  std::filesystem::path dir = cache_dir;
  std::filesystem::create_directories(dir, ec);
  if (ec || ::access(dir.c_str(), W_OK) != 0) dir = std::filesystem::temp_directory_path(ec);
  std::ostringstream name;
  name << "build-" << ::getpid() << "-" << std::hash<std::thread::id>{}(std::this_thread::get_id())
       << ".pch";
  std::filesystem::path out = dir / name.str();
  fe.OutputFile = out.string();
  inv->getLangOpts().PCHInstantiateTemplates = true;

  jit::PlanDiagnosticCollector collector(kPrelude, nullptr);
  clang::CompilerInstance ci;
  ci.setInvocation(std::move(inv));
  ci.createDiagnostics(&collector, /*ShouldOwnClient=*/false);
  ci.createFileManager(file_system(nullptr));
  ci.setVerboseOutputStream(std::make_unique<llvm::raw_null_ostream>());
  clang::GeneratePCHAction action;
  bool ok = ci.ExecuteAction(action) && !collector.has_errors();
  std::shared_ptr<const jit::PchBlob> bytes;
  if (ok) bytes = jit::pch_blob_from_file(out);
  std::filesystem::remove(out, ec);
  if (!bytes) error = "building the runtime PCH failed: " + collector.summary();
  return bytes;
}

Compiler::Impl::PchResult Compiler::Impl::ensure_pch(bool rebuild) const {
  std::lock_guard<std::mutex> lock(pch_mutex);
  const std::filesystem::path file = jit::pch_cache_file(cache_dir, pch_key);
  PchResult r;
  if (rebuild) {
    pch.reset();
    std::error_code ec;
    std::filesystem::remove(file, ec);
  }
  if (!pch && !rebuild) {
    pch = jit::read_pch_cache(file);
  }
  if (!pch) {
    auto built = build_pch(r.error);
    if (!built) return r;
    // Best effort: a read-only cache directory is not an error.
    jit::write_pch_cache(file, std::string_view(built->payload.data(), built->payload.size()));
    pch = std::move(built);
    r.built = true;
  }
  r.bytes = pch;
  return r;
}

Expected<std::unique_ptr<Compiler>> Compiler::create(const CompileOptions& options) {
  jit::initialize_native_target();
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  auto include = find_runtime_include_dir(options);
  if (!include) return unexpected(include.error());
  impl->runtime_include = *include;
  impl->cache_dir = options.cache_dir.empty() ? jit::default_pch_cache_dir() : options.cache_dir;

  // Run the driver once: it fills in the resource dir and the system include paths.
  std::vector<std::string> argv = {NSP_CLANG_EXECUTABLE, "--no-default-config"};
  for (auto& f : frontend_flags(options, impl->runtime_include)) argv.push_back(std::move(f));
  for (const char* a : {"-c", kDriverPlanPath, "-o", "/nsp-jit/plan.o"}) argv.emplace_back(a);
  std::vector<const char*> args;
  for (const auto& a : argv) args.push_back(a.c_str());

  jit::PlanDiagnosticCollector collector("", nullptr);
  auto diag_opts = llvm::makeIntrusiveRefCnt<clang::DiagnosticOptions>();
  auto diags = clang::CompilerInstance::createDiagnostics(diag_opts.get(), &collector,
                                                          /*ShouldOwnClient=*/false);
  auto driver_memory = llvm::makeIntrusiveRefCnt<llvm::vfs::InMemoryFileSystem>();
  driver_memory->addFile(kDriverPlanPath, 0, llvm::MemoryBuffer::getMemBuffer(""));
  auto driver_fs =
      llvm::makeIntrusiveRefCnt<llvm::vfs::OverlayFileSystem>(llvm::vfs::getRealFileSystem());
  driver_fs->pushOverlay(driver_memory);
  std::vector<std::string> cc1_args;
  clang::CreateInvocationOptions cio;
  cio.Diags = diags;
  cio.VFS = driver_fs;
  cio.CC1Args = &cc1_args;
  std::shared_ptr<clang::CompilerInvocation> inv = clang::createInvocation(args, std::move(cio));
  if (!inv || collector.has_errors())
    return fail("the Clang driver rejected the plan flags: " + collector.summary());
  // In-process compiles must free what they allocate (the driver asks cc1 to leak for speed).
  inv->getFrontendOpts().DisableFree = false;
  inv->getCodeGenOpts().DisableFree = false;
  inv->getDiagnosticOpts().ShowCarets = false;
  inv->getDiagnosticOpts().ShowColors = false;
  impl->base = inv;

  // Visible to plans: the runtime headers and the driver's system include directories.
  std::vector<std::string> allowed = {impl->runtime_include.string()};
  const clang::HeaderSearchOptions& hs = inv->getHeaderSearchOpts();
  for (const auto& entry : hs.UserEntries) allowed.push_back(entry.Path);
  if (!hs.ResourceDir.empty()) allowed.push_back(hs.ResourceDir + "/include");
  impl->header_fs = jit::make_header_only_file_system(allowed);

  impl->pch_key = jit::pch_cache_key(cc1_args, kPrelude, impl->runtime_include);
  return std::unique_ptr<Compiler>(new Compiler(std::move(impl)));
}

Compiler::Compiler(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Compiler::~Compiler() = default;
const CompileOptions& Compiler::options() const { return impl_->options; }
const std::filesystem::path& Compiler::runtime_include_dir() const {
  return impl_->runtime_include;
}
const std::filesystem::path& Compiler::cache_dir() const { return impl_->cache_dir; }

Expected<void> Compiler::warm_up() const {
  if (!impl_->options.use_pch) return {};
  auto r = impl_->ensure_pch(false);
  if (!r.bytes) return fail(r.error);
  return {};
}

Expected<CompiledPlan, CompileFailure> Compiler::compile(std::string_view source) const {
  const auto t0 = Clock::now();
  if (source.size() > impl_->options.max_source_bytes) {
    CompileFailure f;
    f.message = "the plan is " + std::to_string(source.size()) + " bytes; at most " +
                std::to_string(impl_->options.max_source_bytes) + " are compiled";
    f.diagnostics.push_back({Severity::error, 0, 0, f.message, ""});
    return unexpected(std::move(f));
  }
  std::string text;
  text.reserve(source.size() + kEntrySuffix.size());
  text.append(source);
  text.append(kEntrySuffix);

  CompiledPlan plan;
  std::shared_ptr<const jit::PchBlob> pch;
  bool pch_rebuilt = false;
  if (impl_->options.use_pch) {
    const auto tp = Clock::now();
    auto r = impl_->ensure_pch(false);
    pch = r.bytes;  // a PCH that cannot be built only makes this compile slower
    plan.built_pch = r.built;
    plan.pch_ms = ms_since(tp);
  }

  for (;;) {
    auto inv = impl_->invocation();
    auto& fe = inv->getFrontendOpts();
    fe.Inputs.clear();
    // From memory, with no file behind it: `#include __FILE__` finds nothing to recurse into.
    fe.Inputs.emplace_back(llvm::MemoryBufferRef(text, kPlanName),
                           clang::InputKind(clang::Language::CXX));
    fe.ProgramAction = clang::frontend::EmitObj;
    if (pch) inv->getPreprocessorOpts().ImplicitPCHInclude = kPchPath;

    jit::EntryPointLines entry_lines;
    jit::PlanDiagnosticCollector collector(source, &entry_lines);
    clang::CompilerInstance ci;
    ci.setInvocation(std::move(inv));
    ci.createDiagnostics(&collector, /*ShouldOwnClient=*/false);
    ci.createFileManager(impl_->file_system(pch));
    ci.setVerboseOutputStream(std::make_unique<llvm::raw_null_ostream>());
    llvm::SmallVector<char, 0> object;
    ci.setOutputStream(std::make_unique<llvm::raw_svector_ostream>(object));
    PlanObjectAction action(entry_lines);
    const bool ok = ci.ExecuteAction(action) && !collector.has_errors();

    if (!ok && pch && collector.pch_unusable() && !pch_rebuilt) {
      // Stale (system headers changed) or unreadable PCH: rebuild it once and retry.
      const auto tp = Clock::now();
      auto r = impl_->ensure_pch(true);
      plan.pch_ms += ms_since(tp);
      plan.built_pch = r.built;
      pch = r.bytes;
      pch_rebuilt = true;
      continue;
    }
    if (!ok || object.empty()) {
      CompileFailure f;
      f.message = collector.summary();
      f.diagnostics = collector.take();
      if (f.diagnostics.empty())
        f.diagnostics.push_back({Severity::error, 0, 0, f.message, ""});
      f.compile_ms = ms_since(t0);
      return unexpected(std::move(f));
    }
    plan.object.assign(object.begin(), object.end());
    plan.diagnostics = collector.take();
    plan.used_pch = pch != nullptr;
    plan.compile_ms = ms_since(t0);
    return plan;
  }
}

}  // namespace nsp
