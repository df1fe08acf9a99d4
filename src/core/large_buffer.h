/*
 * large_buffer.h: an allocator for large buffers (a film, a texture level, per-pixel counts)
 * that asks for 2 MiB transparent huge pages where the kernel grants them on request
 * (/sys/kernel/mm/transparent_hugepage/enabled: madvise or always).
 *
 * Why: every fresh 4 KiB page costs a fault when first touched, microseconds each; a huge page
 * takes one fault for 2 MiB. Buffers under kLargeBufferBytes take the ordinary allocator;
 * larger ones are rounded up to whole huge pages (a film of 2.9 MB reserves 4 MiB).
 */
#pragma once
#include <cstddef>
#include <new>

namespace icr {

constexpr size_t kLargeBufferBytes = size_t(1) << 20;

void* allocate_large_buffer(size_t bytes);          // throws std::bad_alloc
void free_large_buffer(void* memory, size_t bytes);  // bytes: as allocated

template <class T>
struct LargeBufferAllocator {
  using value_type = T;
  LargeBufferAllocator() = default;
  template <class U>
  LargeBufferAllocator(const LargeBufferAllocator<U>&) {}
  T* allocate(size_t n) { return static_cast<T*>(allocate_large_buffer(n * sizeof(T))); }
  void deallocate(T* p, size_t n) { free_large_buffer(p, n * sizeof(T)); }
  template <class U>
  bool operator==(const LargeBufferAllocator<U>&) const { return true; }
  template <class U>
  bool operator!=(const LargeBufferAllocator<U>&) const { return false; }
};

}  // namespace icr
