#pragma once
// Reading and writing point clouds in any supported format: the one entry point the CLI, the GUI
// and the tests use. Per-format functions live in PlyIO.h, LasIO.h, PcdIO.h and AsciiIO.h.

#include "core/cloud/PointCloud.h"
#include "core/io/CloudFormat.h"

#include <cstdint>
#include <filesystem>
#include <optional>

namespace trestle
{
class ClassSchema;

class Progress;

struct ReadOptions
{
  /// Forces a format instead of detecting it.
  std::optional<CloudFormat> format;
};

enum class PlyEncoding
{
  BinaryLittleEndian,
  BinaryBigEndian,
  Ascii
};

enum class PcdEncoding
{
  Binary,
  BinaryCompressed,
  Ascii
};

struct WriteOptions
{
  /// Forces a format instead of taking it from the file name.
  std::optional<CloudFormat> format;
  PlyEncoding ply = PlyEncoding::BinaryLittleEndian;
  PcdEncoding pcd = PcdEncoding::Binary;
  /// ASCII only: the delimiter between values and whether to write a header line.
  char asciiDelimiter = ' ';
  bool asciiHeader = true;
  /// Digits after the decimal point for ASCII coordinates.
  int asciiPrecision = 4;
  /// LAZ only: points per compressed chunk (LASzip's default; smaller chunks make a file that is
  /// quicker to read part of, and a little larger).
  std::uint32_t lazChunkPoints = 50000;
};

/// Reads a whole cloud. Throws FileError naming the file and the problem; a cloud is returned only
/// when it was read completely. Label fields are adopted (see adoptLabelColumns); a LAS file whose
/// classification holds bridge4's LAS codes gets class ids (see mapLasCodesToClasses).
PointCloud readCloud(const std::filesystem::path& file, const ReadOptions& options = {},
  Progress* progress = nullptr);

/// Turns a LAS classification column adopted as labels into the schema's class ids when every
/// code present is one of the schema's LAS codes (or unlabelled's) and at least one of them could
/// not be a class id itself (64, 17, 65 for bridge4): what Trestle's LAS export writes. Raw ASPRS
/// files (ground 2, vegetation 5, ...) and LAS files that hold class ids stay as they are. Returns
/// whether it mapped; sets metadata "las.class_codes" to the schema name then.
bool mapLasCodesToClasses(PointCloud& cloud, const ClassSchema& schema);

/// Writes a cloud, keeping every column. The write goes to a temporary file in the same folder
/// that is renamed over `file` at the end, so a failed write never leaves half a file behind.
void writeCloud(const PointCloud& cloud, const std::filesystem::path& file,
  const WriteOptions& options = {}, Progress* progress = nullptr);

} // namespace trestle
