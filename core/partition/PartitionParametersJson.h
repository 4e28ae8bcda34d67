#pragma once
// PartitionParameters as JSON, for files that record how a partition was (or must be) computed,
// such as a model file's header. Every field is written; reading takes the fields present and
// keeps the defaults for the others, except those written before they existed: no
// "ground_method" reads as "terrain", no "crease_k" as 0 (plain distance edge weights) and no
// "fine_verticality_weight" as 0, what such partitions used.
//
// Keys: voxel_size, knn, adjacency_k, lambdas, spatial_weights, min_sizes, max_iterations,
// threads, elevation_scale, ground_cell_size, ground_opening_radius, ground_method
// ("terrain" | "ransac"), ground_ransac_threshold, crease_k, crease_floor,
// fine_verticality_weight.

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
