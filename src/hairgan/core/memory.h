// Process-wide memory allocator settings.
#pragma once

namespace hairgan {

// Makes glibc malloc keep freed heap memory in the process instead of returning it to the system
// after every large free: MALLOC_TOP_PAD_ and MALLOC_TRIM_THRESHOLD_ = 1 GiB (no-op elsewhere, and
// when the caller set either variable). libtorch allocates and frees buffers of tens of MB per
// operation; with glibc's defaults the heap is grown and trimmed again each time and the kernel
// zeroes and faults the pages in anew (a quarter of the training time went to page faults).
// Measured on `hairgan train` at the cpu preset (6 steps, batch 4, 2 busy cores): 29.5 s → 11.2 s,
// peak RSS 1.02 GB → 1.03 GB.
//
// The settings only take effect when they are in the environment when the process starts
// (mallopt() from main() was measured to change nothing here: libtorch's static initialisation has
// set up the heaps by then), so the first call re-executes the program (/proc/self/exe, same
// arguments) with the variables set; it returns normally in the re-executed process, or when the
// re-execution is impossible. Call first thing in main().
void TuneAllocatorForLargeBuffers(char** argv);

}  // namespace hairgan
