// hexcmap/cmap/huge_page_allocator.h -- the allocator of the map's containers:
// large blocks from 2 MiB-aligned regions the kernel is asked to back with
// transparent huge pages (no CGAL in this header).
#pragma once

#include <cstddef>
#include <new>

namespace hexcmap {
namespace detail {

/// Blocks of at least this many bytes come from the huge-page regions;
/// smaller ones from operator new.
inline constexpr std::size_t huge_page_block_threshold = std::size_t{64} << 10;

/// \pre bytes >= huge_page_block_threshold.  Thread-safe.
/// \throws std::bad_alloc when the system has no memory left.
void* allocate_from_huge_pages(std::size_t bytes);
/// \pre p came from allocate_from_huge_pages(bytes) and was not freed since.
void deallocate_to_huge_pages(void* p, std::size_t bytes) noexcept;

}  // namespace detail

/// A standard allocator whose large requests come from regions of 32 MiB
/// (or more, for a larger request), aligned to 2 MiB and advised with
/// madvise(MADV_HUGEPAGE), carved by a bump pointer; a region is returned to
/// the system when its last block is freed.  CGAL's Compact_container
/// allocates a map's darts and attributes in blocks of growing size, so a
/// large map lives mostly on huge pages: building one touches about 1.4 KB of
/// fresh memory per hex, and on a machine whose transparent huge pages are in
/// "madvise" mode the 4 KiB page faults cost more than creating the darts.
/// Where the kernel has no huge pages, the advice is ignored and the regions
/// are plain memory.  Blocks are aligned to alignof(std::max_align_t).
template <class T>
class Huge_page_allocator {
 public:
  using value_type = T;  ///< the type allocated
  Huge_page_allocator() noexcept = default;
  /// Rebinding copy: the allocators share one arena and hold no state.
  template <class U>
  Huge_page_allocator(const Huge_page_allocator<U>&) noexcept {}

  /// Room for `n` objects of T: from operator new below the huge-page block
  /// threshold, from a huge-page region above it.
  /// \throws std::bad_array_new_length when n * sizeof(T) overflows;
  ///         std::bad_alloc when the memory cannot be had.
  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    const std::size_t bytes = n * sizeof(T);
    if (bytes < detail::huge_page_block_threshold) return static_cast<T*>(::operator new(bytes));
    return static_cast<T*>(detail::allocate_from_huge_pages(bytes));
  }
  /// \pre `p` came from allocate(n) of some Huge_page_allocator, with this `n`.
  void deallocate(T* p, std::size_t n) noexcept {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < detail::huge_page_block_threshold)
      ::operator delete(p);
    else
      detail::deallocate_to_huge_pages(p, bytes);
  }
  /// Always true: any instance frees the blocks of any other.
  template <class U>
  bool operator==(const Huge_page_allocator<U>&) const noexcept {
    return true;  // one shared arena: any instance frees any block
  }
};

}  // namespace hexcmap
