#include "io/memory.hpp"

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace cpgwalk {

AlignedRange calcAlignedRange(std::uintptr_t begin, std::uintptr_t end, std::uintptr_t align) {
  const std::uintptr_t first = (begin + align - 1) & ~(align - 1), last = end & ~(align - 1);
  return last > first ? AlignedRange{first, last} : AlignedRange{first, first};
}

namespace {

#if defined(__linux__)
void advise(void* p, std::size_t bytes, std::uintptr_t align, int advice) {
  const auto a = reinterpret_cast<std::uintptr_t>(p);
  const AlignedRange r = calcAlignedRange(a, a + bytes, align);
  if (r.last > r.first) ::madvise(reinterpret_cast<void*>(r.first), r.last - r.first, advice);
}
#endif

}  // namespace

void adviseHugePages(void* p, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  advise(p, bytes, std::uintptr_t(2) << 20, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

void populatePages(void* p, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
  static const std::uintptr_t page = std::uintptr_t(::sysconf(_SC_PAGESIZE));
  advise(p, bytes, page, MADV_POPULATE_WRITE);
#else
  (void)p;
  (void)bytes;
#endif
}

}  // namespace cpgwalk
