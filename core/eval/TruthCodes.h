#pragma once
// Scoring a prediction against truth that is not in the schema's terms: a mapping agency's
// classification (LAS codes where only the bridge deck is labelled, ASPRS 17 or AHN 26), or a
// scan of one component (a terrestrial scan of a pier, every point substructure).
//
// Against agency codes the question is binary, bridge or not: the truth's codes map to
// "bridge" or "background" (other codes — noise, virtual points, unclassified when asked — are
// left out of the score), and every predicted class but background counts as "bridge": an
// airborne scanner sees the deck from above, and whether the model calls an edge of it
// superstructure or parapet says nothing about the agency's label.

#include "core/cloud/ClassSchema.h"

#include <cstdint>
#include <string>
#include <vector>

namespace trestle
{

struct TruthCodeMapping
{
  std::vector<int> bridge; ///< truth codes that are the bridge
  std::vector<int> background; ///< truth codes that are background; all others are ignored
};

/// The two-class schema the mapping scores in: 0 background, 1 bridge.
const ClassSchema& bridgeOrBackgroundSchema();

/// "17,26" -> {17, 26}; throws Error naming `option` for anything but codes 0..255.
std::vector<int> parseCodeList(const std::string& text, const std::string& option);

/// Truth codes -> 0 (background), 1 (bridge) or 255 (left out).
std::vector<std::uint8_t> mapTruthCodes(const std::uint8_t* codes, std::size_t n,
  const TruthCodeMapping& mapping);

/// Predicted ids of `schema` -> 0 (its class named "background"), 1 (any other class of it) or
/// 255 (unlabelled / outside the schema). Throws Error when the schema has no background class.
std::vector<std::uint8_t> mergeBridgeClasses(const std::uint8_t* predicted, std::size_t n,
  const ClassSchema& schema);

} // namespace trestle
