#pragma once
// A scripted annotator that knows the truth, for measuring how many brush strokes it takes to
// correct a labelling (issue "Annotation and review", Measured): starting from a model's
// prediction or from nothing, it repeatedly brushes the largest remaining error region at the
// best level until point accuracy reaches a target, and counts the strokes.
//
// Edits go through the GUI's own machinery: one stroke is one BrushStroke committed to a
// LabelHistory (SuperpointIndex for the levels), so a stroke paints exactly what a GUI stroke
// over the same superpoints would.
//
// What one stroke may be, level l >= 1: a seed superpoint and the superpoints connected to it in
// level l's superpoint graph (adjacent superpoints, grown breadth first) that get the same class
// and whose centroids lie within `strokeRadius` metres of the seed's centroid -- what one drag of
// the circle brush over neighbouring superpoints paints. Every superpoint in it must be a
// candidate: its labelled points mostly wrong (share > mostlyWrong), its truth mostly one class
// (share >= minPurity; that class is painted) and painting it a net gain in correct points.
// Level 0 (raw points, the fall-back for superpoints that are not pure enough at any level): the
// points of one level-1 superpoint whose truth is class c and whose label is class w, painted c
// with the "repaint only w" filter. This is optimistic: it assumes the person traces the true
// boundary inside that superpoint exactly (with a small brush or a lasso, in one stroke).
//
// Each step takes the stroke with the largest net gain (points made right minus points made
// wrong) over all levels, the coarser level on ties. Truth points of class 255 (unlabelled) are
// not counted anywhere.

#include "core/partition/Partition.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace trestle
{

class Progress;

struct OracleSettings
{
  double targetAccuracy = 0.99; ///< stop when this share of truth-labelled points is right
  double strokeRadius = 5.0;    ///< metres: the footprint of one superpoint stroke (see above)
  double mostlyWrong = 0.5;     ///< a superpoint is brushed when more than this share is wrong
  double minPurity = 0.9;       ///< ... and at least this share of its truth is the painted class
  bool pointLevel = true;       ///< allow level-0 strokes (see above)
  std::size_t maxStrokes = 100000;
};

struct OracleStrokeRecord
{
  int level = 0;
  std::uint8_t classId = 0;
  std::uint32_t superpoints = 0; ///< superpoints in the stroke (level >= 1)
  std::uint64_t fixed = 0;       ///< points made right
  std::uint64_t broken = 0;      ///< points that were right and are now wrong
  double accuracyAfter = 0;
};

struct OracleResult
{
  std::size_t strokes = 0;
  std::vector<std::size_t> strokesPerLevel; ///< index = level (0 = raw points)
  std::uint64_t labelledPoints = 0;         ///< points whose truth is a class (not 255)
  double startAccuracy = 0;
  double finalAccuracy = 0;
  bool reachedTarget = false; ///< false: no useful stroke left, or maxStrokes
  std::vector<OracleStrokeRecord> log;
};

/// Runs the oracle. `truth` holds `count` class ids (255 = unknown); `labels` is the starting
/// labelling (empty: every point unlabelled) and holds the corrected one afterwards. Throws
/// Error when the sizes disagree with each other or with the partition, Cancelled on request.
OracleResult runOracleAnnotator(const Partition& partition,
                                const std::uint8_t* truth,
                                std::size_t count,
                                std::vector<std::uint8_t>& labels,
                                const OracleSettings& settings = {},
                                Progress* progress = nullptr);

} // namespace trestle
