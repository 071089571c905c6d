#include "core/freed_memory_reuse.h"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace plenoscene {

void keepFreedMemoryForReuse() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // blocks below this come from the heap (mallopt(3))
  mallopt(M_TRIM_THRESHOLD, 1 << 30);   // the heap's top is returned only beyond 1 GiB free
#endif
}

}  // namespace plenoscene
