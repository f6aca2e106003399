#include "server/process_memory.h"

#include <unistd.h>

#include <fstream>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace fsdyn::server {

ProcessMemory process_memory() {
  ProcessMemory m;
  // statm: size resident shared text lib data dt, in pages.
  std::ifstream statm("/proc/self/statm");
  int64_t size_pages = 0, resident_pages = 0;
  if (statm >> size_pages >> resident_pages) m.resident_bytes = resident_pages * sysconf(_SC_PAGESIZE);
#if defined(__GLIBC__)
  const struct mallinfo2 info = mallinfo2();
  m.heap_in_use_bytes = static_cast<int64_t>(info.uordblks + info.hblkhd);
  m.heap_free_bytes = static_cast<int64_t>(info.fordblks);
#endif
  return m;
}

}  // namespace fsdyn::server
