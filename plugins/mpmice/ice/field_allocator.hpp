#pragma once
// The allocator of the solver's per-cell arrays (Field, ice_storage.hpp): large arrays start at
// staggered offsets within a page.
//
// Why: glibc serves each allocation above its mmap threshold (128 KiB at first) with its own
// mapping, so every such array starts at the same offset in a page (16 bytes past a page
// boundary). A kernel that reads and writes ~25 arrays per material at the same cell index then
// puts all of those lines into the same L1 set (8 ways), and loads alias stores 4 KiB apart: in
// 3D with 32^3 patches (373 KB arrays) the 64^3 explosion step ran 1.2-1.5 times slower than with
// the same arrays on the heap (measured with MALLOC_MMAP_THRESHOLD_). Each large array is shifted
// by a different multiple of 64 bytes (a cache line) instead. Only addresses change: the results
// are bitwise the same.
#include <atomic>
#include <cstddef>
#include <new>

namespace bcf::mpmice {

namespace field_allocator_detail {
// Arrays at least this large are staggered (smaller ones come from the heap, already staggered).
inline constexpr std::size_t stagger_from_bytes = 64 * 1024;
inline constexpr std::size_t line = 64;
inline constexpr std::size_t lines_per_page = 4096 / line;
// Counts the large allocations, so that consecutive arrays get different offsets.
inline std::atomic<std::size_t> large_allocations{0};
}  // namespace field_allocator_detail

template <class T>
struct FieldAllocator {
  using value_type = T;
  FieldAllocator() noexcept = default;
  template <class U>
  FieldAllocator(const FieldAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    using namespace field_allocator_detail;
    const std::size_t bytes = n * sizeof(T);
    // The offset holds the pointer to free in the 16 bytes before the array (alignment 16 kept).
    std::size_t offset = 16;
    if (bytes >= stagger_from_bytes) offset = line * (1 + large_allocations.fetch_add(1, std::memory_order_relaxed) % (lines_per_page - 1));
    char* raw = static_cast<char*>(::operator new(bytes + offset));
    char* data = raw + offset;
    reinterpret_cast<void**>(data)[-1] = raw;
    return reinterpret_cast<T*>(data);
  }
  void deallocate(T* p, std::size_t) noexcept { ::operator delete(reinterpret_cast<void**>(p)[-1]); }

  template <class U>
  bool operator==(const FieldAllocator<U>&) const noexcept {
    return true;
  }
};

}  // namespace bcf::mpmice
