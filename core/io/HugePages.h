#pragma once
// Asks the kernel to back a large, freshly allocated buffer with transparent huge pages before it
// is first written. Readers fill hundreds of MB of new columns; with 4 KB pages the page faults
// cost more than the parsing (measured: ~90 k faults, about half the load time of a 20 M-point
// PLY in this VM). A hint only: where THP is off or the range is small nothing changes.

#include <cstddef>
#include <cstdint>
#include <sys/mman.h>

namespace trestle
{

inline void adviseHugePages(void* data, std::size_t bytes) noexcept
{
#ifdef MADV_HUGEPAGE
  constexpr std::uintptr_t kHuge = std::uintptr_t{ 2 } << 20;
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHuge - 1);
  if (data && end > begin)
    ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

} // namespace trestle
