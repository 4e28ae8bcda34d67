#pragma once
// The GUI half of trestle-bench brush (GUI builds only): strokes and undo through the real
// BrushTool on a CloudView under X, timed from the mouse event to the draw call.

#include "BenchCommand.h"
#include "core/cloud/PointCloud.h"
#include "core/labels/SuperpointIndex.h"
#include "core/partition/Partition.h"

#include <memory>

namespace trestle::bench
{

struct BrushViewOptions
{
  int width = 1280, height = 800;
  double radius = 40;
  int dabs = 30; ///< mouse moves in the timed stroke
  int undos = 7; ///< timed undos of a 100-superpoint stroke
  bool eyeDome = true;
};

/// Runs the end-to-end figures on `cloud` (labelled) with its partition and index; prints a
/// skipped line and returns 0 without an X display. `tiles100` are 100 level-1 superpoints for
/// the undo figure. Returns the number of failed checks.
int runBrushViewBench(const BenchContext& context,
                      std::shared_ptr<PointCloud> cloud,
                      const Partition& partition,
                      const SuperpointIndex& index,
                      const std::vector<std::uint32_t>& tiles100,
                      const BrushViewOptions& options);

} // namespace trestle::bench
