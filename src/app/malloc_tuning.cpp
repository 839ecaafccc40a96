#include "app/malloc_tuning.hpp"

#include <malloc.h>

namespace mm::app {

void tune_malloc() {
#ifdef M_MMAP_THRESHOLD
  mallopt(M_MMAP_THRESHOLD, 256 << 20);  // [bytes] blocks below this come from the heap, reusable
  mallopt(M_TRIM_THRESHOLD, 512 << 20);  // [bytes] free memory kept at the heap's top before trimming
  mallopt(M_TOP_PAD, 64 << 20);          // [bytes] extra asked of the kernel per heap growth
#endif
}

}  // namespace mm::app
