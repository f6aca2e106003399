// Keep large freed heap blocks mapped so that the next request reuses them (glibc malloc only).
//
// Why: on this project's machines (VMs) a page fault costs about 45 us, so touching a freshly mapped 16 MiB
// buffer costs ~180 ms while the copy itself takes 0.5 ms (measured: docs/storage.md, "Large reads"). By
// default glibc serves blocks above 128 KiB with mmap and returns them with munmap when freed, so every
// ReadTimeHistory answer, its serialised form and the client's parsed copy would fault in fresh pages. Raising
// the mmap threshold to its maximum (32 MiB on 64-bit) and the trim threshold keeps those blocks in the heap
// after free: a server that answers big reads repeatedly pays the faults once. The cost is resident memory
// that stays at its high-water mark (at most `keep_bytes` of free heap per arena).
//
// Arenas: glibc gives threads up to 8 arenas per core, and each keeps its own free heap. Under the 50-client
// load test (issue 8) the free heap kept over gRPC's many threads grew with the number of arenas touched, so
// the arena count is bounded to the core count (at least 2): the freed blocks are shared and reused sooner.
#pragma once

#include <algorithm>
#include <cstddef>
#include <thread>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace fsdyn {

// Call once at process start, before threads allocate. Returns false where the allocator does not support it.
inline bool keep_large_allocations_mapped(std::size_t keep_bytes = std::size_t{512} << 20) {
#if defined(__GLIBC__)
  constexpr int kMaxMmapThreshold = 32 << 20;  // glibc's HEAP_MAX_SIZE / 2: larger values are refused
  const bool threshold = mallopt(M_MMAP_THRESHOLD, kMaxMmapThreshold) == 1;
  const bool trim = mallopt(M_TRIM_THRESHOLD, static_cast<int>(keep_bytes)) == 1;
  const int arenas = std::max(2, static_cast<int>(std::thread::hardware_concurrency()));
  const bool arena_max = mallopt(M_ARENA_MAX, arenas) == 1;
  return threshold && trim && arena_max;
#else
  (void)keep_bytes;
  return false;
#endif
}

}  // namespace fsdyn
