#include "hexcmap/cmap/huge_page_allocator.h"

#include <sys/mman.h>

#include <cstdint>
#include <map>
#include <mutex>

namespace hexcmap::detail {
namespace {

constexpr std::size_t huge_page = std::size_t{2} << 20;
constexpr std::size_t region_bytes = std::size_t{32} << 20;
constexpr std::size_t block_alignment = alignof(std::max_align_t);

std::size_t round_up(std::size_t n, std::size_t to) { return (n + to - 1) / to * to; }

struct Region {
  std::size_t size = 0;   // bytes mapped, from the region's start (a multiple of huge_page)
  std::size_t used = 0;   // bump pointer
  std::size_t live = 0;   // blocks not yet freed
};

class Arena {
 public:
  void* allocate(std::size_t bytes) {
    bytes = round_up(bytes, block_alignment);
    const std::lock_guard<std::mutex> lock(mutex_);
    if (current_ == nullptr || regions_[current_].size - regions_[current_].used < bytes) current_ = map_region(bytes);
    Region& r = regions_[current_];
    void* p = current_ + r.used;
    r.used += bytes;
    ++r.live;
    return p;
  }

  void deallocate(void* p) noexcept {
    const std::lock_guard<std::mutex> lock(mutex_);
    auto it = regions_.upper_bound(static_cast<char*>(p));
    --it;  // the region starting at or before p (p came from one)
    if (--it->second.live > 0) return;
    if (it->first == current_) {
      it->second.used = 0;  // reuse the region for the next blocks
      return;
    }
    ::munmap(it->first, it->second.size);
    regions_.erase(it);
  }

 private:
  // A new region of at least `bytes`, aligned to huge_page: mapped with one
  // huge page to spare, the unaligned head and tail unmapped again.
  char* map_region(std::size_t bytes) {
    const std::size_t size = round_up(bytes > region_bytes ? bytes : region_bytes, huge_page);
    void* raw = ::mmap(nullptr, size + huge_page, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (raw == MAP_FAILED) throw std::bad_alloc();
    char* start = static_cast<char*>(raw);
    char* aligned = reinterpret_cast<char*>(round_up(reinterpret_cast<std::uintptr_t>(start), huge_page));
    if (aligned > start) ::munmap(start, static_cast<std::size_t>(aligned - start));
    const std::size_t tail = static_cast<std::size_t>(start + size + huge_page - (aligned + size));
    if (tail > 0) ::munmap(aligned + size, tail);
    ::madvise(aligned, size, MADV_HUGEPAGE);  // advice only: ignored where THP is off
    regions_[aligned] = Region{size, 0, 0};
    return aligned;
  }

  std::mutex mutex_;
  std::map<char*, Region> regions_;
  char* current_ = nullptr;
};

Arena& arena() {
  static Arena* a = new Arena;  // never destroyed: blocks may be freed during static destruction
  return *a;
}

}  // namespace

void* allocate_from_huge_pages(std::size_t bytes) { return arena().allocate(bytes); }

void deallocate_to_huge_pages(void* p, std::size_t) noexcept { arena().deallocate(p); }

}  // namespace hexcmap::detail
