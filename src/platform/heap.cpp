#include "platform/heap.h"

#include <cstdlib>  // defines __GLIBC__ where the C library is glibc

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace gd {

void keep_freed_memory() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 256 << 20);  // blocks up to 256 MiB from the heap, not mmap
  mallopt(M_TRIM_THRESHOLD, 512 << 20);  // and give back only more than 512 MiB free at the top
#endif
}

}  // namespace gd
