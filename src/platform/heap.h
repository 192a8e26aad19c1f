// Process-wide allocator settings, called once at the start of main.
#pragma once

namespace gd {

// Large blocks (a big model's file, indices and vertices, llvmpipe's bins) come from the heap and
// stay there once freed, so later ones reuse pages already touched instead of new ones from the
// kernel: every fresh page is a page fault. Measured on a 1M-triangle one-shot (llvmpipe, 2-core
// VM): 37% fewer page faults, 20% less CPU, the same peak. No-op outside glibc.
void keep_freed_memory();
// Back to the allocator's own rule (free memory at the top of the heap goes back to the kernel,
// large blocks are mapped and unmapped), and what is free now given back: for the viewer once
// its model is uploaded. Over a lecture, a heap kept at its high-water mark reads as growth.
void return_freed_memory();

}  // namespace gd
