#include "hairgan/core/memory.h"

#include <cstdlib>

#if defined(__GLIBC__) && defined(__linux__)
#include <unistd.h>
#endif

namespace hairgan {

void TuneAllocatorForLargeBuffers(char** argv) {
#if defined(__GLIBC__) && defined(__linux__)
  if (std::getenv("MALLOC_TOP_PAD_") || std::getenv("MALLOC_TRIM_THRESHOLD_")) return;
  setenv("MALLOC_TOP_PAD_", "1073741824", 1);
  setenv("MALLOC_TRIM_THRESHOLD_", "1073741824", 1);
  execv("/proc/self/exe", argv);
  // Only reached when exec failed: go on with the default allocator settings.
#else
  (void)argv;
#endif
}

}  // namespace hairgan
