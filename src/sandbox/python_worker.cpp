// The Python worker (see python_worker.hpp): the same hardening as the C++ worker (worker.cpp)
// up to the point where the C++ worker links the plan, then execve of /usr/bin/python3 under a
// first, coarse seccomp filter; the bootstrap installs the strict filter after its imports.
// The steps mirror worker.cpp's (kept separate so the C++ path stays untouched); each says why.
#include <fcntl.h>
#include <grp.h>
#include <sched.h>
#include <seccomp.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <memory>
#include <string>

#include "huge_heap.hpp"
#include "python_worker.hpp"
#include "seccomp_policy.hpp"

namespace nsp::sandbox {
namespace {

constexpr uid_t kNobody = 65534;

[[noreturn]] void setup_failed(const char* what) {
  // Before exec the result fd is ours: a setup_failed line the parent recognises.
  std::string line = "{\"t\": \"setup_failed\", \"message\": \"worker: ";
  for (const char* p = what; *p; ++p)
    if (*p != '"' && *p != '\\' && static_cast<unsigned char>(*p) >= 0x20) line.push_back(*p);
  line += "\"}\n";
  (void)!::write(kWorkerResultFd, line.data(), line.size());
  _exit(kWorkerSetupFailed);
}

struct FilterDeleter {
  void operator()(void* ctx) const { seccomp_release(static_cast<scmp_filter_ctx>(ctx)); }
};
using FilterHolder = std::unique_ptr<void, FilterDeleter>;

// The coarse filter for python's start-up (imports read files, map libraries executable):
// everything allowed except what no start-up needs and a plan must never reach early —
// networking, processes and threads, other processes, kernel attack surface. execve stays
// allowed for our one exec; the strict filter forbids it.
bool install_startup_filter(pid_t self, std::string& error) {
  FilterHolder holder(seccomp_init(SCMP_ACT_ALLOW));
  auto* ctx = static_cast<scmp_filter_ctx>(holder.get());
  if (!ctx) return error = "seccomp_init failed", false;
  int rc = 0;
  auto deny = [&](int nr) {
    if (rc == 0) rc = seccomp_rule_add(ctx, SCMP_ACT_KILL_PROCESS, nr, 0);
  };
  for (int nr : {SCMP_SYS(socket), SCMP_SYS(socketpair), SCMP_SYS(connect), SCMP_SYS(bind),
                 SCMP_SYS(listen), SCMP_SYS(accept), SCMP_SYS(accept4), SCMP_SYS(fork),
                 SCMP_SYS(vfork), SCMP_SYS(clone), SCMP_SYS(execveat), SCMP_SYS(ptrace),
                 SCMP_SYS(process_vm_readv), SCMP_SYS(process_vm_writev), SCMP_SYS(pidfd_open),
                 SCMP_SYS(pidfd_send_signal), SCMP_SYS(pidfd_getfd), SCMP_SYS(unshare),
                 SCMP_SYS(setns), SCMP_SYS(mount), SCMP_SYS(umount2), SCMP_SYS(pivot_root),
                 SCMP_SYS(chroot), SCMP_SYS(keyctl), SCMP_SYS(add_key), SCMP_SYS(request_key),
                 SCMP_SYS(bpf), SCMP_SYS(perf_event_open), SCMP_SYS(userfaultfd),
                 SCMP_SYS(io_uring_setup), SCMP_SYS(kexec_load), SCMP_SYS(init_module),
                 SCMP_SYS(finit_module), SCMP_SYS(open_by_handle_at), SCMP_SYS(name_to_handle_at),
                 SCMP_SYS(tkill), SCMP_SYS(setuid), SCMP_SYS(setgid), SCMP_SYS(setresuid),
                 SCMP_SYS(setresgid), SCMP_SYS(setgroups)})
    deny(nr);
  if (rc == 0)
    rc = seccomp_rule_add(ctx, SCMP_ACT_KILL_PROCESS, SCMP_SYS(kill), 1,
                          SCMP_A0(SCMP_CMP_NE, static_cast<scmp_datum_t>(self)));
  if (rc == 0)
    rc = seccomp_rule_add(ctx, SCMP_ACT_KILL_PROCESS, SCMP_SYS(tgkill), 1,
                          SCMP_A0(SCMP_CMP_NE, static_cast<scmp_datum_t>(self)));
  if (rc == 0) rc = seccomp_rule_add(ctx, SCMP_ACT_ERRNO(ENOSYS), SCMP_SYS(clone3), 0);
  if (rc != 0) return error = "seccomp_rule_add (start-up filter) failed: " + std::to_string(rc), false;
  if ((rc = seccomp_load(ctx)) != 0)
    return error = "seccomp_load (start-up filter) failed: " + std::to_string(rc), false;
  return true;
}

void set_limit(int resource, rlim_t soft, rlim_t hard) {
  const rlimit r{soft, hard};
  if (setrlimit(resource, &r) != 0) setup_failed("setrlimit");
}

void die_with_parent(pid_t parent) {
  if (prctl(PR_SET_PDEATHSIG, SIGKILL) != 0) setup_failed("PR_SET_PDEATHSIG");
  if (getppid() != parent) _exit(kWorkerSetupFailed);
}

}  // namespace

bool export_python_filter(pid_t self, int fd, std::string& error) {
  FilterHolder holder(seccomp_init(SCMP_ACT_KILL_PROCESS));
  auto* ctx = static_cast<scmp_filter_ctx>(holder.get());
  if (!ctx) return error = "seccomp_init failed", false;
  AllowList rules(ctx);
  // Memory never executable (no new code after the imports), output to 1, 2 and the result
  // pipe, clocks...: the rules C++ plans run under too.
  rules.shared_plan_rules(kWorkerResultFd);
  for (int nr : {SCMP_SYS(getpid), SCMP_SYS(gettid), SCMP_SYS(getppid), SCMP_SYS(getuid),
                 SCMP_SYS(geteuid), SCMP_SYS(getgid), SCMP_SYS(getegid), SCMP_SYS(rt_sigprocmask),
                 SCMP_SYS(rt_sigreturn), SCMP_SYS(sigaltstack), SCMP_SYS(restart_syscall),
                 SCMP_SYS(exit), SCMP_SYS(exit_group)})
    rules.allow(nr);
  rules.allow_if(SCMP_SYS(kill), SCMP_A0(SCMP_CMP_EQ, static_cast<scmp_datum_t>(self)));
  rules.allow_if(SCMP_SYS(tgkill), SCMP_A0(SCMP_CMP_EQ, static_cast<scmp_datum_t>(self)));
  rules.allow_if(SCMP_SYS(prlimit64), SCMP_A2(SCMP_CMP_EQ, 0));
  // The bootstrap's check that the filter is active: prctl(PR_GET_SECCOMP) and nothing else.
  rules.allow_if(SCMP_SYS(prctl), SCMP_A0(SCMP_CMP_EQ, PR_GET_SECCOMP));
  int rc = rules.error();
  if (rc == 0) rc = seccomp_rule_add(ctx, SCMP_ACT_ERRNO(ENOSYS), SCMP_SYS(clone3), 0);
  if (rc != 0) return error = "seccomp_rule_add failed: " + std::to_string(rc), false;
  if ((rc = seccomp_export_bpf(ctx, fd)) != 0)
    return error = "seccomp_export_bpf failed: " + std::to_string(rc), false;
  return true;
}

void run_python_worker(const WorkerConfig& c) {
  // 1. Own session and process group; 2. die with the zygote.
  setsid();
  die_with_parent(c.zygote);
  const pid_t self = getpid();
  // 3. The strict filter, built here (libseccomp is in this image, not in python's), as BPF
  //    in a memfd the bootstrap reads.
  const int filter = memfd_create("nsp-python-filter", MFD_CLOEXEC);
  std::string error;
  if (filter < 0) setup_failed("memfd_create");
  if (!export_python_filter(self, filter, error)) setup_failed(error.c_str());
  if (lseek(filter, 0, SEEK_SET) != 0) setup_failed("lseek");
  // 4. fds: 0 /dev/null, 1/2 capped pipes, 3 result, 4 program, 5 filter; nothing else. The
  //    dups at 64+ keep a source from being overwritten before it is copied; dup2 clears
  //    O_CLOEXEC on the targets, so exactly these six survive execve.
  const int src[] = {c.devnull, c.out, c.err, c.result, c.object, filter};
  int high[6];
  for (int i = 0; i < 6; ++i)
    if ((high[i] = fcntl(src[i], F_DUPFD_CLOEXEC, 64)) < 0) setup_failed("fcntl F_DUPFD");
  for (int i = 0; i < 6; ++i)
    if (dup2(high[i], i) < 0) setup_failed("dup2");
  if (syscall(SYS_close_range, 6u, ~0u, 0u) != 0)
    for (int fd = 6; fd < 4096; ++fd) close(fd);
  // The parent wrote the program through the same open file: its offset is at the end.
  if (lseek(kPythonProgramFd, 0, SEEK_SET) != 0) setup_failed("lseek on the program");
  // 5. Empty environment (the zygote already zeroed what it inherited).
  clearenv();
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  signal(SIGPIPE, SIG_DFL);
  // 6. Namespaces while still privileged.
  int ns = 0;
  if (c.layers & kLayerNetNs) ns |= CLONE_NEWNET;
  if (c.layers & kLayerIpcNs) ns |= CLONE_NEWIPC;
  if (ns && geteuid() != 0 && (c.layers & kLayerUserNs)) ns |= CLONE_NEWUSER;
  if (ns) (void)unshare(ns);
  // 7. rlimits as the C++ worker, but a few more fds: the interpreter opens its modules one at
  //    a time during start-up (no fd can be opened after the strict filter anyway).
  const rlim_t mem = c.request.memory_bytes;
  set_limit(RLIMIT_DATA, mem, mem);
  set_limit(RLIMIT_AS, mem + (rlim_t{4} << 30), mem + (rlim_t{4} << 30));
  set_limit(RLIMIT_CPU, c.request.cpu_s, c.request.cpu_s + 1);
  set_limit(RLIMIT_FSIZE, 0, 0);
  set_limit(RLIMIT_CORE, 0, 0);
  set_limit(RLIMIT_NOFILE, 16, 16);
  set_limit(RLIMIT_MEMLOCK, 0, 0);
  set_limit(RLIMIT_MSGQUEUE, 0, 0);
  // 8. Credentials: nobody, no groups, no processes.
  if ((c.layers & kLayerUidDrop) && geteuid() == 0) {
    if (setgroups(0, nullptr) != 0 || setresgid(kNobody, kNobody, kNobody) != 0 ||
        setresuid(kNobody, kNobody, kNobody) != 0)
      setup_failed("dropping to uid nobody");
    set_limit(RLIMIT_NPROC, 0, 0);
  }
  die_with_parent(c.zygote);  // a credential change cleared it
  // 9. no_new_privs (survives execve), the start-up filter, exec. The bootstrap sets
  //    PR_SET_DUMPABLE 0 again (execve resets it) and installs the strict filter.
  if (prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0) setup_failed("PR_SET_NO_NEW_PRIVS");
  if ((c.layers & kLayerSeccomp) && !install_startup_filter(self, error))
    setup_failed(error.c_str());
  char arg0[] = "python3", isolated[] = "-I", nosite[] = "-S", nobytecode[] = "-B", dash_c[] = "-c";
  char* argv[] = {arg0, isolated, nosite, nobytecode, dash_c, const_cast<char*>(kPythonBootstrap),
                  nullptr};
  // One entry: glibc's huge-page heap tunable (the bootstrap removes it before the plan runs).
  char* envp[] = {const_cast<char*>(kHugePageMallocTunable), nullptr};
  execve(kPythonInterpreter, argv, envp);
  setup_failed((std::string("execve ") + kPythonInterpreter + ": " + std::strerror(errno)).c_str());
}

}  // namespace nsp::sandbox
