#pragma once
// Every trestle-cli subcommand, named once: its position in --help, its summary, and which of
// the two binaries runs it. `trestle-cli` itself runs the commands that need only clouds,
// partitions and reports (it starts in a few hundredths of a second); the model, simulator and
// batch commands live in `trestle-cli-jobs`, which loads LibTorch, Embree and the rest, and to
// which trestle-cli hands those commands over unchanged (main.cpp).

#include <cstring>

namespace trestle::cli
{

struct CatalogEntry
{
  const char* name;
  int order; ///< position in --help
  bool jobs; ///< runs in trestle-cli-jobs
  const char* summary;
};

inline constexpr CatalogEntry kCommandCatalog[] = {
  { "info", 10, false, "Points, bounding box, fields with ranges and class histogram of a point cloud file" },
  { "convert", 20, false,
    "Convert a point cloud between PLY, LAS, LAZ, PCD and XYZ/TXT/CSV, keeping every field" },
  { "partition", 40, false,
    "Hierarchical superpoint partition (voxels, features, l0 cut pursuit per level) to a file" },
  { "features", 41, false,
    "Per-point geometric features (Fig. 4: linearity, planarity, scattering, verticality, elevation)" },
  { "export", 50, false,
    "A cloud's or a project's labels as SPT PLY, CloudCompare PLY, LAS/LAZ with class codes or a "
    "label list" },
  { "eval", 60, false,
    "Confusion matrix, per-class IoU, mIoU and accuracy of predictions against truth clouds" },
  { "scene", 60, true,
    "Generate a labelled bridge scene (mesh) from a seed: the paper's PSC girder bridges, or with "
    "--mix default / --family NAME any of the varied families" },
  { "simulate", 61, true,
    "Synthetic labelled cloud from a mesh scene: simulated LiDAR (UAV, airborne, terrestrial) or "
    "surface sampling" },
  { "dataset", 62, true,
    "A synthetic training set: N generated bridges, their clouds, a manifest and a Table 3 class table" },
  { "train", 70, true,
    "Train the Superpoint Transformer on labelled clouds (loss and validation mIoU per epoch)" },
  { "infer", 80, true,
    "Segment a cloud with a Superpoint Transformer model (pred and confidence columns)" },
  { "batch", 85, true,
    "A bridge inventory: partition, predict and report many clouds, locally or on Slurm" },
};

/// The catalog entry of `name`, or nullptr.
inline const CatalogEntry* catalogEntry(const char* name)
{
  for (const CatalogEntry& entry : kCommandCatalog)
    if (std::strcmp(entry.name, name) == 0)
      return &entry;
  return nullptr;
}

} // namespace trestle::cli
