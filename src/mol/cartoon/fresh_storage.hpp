#pragma once
// Storage for the cartoon's large output arrays. On the project's virtual machines faulting in
// fresh memory page by page costs about 7 ms per MB, more than building the geometry (1AON's
// cartoon is ~34 MB); asking the kernel for transparent huge pages on the new block before it is
// first touched makes that a few faults. Advisory only: elsewhere it changes nothing.
#include <cstddef>
#include <vector>

namespace tessera::mol::cartoon_detail {

/// madvise(MADV_HUGEPAGE) on the 2 MB pages inside [data, data + bytes) (Linux; no-op elsewhere).
void advise_huge_pages(void* data, std::size_t bytes);

/// Resize `v` to n elements whose values the caller overwrites: a block too small is dropped (not
/// copied) and a new one reserved and advised before resize touches it.
template <class T>
void resize_for_overwrite(std::vector<T>& v, std::size_t n) {
  if (v.capacity() < n) {
    v = std::vector<T>();
    v.reserve(n);
    advise_huge_pages(v.data(), n * sizeof(T));
  }
  v.resize(n);
}

}  // namespace tessera::mol::cartoon_detail
