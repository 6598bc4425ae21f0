// Big buffers on transparent huge pages. A slave's first copy of a field, a message of rows and
// its receive buffer are fresh memory, and on this project's 2-core VM a fresh 4 KB page costs
// about 8 us to fault in: a 32 MB vector took 68 to 75 ms to resize, 4 to 9 ms on 2 MB pages,
// and such faults were most of k-means' first iteration on the cluster (250 ms against 23 ms
// sequentially; 100 to 185 ms with this). Linux
// gives huge pages to memory advised MADV_HUGEPAGE when transparent huge pages are in
// `madvise` mode (Debian's default) or `always`; elsewhere the advice is ignored, and so is a
// failed madvise: it only changes how fast the memory is first touched.
#pragma once

#include <cstddef>
#include <cstdint>
#include <iterator>
#include <type_traits>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace mssp {

// Below this a buffer is a few small pages: not worth a madvise (and a memory mapping split).
constexpr std::size_t kHugePagesFrom = std::size_t{4} << 20;

// Advises the 2 MB pages wholly inside [data, data + bytes).
inline void advise_huge_pages(const void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;
  const auto first = (reinterpret_cast<std::uintptr_t>(data) + kHugePage - 1) & ~(kHugePage - 1);
  const auto last = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHugePage - 1);
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

// Gives `v` room for `capacity` elements in storage advised before it is first touched, when
// that is new storage of kHugePagesFrom or more (std::vector<bool> has no storage to advise).
template <class T>
void reserve_on_huge_pages(std::vector<T>& v, std::size_t capacity) {
  if constexpr (!std::is_same_v<T, bool>) {
    if (capacity <= v.capacity() || capacity * sizeof(T) < kHugePagesFrom) return;
    std::vector<T> grown;
    grown.reserve(capacity);
    advise_huge_pages(grown.data(), capacity * sizeof(T));
    grown.insert(grown.end(), std::make_move_iterator(v.begin()), std::make_move_iterator(v.end()));
    v.swap(grown);
  }
}

template <class T>
void resize_on_huge_pages(std::vector<T>& v, std::size_t size) {
  reserve_on_huge_pages(v, size);
  v.resize(size);
}

}  // namespace mssp
