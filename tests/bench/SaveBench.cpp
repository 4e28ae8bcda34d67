// trestle-bench save: median time to write the load benchmark's cloud as binary PLY through
// writeCloud (temporary file + rename) against one fwrite of the same number of bytes.
#include "BenchClouds.h"
#include "BenchCommand.h"
#include "BenchUtil.h"

#include "core/io/CloudIO.h"
#include "core/util/Array.h"

#include <cstdio>
#include <cstring>

namespace trestle::bench
{
namespace
{
class SaveBench final : public BenchCommand
{
public:
  int run(const BenchContext& context) override
  {
    const std::size_t points = context.quick ? 1'000'000 : 20'000'000;
    const PointCloud cloud = makeBenchCloud(points, false);
    const auto out = context.workdir / "save-out.ply";
    const auto raw = context.workdir / "save-fwrite.bin";
    writeCloud(cloud, out); // first write outside the timing: allocates the file's pages once
    const std::size_t bytes = std::filesystem::file_size(out);

    const double ours = medianSeconds(context.repeats, [&] { writeCloud(cloud, out); });

    Array<char> buffer(bytes);
    std::memset(buffer.data(), 0x5a, bytes);
    bool ok = true;
    auto fwriteOnce = [&] {
      std::FILE* f = std::fopen(raw.c_str(), "wb");
      ok = ok && f && std::fwrite(buffer.data(), 1, bytes, f) == bytes;
      if (f)
        ok = std::fclose(f) == 0 && ok;
    };
    fwriteOnce();
    const double plain = medianSeconds(context.repeats, fwriteOnce);
    std::error_code ec;
    std::filesystem::remove(out, ec);
    std::filesystem::remove(raw, ec);
    if (!ok)
    {
      std::fprintf(stderr, "save: the fwrite baseline failed\n");
      return 1;
    }
    report("save.ply.points", static_cast<double>(points), "points");
    report("save.ply.bytes", static_cast<double>(bytes) / 1e6, "MB");
    report("save.ply.trestle", ours, "s");
    report("save.ply.fwrite", plain, "s");
    report("save.ply.ratio_to_fwrite", ours / plain, "x");
    return 0;
  }
};
} // namespace

TRESTLE_REGISTER_BENCH(SaveBench, "save", 20,
  "binary PLY save time against one fwrite of the same bytes");

} // namespace trestle::bench
