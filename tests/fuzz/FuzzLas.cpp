// libFuzzer entry point for the LAS and LAZ reader (fuzz-las and fuzz-laz, which differ by their
// corpus): any input may be rejected, but only with
// trestle::Error (a clear message), never a crash, a hang or another exception.
#include "core/io/LasIO.h"
#include "core/util/Error.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  try
  {
    const trestle::PointCloud cloud = trestle::readLasBuffer(data, size, "fuzz.las");
    // Touch what was read so that a reader which claimed points it did not fill is caught by
    // the sanitizers (uninitialised or out-of-bounds memory).
    volatile float sink = 0;
    if (!cloud.empty())
      sink = cloud.xyz()[3 * cloud.size() - 1];
    for (const auto& column : cloud.columns())
      if (column.size() != cloud.size())
        __builtin_trap();
    (void)sink;
  }
  catch (const trestle::Error&)
  {
  }
  return 0;
}
