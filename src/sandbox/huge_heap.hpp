// Transparent huge pages for a worker's heap.
#pragma once
#include <cstddef>

namespace nsp::sandbox {

// Grows the worker's malloc heap once by about `bytes` and advises transparent huge pages
// (MADV_HUGEPAGE; this host's THP mode is "madvise") for all of it but the first 8 MiB, which
// keep small pages so that small plans do not pay for zeroing whole 2 MiB pages.
// Why: a plan that builds a large house touches tens of MiB of fresh heap, and with 4 KiB pages
// each first touch is a page fault (~5 us in this VM). Nothing is touched here: RSS grows only
// as the plan allocates, and the range is the plan's own heap (it counts against RLIMIT_DATA
// like any heap). Returns the bytes advised, 0 when the heap could not be grown contiguously or
// madvise refused (the run simply goes on with small pages).
std::size_t prepare_huge_page_heap(std::size_t bytes);

// The environment entry that asks glibc's malloc for the same in an exec'd interpreter
// (glibc >= 2.35 tunable; ignored by older ones).
inline constexpr const char* kHugePageMallocTunable = "GLIBC_TUNABLES=glibc.malloc.hugetlb=1";

}  // namespace nsp::sandbox
