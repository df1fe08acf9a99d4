/*
 * test_large_buffer.cpp: the large-buffer allocator (core/large_buffer.h). Buffers from
 * kLargeBufferBytes up start on a 2 MiB boundary (where a huge page can back them) and hold
 * what is written to them; smaller ones come from the ordinary allocator; a vector over it grows,
 * copies and shrinks as any vector does.
 */
#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>
#include <vector>

#include "core/large_buffer.h"

namespace icr {
namespace {

constexpr uintptr_t kHugePage = uintptr_t(2) << 20;

TEST(LargeBuffer, LargeBuffersStartOnAHugePageBoundary) {
  for (size_t bytes : {kLargeBufferBytes, size_t(3) << 20, size_t(5) << 20}) {
    void* p = allocate_large_buffer(bytes);
    EXPECT_EQ(reinterpret_cast<uintptr_t>(p) % kHugePage, 0u) << bytes << " bytes";
    auto* bytes_view = static_cast<unsigned char*>(p);
    bytes_view[0] = 1;
    bytes_view[bytes - 1] = 2;  // the whole size is usable
    EXPECT_EQ(bytes_view[0] + bytes_view[bytes - 1], 3);
    free_large_buffer(p, bytes);
  }
}

TEST(LargeBuffer, SmallBuffersComeFromTheOrdinaryAllocator) {
  // operator new gives 16-byte alignment; a 2 MiB boundary every time would mean huge pages.
  int on_boundary = 0;
  std::vector<void*> blocks;
  for (int i = 0; i < 64; ++i) {
    blocks.push_back(allocate_large_buffer(4096));
    on_boundary += reinterpret_cast<uintptr_t>(blocks.back()) % kHugePage == 0;
  }
  for (void* p : blocks) free_large_buffer(p, 4096);
  EXPECT_LT(on_boundary, 64);
}

TEST(LargeBuffer, VectorsOverItBehaveAsVectors) {
  std::vector<uint32_t, LargeBufferAllocator<uint32_t>> v;
  for (uint32_t i = 0; i < 1000000; ++i) v.push_back(i);  // grows through small and large buffers
  EXPECT_EQ(std::accumulate(v.begin(), v.end(), uint64_t(0)), uint64_t(999999) * 1000000 / 2);
  const auto copy = v;
  EXPECT_EQ(copy, v);
  v.resize(10);
  v.shrink_to_fit();
  EXPECT_EQ(v.size(), 10u);
  EXPECT_EQ(v[9], 9u);
}

}  // namespace
}  // namespace icr
