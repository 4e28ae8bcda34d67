#pragma once
// PartitionParameters as JSON, for files that record how a partition was (or must be) computed,
// such as a model file's header. Every field is written; reading takes the fields present and
// keeps the defaults for the others, except "ground_method": a text without it was written
// before RANSAC ground existed, so it reads as "terrain" (what such partitions used).
//
// Keys: voxel_size, knn, adjacency_k, lambdas, spatial_weights, min_sizes, max_iterations,
// threads, elevation_scale, ground_cell_size, ground_opening_radius, ground_method
// ("terrain" | "ransac"), ground_ransac_threshold.

#include "core/partition/Partition.h"

#include <string>

namespace trestle
{

/// A JSON object text with every field of `parameters`.
std::string writePartitionParametersJson(const PartitionParameters& parameters);

/// Parses such a text (an empty text is "{}"). Throws Error on malformed JSON, a field of the
/// wrong type or an unknown ground method; the result is not validated otherwise
/// (validatePartitionParameters does that).
PartitionParameters readPartitionParametersJson(const std::string& text);

} // namespace trestle
