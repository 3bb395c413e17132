#include "huge_heap.hpp"

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <climits>
#include <cstdint>
#include <cstdlib>

namespace nsp::sandbox {

std::size_t prepare_huge_page_heap(std::size_t bytes) {
  constexpr std::size_t kHuge = std::size_t{2} << 20;
  constexpr std::size_t kChunk = std::size_t{30} << 20;  // below the mmap threshold set below (32 MiB, its maximum)
  constexpr int kMaxChunks = 17;
  constexpr std::size_t kSmallFirst = std::size_t{8} << 20;
  bytes = std::min(bytes, kChunk * kMaxChunks) & ~(kHuge - 1);
  if (bytes < kSmallFirst + 2 * kHuge) return 0;
  // Keep the grown top of the heap when the blocks are freed (free() would trim it back), and
  // serve blocks up to 32 MiB from the heap rather than from mmaps of their own.
  mallopt(M_TRIM_THRESHOLD, static_cast<int>(std::min<std::size_t>(bytes * 2, INT_MAX)));
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  void* const before = sbrk(0);
  if (before == reinterpret_cast<void*>(-1)) return 0;
  const auto start = reinterpret_cast<std::uintptr_t>(before);
  void* blocks[kMaxChunks];
  int n = 0;
  for (std::size_t got = 0; got + kChunk <= bytes && n < kMaxChunks; got += kChunk) {
    void* p = std::malloc(kChunk - 4096);  // never written: no page is touched
    if (!p) break;
    blocks[n++] = p;
  }
  const auto end = reinterpret_cast<std::uintptr_t>(sbrk(0));
  for (int i = 0; i < n; ++i) std::free(blocks[i]);
  // The first kSmallFirst bytes keep 4 KiB pages: a huge page is zeroed whole on first touch
  // (~2 MiB), which made small plans slower (a forked child touching 100 KiB: +1.5 ms with
  // 8 MiB steps and no small-page head, +0.3 ms now); plans that need more than that get huge
  // pages for the rest.
  const std::uintptr_t from = (start + kSmallFirst + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t to = end & ~(kHuge - 1);
  if (to <= from) return 0;
  if (madvise(reinterpret_cast<void*>(from), to - from, MADV_HUGEPAGE) != 0) return 0;
  return to - from;
}

}  // namespace nsp::sandbox
