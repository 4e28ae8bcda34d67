// trestle-cli info FILE: what a point cloud file holds.

#include "CliCommand.h"
#include "TerminalProgress.h"

#include "core/cloud/ClassSchema.h"
#include "core/io/CloudIO.h"
#include "core/partition/PartitionFile.h"
#include "core/util/Error.h"

#include <array>
#include <cinttypes>
#include <cmath>
#include <cstdio>

namespace trestle::cli
{
int printPartitionInfo(const std::string& file, bool quiet, const ClassSchema& schema); // PartitionCommand.cpp

namespace
{

void printHistogram(const char* title, const FieldOrigin& origin, const std::uint8_t* values,
  std::size_t n, const ClassSchema& schema)
{
  std::array<std::uint64_t, 256> counts{};
  for (std::size_t i = 0; i < n; ++i)
    ++counts[values[i]];
  std::printf("%s (field '%s', %s):\n", title, origin.name.c_str(),
    std::string(scalarTypeName(origin.type)).c_str());
  for (int id = 0; id < 256; ++id)
  {
    if (!counts[id] && !schema.find(static_cast<std::uint8_t>(id)))
      continue;
    std::printf("  %3d  %-28s %12" PRIu64 "  %6.2f %%\n", id,
      schema.label(static_cast<std::uint8_t>(id)).c_str(), counts[id],
      n ? 100.0 * static_cast<double>(counts[id]) / static_cast<double>(n) : 0.0);
  }
}

class InfoCommand final : public CliCommand
{
public:
  void setup(CLI::App& app) override
  {
    app.add_option("FILE", file_, "Point cloud file (PLY, LAS, LAZ, PCD, XYZ/TXT/CSV)")->required();
    app.add_option("--schema", schemaFile_, "Class schema JSON (default: bridge-4class)");
    app.add_option("--format", format_, "Read as this format instead of detecting it (ply, las, pcd, xyz)");
    app.add_flag("--quiet,-q", quiet_, "No progress output");
  }

  int run() override
  {
    const ClassSchema schema =
      schemaFile_.empty() ? ClassSchema::bridge4() : ClassSchema::fromFile(schemaFile_);
    if (isPartitionFile(file_))
      return printPartitionInfo(file_, quiet_, schema);
    ReadOptions options;
    if (!format_.empty())
    {
      options.format = parseFormatName(format_);
      if (!options.format)
        throw Error("unknown format '" + format_ + "' (use ply, las, pcd or xyz)");
    }
    const CloudFormat format = options.format ? *options.format : detectFormat(file_);
    PointCloud cloud;
    {
      TerminalProgress progress(quiet_);
      cloud = readCloud(file_, options, &progress);
    }
    const Bounds b = cloud.bounds();
    std::printf("file:    %s\n", file_.c_str());
    std::printf("format:  %s", formatName(format).c_str());
    for (const auto& [key, value] : cloud.metadata())
      if (key == "ply.format" || key == "las.version" || key == "las.point_format" ||
        key == "pcd.encoding")
        std::printf("  %s=%s", key.c_str(), value.c_str());
    std::printf("\npoints:  %zu\n", cloud.size());
    std::printf("origin:  %.3f %.3f %.3f\n", cloud.origin()[0], cloud.origin()[1], cloud.origin()[2]);
    if (!b.empty)
    {
      std::printf("bounds:  x %.3f .. %.3f   y %.3f .. %.3f   z %.3f .. %.3f\n", b.min[0], b.max[0],
        b.min[1], b.max[1], b.min[2], b.max[2]);
      std::printf("size:    %.3f x %.3f x %.3f\n", b.max[0] - b.min[0], b.max[1] - b.min[1],
        b.max[2] - b.min[2]);
    }
    std::printf("fields:\n");
    std::printf("  %-24s %-7s %16s %16s\n", "name", "type", "min", "max");
    for (const auto& c : cloud.columns())
    {
      auto [lo, hi] = c.range();
      std::printf("  %-24s %-7s %16.6g %16.6g\n", c.name().c_str(),
        std::string(scalarTypeName(c.type())).c_str(), lo, hi);
    }
    if (cloud.hasLabels())
      printHistogram("classes", cloud.labelOrigin(), cloud.labels(), cloud.size(), schema);
    else
      std::printf("classes: none (no class/label/classification field)\n");
    if (cloud.hasPrediction())
      printHistogram("prediction", cloud.predictionOrigin(), cloud.prediction(), cloud.size(), schema);
    return 0;
  }

private:
  std::string file_;
  std::string schemaFile_;
  std::string format_;
  bool quiet_ = false;
};

} // namespace

TRESTLE_REGISTER_COMMAND(InfoCommand, "info");

} // namespace trestle::cli
