// keep_freed_memory: the process keeps the memory it frees, for the next step to reuse.
//
// Each step of a Session allocates and frees the same large buffers (surfaces, fragment
// lists, frames, messages). glibc's malloc gives blocks above its mmap threshold their own
// mappings and returns freed heap tops to the system, so the next step faults every page in
// again, zeroed by the kernel: on this 2-core virtual machine about 15 ms of a 108 ms step
// of the demo's figure (bench/insitu). This sets the threshold to its largest and never
// trims the heap. It changes malloc for the whole process, the solver's allocations too
// (its freed memory is not returned to the system either), so a Session only does it when
// asked (SessionOptions::keep_memory).
#pragma once

namespace strata {

/// Returns whether the allocator took the settings (false where malloc is not glibc's).
bool keep_freed_memory();

}  // namespace strata
