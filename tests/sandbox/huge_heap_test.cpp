// prepare_huge_page_heap: the worker's heap gets transparent huge pages, and nothing is touched
// until the plan allocates. Each check runs in a forked child (it changes malloc's settings).
#include <doctest/doctest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "sandbox/huge_heap.hpp"

namespace {

std::string thp_mode() {
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto open = text.find('['), close = text.find(']');
  return open == std::string::npos || close == std::string::npos ? "" : text.substr(open + 1, close - open - 1);
}

// A field of /proc/self/smaps_rollup, in kB (-1 when absent).
long rollup_kb(const std::string& field) {
  std::ifstream in("/proc/self/smaps_rollup");
  for (std::string line; std::getline(in, line);)
    if (line.rfind(field + ":", 0) == 0) return std::atol(line.c_str() + field.size() + 1);
  return -1;
}

// Runs `body` in a child; returns its exit status (0: every expectation held).
template <class F>
int in_child(F body) {
  const pid_t pid = fork();
  if (pid == 0) _exit(body());
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 100 + WTERMSIG(status);
}

}  // namespace

TEST_CASE("huge heap: a large allocation after prepare_huge_page_heap lands on huge pages") {
  const std::string mode = thp_mode();
  if (mode != "madvise" && mode != "always") {
    MESSAGE("skipped: transparent huge pages are '" << mode << "' on this host");
    return;
  }
  const int status = in_child([] {
    const long rss_before = rollup_kb("Rss");
    const std::size_t advised = nsp::sandbox::prepare_huge_page_heap(std::size_t{64} << 20);
    if (advised < (std::size_t{32} << 20)) return 1;  // 64 MiB asked: all but ~8 MiB advised
    // Nothing touched yet: RSS has not grown by the advised range.
    if (rollup_kb("Rss") - rss_before > 8 * 1024) return 2;
    const long huge_before = rollup_kb("AnonHugePages");
    // 30 MiB from the heap (not mmap): past the first 8 MiB of small pages, into the advised range.
    char* p = static_cast<char*>(std::malloc(std::size_t{30} << 20));
    if (!p) return 3;
    std::memset(p, 1, std::size_t{30} << 20);
    const long huge_after = rollup_kb("AnonHugePages");
    std::free(p);
    return huge_after - huge_before >= 8 * 1024 ? 0 : 4;  // at least 4 huge pages
  });
  CHECK(status == 0);
}

TEST_CASE("huge heap: too small a budget advises nothing and changes nothing") {
  const int status = in_child([] {
    if (nsp::sandbox::prepare_huge_page_heap(std::size_t{1} << 20) != 0) return 1;
    if (nsp::sandbox::prepare_huge_page_heap(std::size_t{9} << 20) != 0) return 4;  // < 8 + 4 MiB
    if (nsp::sandbox::prepare_huge_page_heap(0) != 0) return 2;
    void* p = std::malloc(1000);
    std::free(p);
    return p ? 0 : 3;
  });
  CHECK(status == 0);
}
