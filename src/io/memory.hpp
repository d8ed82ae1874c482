#pragma once
// Large buffers filled once from start to end (a walk's samples and log rows, tens of MB; the
// log's text blocks): their pages are prepared in one go, not one page fault at a time. On Linux
// the kernel is asked to back the buffer with transparent huge pages and to map all its pages
// now (on this machine a 4 kB page fault costs about 7 us and a 60 s walk touches about 26 MB:
// some 6000 faults, 4 % of the run). Advice only: no effect on any value, and a no-op where the
// kernel has no such advice or refuses it.

#include <cstddef>

namespace cpgwalk {

// prepares the pages of [p, p + bytes), memory this process owns and is about to write
void prepareLargeBuffer(void* p, std::size_t bytes);

// the same for the reserved storage of a vector or string (call right after reserve)
template <class V>
void prepareLargeBuffer(V& v) {
  prepareLargeBuffer(v.data(), v.capacity() * sizeof(typename V::value_type));
}

}  // namespace cpgwalk
