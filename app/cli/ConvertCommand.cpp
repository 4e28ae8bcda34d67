// trestle-cli convert IN OUT: any supported format to any (LAZ included), every column kept;
// --thin V keeps one point per V-metre cell.

#include "CliCommand.h"
#include "TerminalProgress.h"

#include "core/geometry/VoxelGrid.h"
#include "core/io/CloudIO.h"
#include "core/util/Error.h"

#include <cstdio>

namespace trestle::cli
{
namespace
{

class ConvertCommand final : public CliCommand
{
public:
  void setup(CLI::App& app) override
  {
    app.add_option("IN", in_, "Input point cloud (PLY, LAS, LAZ, PCD, XYZ/TXT/CSV)")->required();
    app.add_option("OUT", out_, "Output file; its extension names the format")->required();
    app.add_option("--format", format_, "Output format, overriding the extension: ply, las, laz, pcd, xyz");
    app.add_option("--input-format", inFormat_, "Read the input as this format instead of detecting it");
    app.add_option("--ply-encoding", plyEncoding_, "PLY encoding: binary (little endian), binary_big_endian, ascii")
      ->check(CLI::IsMember({ "binary", "binary_little_endian", "binary_big_endian", "ascii" }));
    app.add_option("--pcd-encoding", pcdEncoding_, "PCD encoding: binary, binary_compressed, ascii")
      ->check(CLI::IsMember({ "binary", "binary_compressed", "ascii" }));
    app.add_option("--delimiter", delimiter_, "ASCII delimiter: space, tab, comma, semicolon")
      ->check(CLI::IsMember({ "space", "tab", "comma", "semicolon" }));
    app.add_flag("--no-header", noHeader_, "ASCII: no header line");
    app.add_option("--precision", precision_, "ASCII: digits after the decimal point")
      ->check(CLI::Range(0, 12));
    app.add_option("--laz-chunk-size", lazChunk_, "LAZ: points per compressed chunk")
      ->check(CLI::Range(1, 100000000));
    app.add_option("--thin", thin_,
         "Keep one point per cell of this many metres (the point nearest the cell's centre): "
         "the density of a sparser scan")
      ->check(CLI::PositiveNumber);
    app.add_flag("--quiet,-q", quiet_, "No progress output");
  }

  int run() override
  {
    ReadOptions ro;
    if (!inFormat_.empty() && !(ro.format = parseFormatName(inFormat_)))
      throw Error("unknown input format '" + inFormat_ + "' (use ply, las, laz, pcd or xyz)");
    WriteOptions wo;
    if (!format_.empty() && !(wo.format = parseFormatName(format_)))
      throw Error("unknown output format '" + format_ + "' (use ply, las, laz, pcd or xyz)");
    if (plyEncoding_ == "ascii")
      wo.ply = PlyEncoding::Ascii;
    else if (plyEncoding_ == "binary_big_endian")
      wo.ply = PlyEncoding::BinaryBigEndian;
    if (pcdEncoding_ == "ascii")
      wo.pcd = PcdEncoding::Ascii;
    else if (pcdEncoding_ == "binary_compressed")
      wo.pcd = PcdEncoding::BinaryCompressed;
    wo.asciiDelimiter = delimiter_ == "tab" ? '\t'
      : delimiter_ == "comma"               ? ','
      : delimiter_ == "semicolon"           ? ';'
                                            : ' ';
    wo.asciiHeader = !noHeader_;
    wo.asciiPrecision = precision_;
    wo.lazChunkPoints = lazChunk_;

    TerminalProgress progress(quiet_);
    ProgressSpan readPart(&progress, 0.0, 0.6), writePart(&progress, 0.6, 1.0);
    progress.setStage("Reading " + in_);
    PointCloud cloud = readCloud(in_, ro, &readPart);
    if (thin_ > 0)
    {
      const std::size_t before = cloud.size();
      cloud = cloud.subset(thinToVoxel(cloud, thin_));
      if (!quiet_)
        std::fprintf(stderr, "thinned %zu points to %zu (one per %g m cell)\n", before,
          cloud.size(), thin_);
    }
    progress.setStage("Writing " + out_);
    writeCloud(cloud, out_, wo, &writePart);
    progress.finish();
    if (!quiet_)
      std::fprintf(stderr, "wrote %zu points with %zu field(s) to %s\n", cloud.size(),
        cloud.columns().size() + cloud.hasLabels() + cloud.hasPrediction(), out_.c_str());
    return 0;
  }

private:
  std::string in_, out_, format_, inFormat_;
  double thin_ = 0;
  std::string plyEncoding_ = "binary";
  std::string pcdEncoding_ = "binary";
  std::string delimiter_ = "space";
  bool noHeader_ = false;
  int precision_ = 4;
  std::uint32_t lazChunk_ = 50000;
  bool quiet_ = false;
};

} // namespace

TRESTLE_REGISTER_COMMAND(ConvertCommand, "convert");

} // namespace trestle::cli
