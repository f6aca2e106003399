// Where the server's memory is: resident set, heap in use and heap kept free by
// the allocator, for /metrics (issue 8, "resident memory stable"). The split
// tells a leak (heap in use keeps growing) from memory the allocator keeps
// mapped for reuse (heap free; solvers/common/heap_reuse.h) and from SQLite's
// page caches (storage::sqlite_memory_bytes, part of heap in use).
#pragma once

#include <cstdint>

namespace fsdyn::server {

struct ProcessMemory {
  int64_t resident_bytes = -1;     // /proc/self/statm; -1 where unavailable
  int64_t heap_in_use_bytes = -1;  // glibc mallinfo2: uordblks + hblkhd (all arenas and mmapped blocks)
  int64_t heap_free_bytes = -1;    // glibc mallinfo2: fordblks (free, still mapped)
};

ProcessMemory process_memory();

}  // namespace fsdyn::server
