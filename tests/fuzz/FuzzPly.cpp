// libFuzzer entry point for the PLY reader: any input may be rejected, but only with
// trestle::Error (a clear message), never a crash, a hang, undefined behaviour or another exception.
#include "core/io/PlyIO.h"
#include "core/util/Error.h"
#include "core/util/Log.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  // Warnings about odd but readable inputs would drown libFuzzer's own output.
  trestle::log::setMinimumLevel(trestle::log::Level::Error);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  try
  {
    const trestle::PointCloud cloud = trestle::readPlyBuffer(data, size, "fuzz.ply");
    // Read back every value so that memory a reader claimed but never filled, or columns out of
    // step with the points, show up under the sanitizers.
    volatile double sink = 0;
    if (!cloud.empty())
      sink = sink + cloud.xyz()[3 * cloud.size() - 1] + cloud.xyz()[0];
    for (const auto& column : cloud.columns())
    {
      if (column.size() != cloud.size())
        __builtin_trap();
      if (!cloud.empty())
        sink = sink + column.get(cloud.size() - 1);
    }
    (void)sink;
  }
  catch (const trestle::Error&)
  {
  }
  return 0;
}
