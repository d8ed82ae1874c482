#pragma once
// Large buffers filled from start to end (a walk's samples and log rows, tens of MB; the log's
// text blocks): their pages are prepared in bulk, not one page fault at a time. On Linux the
// kernel is asked to back a reserved buffer with transparent huge pages (this commits no
// memory), and the part about to be written is mapped in one call (on this machine a 4 kB page
// fault costs about 7 us, and a 60 s walk touches about 26 MB: some 6000 faults, 4 % of the
// run). Advice only: no effect on any value, and a no-op where the kernel lacks it or refuses.

#include <cstddef>
#include <cstdint>

namespace cpgwalk {

// the part of [begin, end) made of whole aligned blocks of `align` bytes (a power of two):
// [first, last), empty (first == last) if there is none
struct AlignedRange {
  std::uintptr_t first, last;
};
AlignedRange calcAlignedRange(std::uintptr_t begin, std::uintptr_t end, std::uintptr_t align);

// asks for huge pages for the whole 2 MB pages inside [p, p + bytes)
void adviseHugePages(void* p, std::size_t bytes);
// maps the whole pages inside [p, p + bytes) now, memory this process owns and is about to
// write (untouched pages read as zero either way)
void populatePages(void* p, std::size_t bytes);

// the same for the reserved storage of a vector or string: all of it, or elements [from, to)
// (clipped to its capacity)
template <class V>
void adviseHugePages(V& v) {
  adviseHugePages(v.data(), v.capacity() * sizeof(typename V::value_type));
}
template <class V>
void populateElements(V& v, std::size_t from, std::size_t to) {
  if (to > v.capacity()) to = v.capacity();
  if (from < to) populatePages(v.data() + from, (to - from) * sizeof(typename V::value_type));
}

}  // namespace cpgwalk
