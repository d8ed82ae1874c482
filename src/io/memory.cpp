#include "io/memory.hpp"

#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace cpgwalk {

namespace {

constexpr std::size_t kSmall = 1 << 20;  // below this the faults cost less than the calls [B]

std::uintptr_t alignUp(std::uintptr_t x, std::uintptr_t a) {
  return (x + a - 1) & ~(a - 1);
}
std::uintptr_t alignDown(std::uintptr_t x, std::uintptr_t a) {
  return x & ~(a - 1);
}

}  // namespace

void prepareLargeBuffer(void* p, std::size_t bytes) {
  if (bytes < kSmall) return;
#if defined(__linux__)
  const std::uintptr_t a = reinterpret_cast<std::uintptr_t>(p), b = a + bytes;
#if defined(MADV_HUGEPAGE)
  // the whole 2 MB pages inside the buffer
  constexpr std::uintptr_t kHuge = std::uintptr_t(2) << 20;
  if (alignDown(b, kHuge) > alignUp(a, kHuge))
    ::madvise(reinterpret_cast<void*>(alignUp(a, kHuge)), alignDown(b, kHuge) - alignUp(a, kHuge),
              MADV_HUGEPAGE);
#endif
#if defined(MADV_POPULATE_WRITE)
  // all the whole 4 kB pages, mapped now (untouched pages read as zero either way)
  constexpr std::uintptr_t kPage = 4096;
  if (alignDown(b, kPage) > alignUp(a, kPage))
    ::madvise(reinterpret_cast<void*>(alignUp(a, kPage)), alignDown(b, kPage) - alignUp(a, kPage),
              MADV_POPULATE_WRITE);
#endif
#else
  (void)p;
#endif
}

}  // namespace cpgwalk
