#pragma once
// Synthetic clouds for the load/save benchmarks: a bridge-sized box of points with the columns the
// Foundation issue measures (float x, y, z, float intensity, uchar class), generated in parallel
// from a hash of the index so every run and machine gets the same bytes.

#include "core/cloud/PointCloud.h"

#include <cstddef>
#include <filesystem>

namespace trestle::bench
{

/// x, y, z in a 400 x 30 x 25 m box, float intensity, class 0..3; with `lasFields` a uint16
/// intensity, a double gps_time column and a georeferenced origin (LAS point format 1).
PointCloud makeBenchCloud(std::size_t points, bool lasFields = false);

/// Writes such a cloud to `file` (format from the extension) unless a complete one is there.
void ensureBenchFile(const std::filesystem::path& file, std::size_t points, bool lasFields);

} // namespace trestle::bench
