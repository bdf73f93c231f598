// Thread count and a simple parallel loop.
//
// The count is process-wide; the CLI sets it from --threads (default: all cores). The torch layers
// also pass it to at::set_num_threads (libtorch's default on the 2-core machines is 1).
#pragma once

#include <cstdint>
#include <functional>

namespace hairgan {

// Number of hardware threads (≥ 1).
int HardwareThreads();
// Sets the worker count used by ParallelFor (n ≤ 0: all cores).
void SetThreadCount(int n);
int ThreadCount();

// Calls body(i) for i in [begin, end) on ThreadCount() threads, in contiguous chunks. The first
// exception thrown by any body is rethrown after all threads have stopped.
void ParallelFor(int64_t begin, int64_t end, const std::function<void(int64_t)>& body);

}  // namespace hairgan
