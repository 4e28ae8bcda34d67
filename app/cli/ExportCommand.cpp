// trestle-cli export INPUT --format F --out FILE: a cloud's labels, or a project's corrected
// labels (its edits replayed), in the forms training tools read; the same service as the
// window's File > Export (core/io/LabelExport.h).

#include "CliCommand.h"
#include "TerminalProgress.h"

#include "core/cloud/ClassSchema.h"
#include "core/io/CloudIO.h"
#include "core/io/LabelExport.h"
#include "core/project/ProjectLabels.h"
#include "core/util/Error.h"

#include <cstdio>
#include <string>
#include <vector>

namespace trestle::cli
{
namespace
{

class ExportCommand final : public CliCommand
{
public:
  void setup(CLI::App& app) override
  {
    app.add_option("INPUT", in_,
         "A labelled point cloud (its class column), or a .trestle project (its current labels: "
         "the base labels with every applied edit)")
      ->required();
    std::vector<std::string> names;
    for (const auto& entry : labelFormatNames())
      names.push_back(entry.first);
    app.add_option("--format", formatName_,
         "spt-ply (x y z intensity class), cloudcompare-ply (scalar_intensity scalar_class), las "
         "(schema LAS codes; LAZ when --out ends in .laz) or labels (one class id per line)")
      ->required()
      ->check(CLI::IsMember(names, CLI::ignore_case));
    app.add_option("--out", out_, "The file to write (atomically: a failed export leaves none)")
      ->required();
    app.add_option("--cloud", cloud_, "A project's cloud, when it has moved since the project was made");
    app.add_flag("--quiet,-q", quiet_, "No progress output");
  }

  int run() override
  {
    TerminalProgress progress(quiet_);
    ProgressSpan readPart(&progress, 0.0, 0.7), writePart(&progress, 0.7, 1.0);
    progress.setStage("Reading " + in_);
    const bool project = std::filesystem::path(in_).extension() == ".trestle";
    if (!project && !cloud_.empty())
      throw Error("--cloud goes with a .trestle project");
    PointCloud cloud = project ? readProjectCloud(in_, cloud_, &readPart) : readCloud(in_, {}, &readPart);
    if (!cloud.hasLabels())
      throw Error(in_ + " has no class column to export (one named class, label or classification)");
    progress.setStage("Writing " + out_);
    LabelFormat format = LabelFormat::SptPly;
    for (const auto& [name, value] : labelFormatNames())
      if (CLI::detail::to_lower(formatName_) == name)
        format = value;
    const LabelExport job(cloud, cloud.labels(), ClassSchema::bridge4(), format);
    job.write(out_, &writePart);
    progress.finish();
    if (!quiet_)
      std::fprintf(stderr, "wrote the labels of %zu points to %s\n", cloud.size(), out_.c_str());
    return 0;
  }

private:
  std::string in_, out_, cloud_, formatName_;
  bool quiet_ = false;
};

} // namespace

TRESTLE_REGISTER_COMMAND(ExportCommand, "export");

} // namespace trestle::cli
