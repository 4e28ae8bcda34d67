#pragma once
// A quick look at a labelled cloud for the dataset's contact sheet: an oblique orthographic view,
// each point a class-coloured splat behind a depth test, written as PNG. Not the viewer (that is
// VTK's, in the window): a few lines of software splatting so that the command line can show a
// person what it generated without a display.

#include "core/cloud/ClassSchema.h"
#include "core/cloud/PointCloud.h"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace trestle::cli
{

struct RgbImage
{
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb; ///< width * height * 3, rows top to bottom
};

/// The cloud seen from 35 degrees round from +x and 30 degrees up, framed on the bridge (its
/// classes 1-3) and some of its surroundings.
RgbImage renderClassPreview(const PointCloud& cloud, const ClassSchema& schema, int width, int height);

/// Writes an 8-bit RGB PNG (zlib-compressed). Throws FileError when the file cannot be written.
void writePng(const RgbImage& image, const std::filesystem::path& file);

} // namespace trestle::cli
