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

/// Where the preview looks from: `azimuthDeg` round from +x, `elevationDeg` up. `sideCut` leaves
/// out the background in front of the bridge, so that a side elevation shows piers, girders
/// and arches rather than the ground before them.
struct PreviewView
{
  double azimuthDeg = 35, elevationDeg = 30;
  bool sideCut = false;
};

/// The cloud seen from `view`, framed on the bridge (its classes 1-3) and some of its
/// surroundings.
RgbImage renderClassPreview(const PointCloud& cloud, const ClassSchema& schema, int width, int height,
  const PreviewView& view = {});

/// The contact sheet's picture of one bridge: the oblique view above, a side elevation below.
RgbImage renderBridgeSheet(const PointCloud& cloud, const ClassSchema& schema, int width);

/// Writes an 8-bit RGB PNG (zlib-compressed). Throws FileError when the file cannot be written.
void writePng(const RgbImage& image, const std::filesystem::path& file);

} // namespace trestle::cli
