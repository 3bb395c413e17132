// The seccomp-bpf allow-list a worker runs plan code under: what computing C++ needs and no
// more. Everything else traps (SIGSYS) so the worker can name the call; clone3 fails with ENOSYS.
#pragma once
#include <seccomp.h>

#include <string>
#include <sys/types.h>

namespace nsp::sandbox {

// Loads the filter into the calling (single-threaded) process; needs PR_SET_NO_NEW_PRIVS first.
// `self` is the worker's pid, the only process kill/tgkill may target. The result fd and
// stdout/stderr (1, 2) are the only fds it may write to; fd 0 the only one it may read.
bool install_plan_filter(pid_t self, int result_fd, std::string& error);

// Allow rules added to a libseccomp filter; the first error is kept (later rules are then
// skipped), so a run of rules reads as a list.
class AllowList {
 public:
  explicit AllowList(scmp_filter_ctx ctx) : ctx_(ctx) {}
  void allow(int nr);
  void allow_if(int nr, scmp_arg_cmp cmp);
  // The rules the C++ and the Python plan filters share: memory without PROT_EXEC, writes to
  // 1, 2 and result_fd only, reads from 0 only, clocks, sleeping, futex, randomness, rusage.
  void shared_plan_rules(int result_fd);
  int error() const { return rc_; }  // libseccomp's first error; 0: every rule added

 private:
  scmp_filter_ctx ctx_;
  int rc_ = 0;
};

// Syscall name for a number on the native arch ("" when unknown). Parent side only.
std::string syscall_name(int number, unsigned arch);

// One sentence on why plans may not make this call, for the model.
std::string syscall_reason(const std::string& name);

}  // namespace nsp::sandbox
