// Builds the worker's seccomp allow-list with libseccomp (see seccomp_policy.hpp).
#include "seccomp_policy.hpp"

#include <seccomp.h>
#include <sys/mman.h>
#include <sys/syscall.h>

#include <cerrno>
#include <cstdlib>
#include <memory>

namespace nsp::sandbox {
namespace {

struct FilterDeleter {
  void operator()(void* ctx) const { seccomp_release(static_cast<scmp_filter_ctx>(ctx)); }
};

}  // namespace

void AllowList::allow(int nr) {
  if (rc_ == 0) rc_ = seccomp_rule_add(ctx_, SCMP_ACT_ALLOW, nr, 0);
}

void AllowList::allow_if(int nr, scmp_arg_cmp cmp) {
  if (rc_ == 0) rc_ = seccomp_rule_add(ctx_, SCMP_ACT_ALLOW, nr, 1, cmp);
}

void AllowList::shared_plan_rules(int result_fd) {
  // Memory. No new executable memory once the plan is linked (or imported): prot must not
  // have PROT_EXEC.
  allow_if(SCMP_SYS(mmap), SCMP_A2(SCMP_CMP_MASKED_EQ, PROT_EXEC, 0));
  allow_if(SCMP_SYS(mprotect), SCMP_A2(SCMP_CMP_MASKED_EQ, PROT_EXEC, 0));
  for (int nr : {SCMP_SYS(munmap), SCMP_SYS(mremap), SCMP_SYS(brk), SCMP_SYS(madvise)}) allow(nr);
  // Output: only the result pipe and the captured stdout/stderr; input: only /dev/null on 0.
  for (int fd : {1, 2, result_fd}) {
    allow_if(SCMP_SYS(write), SCMP_A0(SCMP_CMP_EQ, static_cast<scmp_datum_t>(fd)));
    allow_if(SCMP_SYS(writev), SCMP_A0(SCMP_CMP_EQ, static_cast<scmp_datum_t>(fd)));
  }
  allow_if(SCMP_SYS(read), SCMP_A0(SCMP_CMP_EQ, 0));
  // Time, sleeping (the wall clock limit ends it), synchronisation, randomness.
  for (int nr : {SCMP_SYS(clock_gettime), SCMP_SYS(clock_getres), SCMP_SYS(gettimeofday),
                 SCMP_SYS(time), SCMP_SYS(nanosleep), SCMP_SYS(clock_nanosleep), SCMP_SYS(futex),
                 SCMP_SYS(sched_yield), SCMP_SYS(getrandom), SCMP_SYS(getrusage)})
    allow(nr);
}

bool install_plan_filter(pid_t self, int result_fd, std::string& error) {
  std::unique_ptr<void, FilterDeleter> holder(seccomp_init(SCMP_ACT_TRAP));
  auto* ctx = static_cast<scmp_filter_ctx>(holder.get());
  if (!ctx) return error = "seccomp_init failed", false;
  AllowList rules(ctx);
  rules.shared_plan_rules(result_fd);
  rules.allow_if(SCMP_SYS(pkey_mprotect), SCMP_A2(SCMP_CMP_MASKED_EQ, PROT_EXEC, 0));
  rules.allow(SCMP_SYS(sched_getaffinity));
  // Identity and signals to itself only (raise, abort, the fault handlers' re-raise).
  for (int nr : {SCMP_SYS(getpid), SCMP_SYS(gettid), SCMP_SYS(getppid), SCMP_SYS(rt_sigprocmask),
                 SCMP_SYS(rt_sigreturn), SCMP_SYS(sigaltstack), SCMP_SYS(restart_syscall),
                 SCMP_SYS(exit), SCMP_SYS(exit_group)})
    rules.allow(nr);
  // glibc's first pthread_create installs its internal SIGCANCEL (32) / SIGSETXID (33) handlers;
  // let it, so a threaded plan is reported at the real culprit, clone.
  rules.allow_if(SCMP_SYS(rt_sigaction), SCMP_A0(SCMP_CMP_EQ, 32));
  rules.allow_if(SCMP_SYS(rt_sigaction), SCMP_A0(SCMP_CMP_EQ, 33));
  rules.allow_if(SCMP_SYS(kill), SCMP_A0(SCMP_CMP_EQ, static_cast<scmp_datum_t>(self)));
  rules.allow_if(SCMP_SYS(tgkill), SCMP_A0(SCMP_CMP_EQ, static_cast<scmp_datum_t>(self)));
  // Reading its own limits is harmless; changing them is not (new_limit must be NULL).
  rules.allow_if(SCMP_SYS(prlimit64), SCMP_A2(SCMP_CMP_EQ, 0));
  // glibc tries clone3 first and falls back to clone when it is ENOSYS; clone itself traps,
  // so threads and processes are both reported as forbidden.
  int rc = rules.error();
  if (rc == 0) rc = seccomp_rule_add(ctx, SCMP_ACT_ERRNO(ENOSYS), SCMP_SYS(clone3), 0);
  if (rc != 0) return error = "seccomp_rule_add failed: " + std::to_string(rc), false;
  if ((rc = seccomp_load(ctx)) != 0) return error = "seccomp_load failed: " + std::to_string(rc), false;
  return true;
}

std::string syscall_name(int number, unsigned arch) {
  char* name = seccomp_syscall_resolve_num_arch(arch ? arch : SCMP_ARCH_NATIVE, number);
  if (!name) return "";
  std::string s(name);
  std::free(name);
  return s;
}

std::string syscall_reason(const std::string& n) {
  auto is = [&](std::initializer_list<const char*> names) {
    for (const char* c : names)
      if (n == c) return true;
    return false;
  };
  if (is({"open", "openat", "openat2", "creat", "stat", "lstat", "newfstatat", "statx", "access",
          "faccessat", "faccessat2", "readlink", "readlinkat", "getdents64", "unlink", "unlinkat",
          "mkdir", "rename", "fstat", "lseek", "pread64"}))
    return "plans may not open or inspect files";
  if (is({"socket", "connect", "bind", "listen", "accept", "accept4", "sendto", "recvfrom",
          "sendmsg", "recvmsg", "socketpair"}))
    return "plans may not use the network";
  if (is({"clone", "fork", "vfork", "execve", "execveat"}))
    return "plans may not start threads, processes or programs; compute in solve_problem directly";
  if (is({"kill", "tgkill", "tkill", "ptrace", "process_vm_readv", "process_vm_writev", "pidfd_open",
          "pidfd_send_signal"}))
    return "plans may not touch other processes";
  if (is({"rt_sigaction", "signal", "sigaction"}))
    return "plans may not install signal handlers";
  if (is({"close", "dup", "dup2", "dup3", "fcntl", "ioctl"}))
    return "plans may not manipulate file descriptors";
  if (is({"mmap", "mprotect", "pkey_mprotect"}))
    return "plans may not create executable memory";
  if (is({"write", "writev", "read"}))
    return "plans may only write to stdout and stderr";
  return "plans may only compute: return the Path from solve_problem";
}

}  // namespace nsp::sandbox
