/*
 * large_buffer.cpp: see large_buffer.h.
 */
#include "core/large_buffer.h"

#include <cstdlib>

#include <sys/mman.h>

namespace icr {
namespace {

constexpr size_t kHugePage = size_t(2) << 20;

size_t whole_huge_pages(size_t bytes) { return (bytes + kHugePage - 1) / kHugePage * kHugePage; }

}  // namespace

void* allocate_large_buffer(size_t bytes) {
  if (bytes < kLargeBufferBytes) return ::operator new(bytes);
  const size_t size = whole_huge_pages(bytes);
  void* memory = std::aligned_alloc(kHugePage, size);
  if (!memory) throw std::bad_alloc();
#if defined(MADV_HUGEPAGE)
  madvise(memory, size, MADV_HUGEPAGE);  // advice only: where refused, ordinary pages serve
#endif
  return memory;
}

void free_large_buffer(void* memory, size_t bytes) {
  if (bytes < kLargeBufferBytes) ::operator delete(memory);
  else std::free(memory);
}

}  // namespace icr
