#pragma once
// One brush stroke, from mouse press to release: it gathers what each dab (mouse move) selects,
// grows it to whole superpoints of the stroke's level as it goes, so the GUI can preview exactly
// what will be painted, and commits everything as one LabelHistory edit that one undo takes back.
//
// With SuperpointPick::Majority a superpoint joins once more than half of its raw points have been
// under the brush over the whole stroke, not within one dab.

#include "core/labels/LabelHistory.h"
#include "core/labels/SuperpointIndex.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace trestle
{

struct BrushSettings
{
  std::uint8_t classId = kUnlabelled;   ///< class painted (kUnlabelled erases)
  int level = 1;                        ///< 0 = raw points, l >= 1 = whole superpoints of level l
  std::optional<std::uint8_t> onlyFrom; ///< repaint only points of this class
  SuperpointPick pick = SuperpointPick::AnyHit;
};

class BrushStroke
{
public:
  /// A stroke over a cloud of `pointCount` points; `index` (may be null at level 0) must outlive
  /// it. Throws std::out_of_range for a level the index does not have.
  BrushStroke(const SuperpointIndex* index, std::size_t pointCount, BrushSettings settings);

  /// Adds the raw points one dab selected (BrushSelection output). Returns the raw points that
  /// joined the stroke with this dab, for the preview; valid until the next call. Throws
  /// std::out_of_range for a point beyond the cloud (nothing is added then).
  const std::vector<std::uint32_t>& add(const std::vector<std::uint32_t>& selected);

  /// Raw points the stroke paints so far (before the onlyFrom filter), no duplicates.
  std::vector<std::uint32_t> points() const;
  /// Superpoints (level >= 1) or raw points (level 0) in the stroke.
  std::size_t size() const noexcept { return chosen_.size(); }
  bool empty() const noexcept { return chosen_.empty(); }
  const BrushSettings& settings() const noexcept { return settings_; }

  /// Paints the stroke through `history` as one edit and empties the stroke. Returns the edit, or
  /// null when it changed no label (no history entry then).
  const LabelEdit* commit(LabelHistory& history);
  /// Drops everything gathered (Escape during a stroke).
  void clear();

private:
  const SuperpointIndex* index_;
  std::size_t pointCount_;
  BrushSettings settings_;
  std::vector<std::uint64_t> hitBits_;  ///< raw points already under the brush this stroke
  std::vector<std::uint32_t> hitCount_; ///< per superpoint: its raw points under the brush
  std::vector<std::uint8_t> isChosen_;  ///< per superpoint
  std::vector<std::uint32_t> chosen_; ///< superpoints (level >= 1) or points (level 0), join order
  // Scratch kept between dabs.
  std::vector<std::uint32_t> fresh_;
  std::vector<std::uint32_t> freshSuperpoints_;
  std::vector<std::uint32_t> joined_;
};

} // namespace trestle
