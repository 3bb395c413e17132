// The sandboxed worker (see worker.hpp). The order of the hardening steps matters: each comment
// says why a step sits where it does.
#include "worker.hpp"

#include <cxxabi.h>
#include <fcntl.h>
#include <grp.h>
#include <sched.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/ucontext.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>
#include <unordered_map>

#include "plan_object.hpp"
#include "result_protocol.hpp"
#include "huge_heap.hpp"
#include "seccomp_policy.hpp"

namespace nsp::sandbox {
namespace {

using nsp::detail::Stage;

// State the signal and terminate handlers need; nothing else in the worker is global.
alignas(16) char g_altstack[64 * 1024];
pid_t g_self = 0;
std::uintptr_t g_stack_top = 0;
std::uintptr_t g_stack_limit = 0;
volatile sig_atomic_t g_stage = 0;

constexpr uid_t kNobody = 65534;

[[noreturn]] void setup_failed(const char* what) {
  // Before seccomp, stderr is the captured pipe: the parent shows this text.
  const char prefix[] = "nsp sandbox setup failed: ";
  (void)!::write(2, prefix, sizeof prefix - 1);
  (void)!::write(2, what, std::strlen(what));
  (void)!::write(2, "\n", 1);
  _exit(kWorkerSetupFailed);
}

void put32(char*& p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) *p++ = static_cast<char>(v >> (8 * i) & 0xFF);
}
void put64(char*& p, std::uint64_t v) {
  put32(p, static_cast<std::uint32_t>(v));
  put32(p, static_cast<std::uint32_t>(v >> 32));
}

// Async-signal-safe: a fault frame assembled on the (alternate) stack, one write, then the
// signal again with its default action (SA_RESETHAND) so the exit status shows it too.
void on_fatal_signal(int sig, siginfo_t* si, void* context) {
  char buf[64];
  char* p = buf;
  const auto type = static_cast<std::uint16_t>(FrameType::fault);
  *p++ = static_cast<char>(type & 0xFF);
  *p++ = static_cast<char>(type >> 8);
  put32(p, 4 + 4 + 8 + 8 + 4 + 4 + 1);
  const auto* uc = static_cast<const ucontext_t*>(context);
  const auto ip = static_cast<std::uint64_t>(uc->uc_mcontext.gregs[REG_RIP]);
  const auto sp = static_cast<std::uintptr_t>(uc->uc_mcontext.gregs[REG_RSP]);
  const auto addr = reinterpret_cast<std::uintptr_t>(si->si_addr);
  std::uint8_t flags = 0;
  int nr = -1;
  std::uint32_t arch = 0;
  if (sig == SIGSEGV || sig == SIGBUS) {
    if (uc->uc_mcontext.gregs[REG_ERR] & 2) flags |= kFaultWrite;
    const std::uintptr_t dist = g_stack_top > addr ? g_stack_top - addr : 0;
    const std::uintptr_t near_sp = sp > addr ? sp - addr : addr - sp;
    if (dist > g_stack_limit / 2 && dist < g_stack_limit + (1u << 20) && near_sp < (1u << 20))
      flags |= kFaultStackOverflow;
  }
  if (sig == SIGSYS) {
    nr = si->si_syscall;
    arch = si->si_arch;
  }
  put32(p, static_cast<std::uint32_t>(sig));
  put32(p, static_cast<std::uint32_t>(si->si_code));
  put64(p, addr);
  put64(p, ip);
  put32(p, static_cast<std::uint32_t>(nr));
  put32(p, arch);
  *p++ = static_cast<char>(flags);
  (void)!::write(kWorkerResultFd, buf, static_cast<std::size_t>(p - buf));
  ::kill(g_self, sig);  // pending until we return; then the default action ends the worker
}

void write_frame(const std::string& frame) {
  if (!write_all(kWorkerResultFd, frame.data(), frame.size())) _exit(kWorkerSetupFailed);
}

void write_exception(int stage, const char* mangled, const char* what, bool no_solution,
                     bool via_terminate) {
  FrameWriter w;
  w.u8(static_cast<std::uint8_t>(stage)).str(mangled ? mangled : "").str(what ? what : "");
  w.u8(no_solution).u8(via_terminate);
  write_frame(w.frame(FrameType::exception));
}

// An exception that escaped everything (a static constructor, or a noexcept function) or a
// plain std::terminate(): report what we can, then abort (which the SIGABRT handler reports).
[[noreturn]] void on_terminate() {
  if (std::exception_ptr ep = std::current_exception()) {
    const std::type_info* t = abi::__cxa_current_exception_type();
    std::string what;
    try {
      std::rethrow_exception(ep);
    } catch (const std::exception& e) {
      what = e.what();
    } catch (...) {
    }
    write_exception(g_stage, t ? t->name() : "", what.c_str(), false, true);
  } else {
    write_frame(FrameWriter().frame(FrameType::terminate));
  }
  std::abort();
}

// Serialises what the plan produced; the only object the plan ever calls into.
class ResultSink final : public nsp::detail::PlanSink {
 public:
  void enter(Stage stage) override {
    g_stage = static_cast<int>(stage);
    write_frame(FrameWriter().u8(static_cast<std::uint8_t>(stage)).frame(FrameType::stage));
  }
  void graph(const Graph& g) override {
    FrameWriter w;
    const auto rooms = g.rooms();
    std::unordered_map<std::string, std::uint32_t> index;
    w.u32(static_cast<std::uint32_t>(rooms.size()));
    for (const auto& r : rooms) {
      index.emplace(r, static_cast<std::uint32_t>(index.size()));
      w.str(r);
    }
    const auto doors = g.doors();
    w.u32(static_cast<std::uint32_t>(doors.size()));
    for (const auto& d : doors) w.u32(index.at(d.a)).u32(index.at(d.b)).f64(d.weight);
    write_frame(w.frame(FrameType::graph));
  }
  void task(const Task& t) override {
    FrameWriter w;
    w.u8(static_cast<std::uint8_t>(t.kind)).str(t.start).str(t.goal);
    w.u8(static_cast<std::uint8_t>(t.visit));
    w.u32(static_cast<std::uint32_t>(t.avoid_rooms.size()));
    for (const auto& r : t.avoid_rooms) w.str(r);
    w.u32(static_cast<std::uint32_t>(t.avoid_moves.size()));
    for (const auto& m : t.avoid_moves) w.str(m.from).str(m.to);
    w.u32(static_cast<std::uint32_t>(t.visit_rooms.size()));
    for (const auto& r : t.visit_rooms) w.str(r);
    write_frame(w.frame(FrameType::task));
  }
  void path(const Path& p) override {
    FrameWriter w;
    w.u32(static_cast<std::uint32_t>(p.rooms.size()));
    for (const auto& r : p.rooms) w.str(r);
    w.u8(p.cost.has_value()).f64(p.cost.value_or(0));
    write_frame(w.frame(FrameType::path));
    has_path_ = true;
  }
  void exception(Stage stage, const char* mangled_type, const char* what,
                 bool is_no_solution) override {
    write_exception(static_cast<int>(stage), mangled_type, what, is_no_solution, false);
  }
  bool has_path() const { return has_path_; }

 private:
  bool has_path_ = false;
};

// fds: 0 = /dev/null, 1 = stdout pipe, 2 = stderr pipe, 3 = result pipe, 4 = the object
// (closed after reading); everything else the zygote had is closed.
void arrange_fds(const WorkerConfig& c) {
  const int src[] = {c.devnull, c.out, c.err, c.result, c.object};
  int high[5];
  for (int i = 0; i < 5; ++i)
    if ((high[i] = fcntl(src[i], F_DUPFD_CLOEXEC, 64)) < 0) setup_failed("fcntl F_DUPFD");
  for (int i = 0; i < 5; ++i)
    if (dup2(high[i], i) < 0) setup_failed("dup2");
  if (syscall(SYS_close_range, 5u, ~0u, 0u) != 0) {
    for (int fd = 5; fd < 4096; ++fd) close(fd);
  }
}

std::string read_object(std::size_t size) {
  std::string object(size, '\0');
  std::size_t got = 0;
  while (got < size) {
    const ssize_t n = pread(4, object.data() + got, size - got, static_cast<off_t>(got));
    if (n <= 0) setup_failed("reading the plan object");
    got += static_cast<std::size_t>(n);
  }
  close(4);
  return object;
}

void install_signal_handlers() {
  stack_t ss{};
  ss.ss_sp = g_altstack;
  ss.ss_size = sizeof g_altstack;
  if (sigaltstack(&ss, nullptr) != 0) setup_failed("sigaltstack");
  struct sigaction sa {};
  sa.sa_sigaction = on_fatal_signal;
  sa.sa_flags = SA_SIGINFO | SA_ONSTACK | SA_RESETHAND;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGTRAP, SIGABRT, SIGSYS})
    if (sigaction(sig, &sa, nullptr) != 0) setup_failed("sigaction");
  // Everything else at its default, so nothing inherited from the zygote masks a kill.
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  signal(SIGPIPE, SIG_DFL);
  std::set_terminate(on_terminate);
}

void set_limit(int resource, rlim_t soft, rlim_t hard) {
  const rlimit r{soft, hard};
  if (setrlimit(resource, &r) != 0) setup_failed("setrlimit");
}

void apply_rlimits(const RunRequest& req) {
  const rlim_t mem = req.memory_bytes;
  set_limit(RLIMIT_DATA, mem, mem);
  // Address space counts reservations (JIT slabs, libraries already mapped): a generous cap
  // that still stops absurd mappings.
  set_limit(RLIMIT_AS, mem + (rlim_t{4} << 30), mem + (rlim_t{4} << 30));
  set_limit(RLIMIT_CPU, req.cpu_s, req.cpu_s + 1);  // soft < hard: SIGXCPU first
  set_limit(RLIMIT_FSIZE, 0, 0);
  set_limit(RLIMIT_CORE, 0, 0);
  set_limit(RLIMIT_NOFILE, 8, 8);
  set_limit(RLIMIT_MEMLOCK, 0, 0);
  set_limit(RLIMIT_MSGQUEUE, 0, 0);
}

// Root in the zygote means root in the worker; become nobody so a seccomp escape would still
// not be root. setgroups first: it needs the privilege we are about to drop.
bool drop_uid() {
  if (geteuid() != 0) return false;
  if (setgroups(0, nullptr) != 0 || setresgid(kNobody, kNobody, kNobody) != 0 ||
      setresuid(kNobody, kNobody, kNobody) != 0)
    setup_failed("dropping to uid nobody");
  set_limit(RLIMIT_NPROC, 0, 0);
  return true;
}

// A credentials change clears the parent-death signal, so this runs again after drop_uid().
void die_with_parent(pid_t parent) {
  if (prctl(PR_SET_PDEATHSIG, SIGKILL) != 0) setup_failed("PR_SET_PDEATHSIG");
  if (getppid() != parent) _exit(kWorkerSetupFailed);  // the zygote died before we armed it
}

std::uint32_t enter_namespaces(std::uint32_t wanted) {
  std::uint32_t got = 0;
  int flags = 0;
  if (wanted & kLayerNetNs) flags |= CLONE_NEWNET;
  if (wanted & kLayerIpcNs) flags |= CLONE_NEWIPC;
  if (flags == 0) return 0;
  if (geteuid() != 0 && (wanted & kLayerUserNs)) flags |= CLONE_NEWUSER;
  if (unshare(flags) == 0) got = wanted & (kLayerNetNs | kLayerIpcNs | kLayerUserNs);
  return got;
}

}  // namespace

std::uint32_t probe_layers() {
  std::uint32_t layers = 0;
  int flags = CLONE_NEWNET | CLONE_NEWIPC;
  if (geteuid() != 0) flags |= CLONE_NEWUSER;
  if (unshare(flags) == 0) {
    layers |= kLayerNetNs | kLayerIpcNs;
    if (flags & CLONE_NEWUSER) layers |= kLayerUserNs;
  }
  if (geteuid() == 0 && setgroups(0, nullptr) == 0 && setresgid(kNobody, kNobody, kNobody) == 0 &&
      setresuid(kNobody, kNobody, kNobody) == 0)
    layers |= kLayerUidDrop;
  if (prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) == 0) layers |= kLayerNoNewPrivs;
  std::string error;
  if ((layers & kLayerNoNewPrivs) && install_plan_filter(getpid(), kWorkerResultFd, error))
    layers |= kLayerSeccomp;
  return layers;
}

void run_worker(const WorkerConfig& c) {
  // 1. Own session and process group: the zygote can kill everything the run started at once.
  setsid();
  // 2. Die with the zygote (which dies with the parent).
  die_with_parent(c.zygote);
  // 3. Only our pipes; the zygote's control socket and other runs' fds are gone.
  arrange_fds(c);
  // 4. Nothing inherited through the environment (the zygote already scrubbed it).
  clearenv();
  // 5. Report faults from here on, on a stack of their own (stack overflow).
  int stack_marker = 0;
  g_self = getpid();
  g_stack_top = reinterpret_cast<std::uintptr_t>(&stack_marker);
  rlimit stack{};
  getrlimit(RLIMIT_STACK, &stack);
  g_stack_limit = stack.rlim_cur == RLIM_INFINITY ? (8u << 20) : stack.rlim_cur;
  install_signal_handlers();
  write_frame(FrameWriter::header());  // first, so even a crash while linking is reported
  // 6. Namespaces (before the uid drop: unsharing needs the privilege).
  enter_namespaces(c.layers);
  // 7. Link while mmap(PROT_EXEC) is still allowed.
  const std::string object = read_object(c.request.object_size);
  auto linked = link_plan_object(object);
  if (!linked) {
    write_frame(FrameWriter().str(linked.error().message).frame(FrameType::link_error));
    _exit(0);
  }
  {
    FrameWriter w;
    w.f64(linked->link_ms).u32(static_cast<std::uint32_t>(linked->sections.size()));
    for (const auto& s : linked->sections) w.str(s.name).u64(s.address).u64(s.size);
    w.u32(static_cast<std::uint32_t>(linked->symbols.size()));
    for (const auto& s : linked->symbols) w.str(s.name).u64(s.address).u64(s.size);
    write_frame(w.frame(FrameType::linked));
  }
  // 8. stdio allocates its buffer (and fstat()s the fd) on first use: do it now, not under
  //    seccomp, where fstat is not allowed.
  setvbuf(stdout, nullptr, _IOFBF, BUFSIZ);
  std::fputs("", stdout);
  // 9. Huge pages for the plan's heap (a quarter of its memory limit, at most 512 MiB;
  //    nothing is touched), then limits, then credentials, then no_new_privs + seccomp (last:
  //    it forbids the others).
  prepare_huge_page_heap(c.request.memory_bytes / 4);
  apply_rlimits(c.request);
  if (c.layers & kLayerUidDrop) drop_uid();
  prctl(PR_SET_DUMPABLE, 0);  // no ptrace or /proc/<pid>/mem from other workers (same uid)
  die_with_parent(c.zygote);
  if (prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0) setup_failed("PR_SET_NO_NEW_PRIVS");
  std::string error;
  if ((c.layers & kLayerSeccomp) && !install_plan_filter(g_self, kWorkerResultFd, error))
    setup_failed(error.c_str());
  // 10. The plan: static constructors, then the three entry points.
  linked->run_static_constructors();
  ResultSink sink;
  linked->entry(&sink);
  std::fflush(stdout);
  if (sink.has_path()) write_frame(FrameWriter().frame(FrameType::done));
  // No exit(): the plan's static destructors and atexit handlers do not run.
  _exit(0);
}

}  // namespace nsp::sandbox
