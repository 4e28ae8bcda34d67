#include "core/partition/PartitionParametersJson.h"

#include "core/util/Error.h"

#include <nlohmann/json.hpp>

namespace trestle
{

std::string writePartitionParametersJson(const PartitionParameters& p)
{
  const nlohmann::json j{ { "voxel_size", p.voxelSize },
                          { "knn", p.knn },
                          { "adjacency_k", p.adjacencyK },
                          { "lambdas", p.lambdas },
                          { "spatial_weights", p.spatialWeights },
                          { "min_sizes", p.minSizes },
                          { "max_iterations", p.maxIterations },
                          { "threads", p.threads },
                          { "elevation_scale", p.elevationScale },
                          { "ground_cell_size", p.groundCellSize },
                          { "ground_opening_radius", p.groundOpeningRadius },
                          { "ground_method", groundMethodName(p.groundMethod) },
                          { "ground_ransac_threshold", p.groundRansacThreshold },
                          { "crease_k", p.creaseK },
                          { "crease_floor", p.creaseFloor },
                          { "inlier_noise_factor", p.inlierNoiseFactor },
                          { "fine_verticality_weight", p.fineVerticalityWeight },
                          { "vertical_spatial_factor", p.verticalSpatialFactor },
                          { "refine_contacts", p.refineContacts },
                          { "contact_margin", p.contactMargin },
                          { "contact_passes", p.contactPasses },
                          { "contact_strips", p.contactStrips } };
  return j.dump();
}

PartitionParameters readPartitionParametersJson(const std::string& text)
{
  PartitionParameters p;
  try
  {
    const nlohmann::json j = nlohmann::json::parse(text.empty() ? std::string("{}") : text);
    if (!j.is_object())
      throw Error("partition parameters must be a JSON object");
    p.voxelSize = j.value("voxel_size", p.voxelSize);
    p.knn = j.value("knn", p.knn);
    p.adjacencyK = j.value("adjacency_k", p.adjacencyK);
    p.lambdas = j.value("lambdas", p.lambdas);
    p.spatialWeights = j.value("spatial_weights", p.spatialWeights);
    p.minSizes = j.value("min_sizes", p.minSizes);
    p.maxIterations = j.value("max_iterations", p.maxIterations);
    p.threads = j.value("threads", p.threads);
    p.elevationScale = j.value("elevation_scale", p.elevationScale);
    p.groundCellSize = j.value("ground_cell_size", p.groundCellSize);
    p.groundOpeningRadius = j.value("ground_opening_radius", p.groundOpeningRadius);
    const std::string method = j.value("ground_method", std::string("terrain"));
    const auto parsed = parseGroundMethod(method);
    if (!parsed)
      throw Error("unknown ground method '" + method + "' in the partition parameters");
    p.groundMethod = *parsed;
    p.groundRansacThreshold = j.value("ground_ransac_threshold", p.groundRansacThreshold);
    // Absent: written before crease weights existed, so plain distance weights.
    p.creaseK = j.value("crease_k", 0);
    p.creaseFloor = j.value("crease_floor", p.creaseFloor);
    // Absent: written before inlier neighbourhoods existed, so features from all neighbours.
    p.inlierNoiseFactor = j.value("inlier_noise_factor", 0.0);
    p.fineVerticalityWeight = j.value("fine_verticality_weight", 0.0);
    // Absent: written before the factor existed, so an isotropic spatial term.
    p.verticalSpatialFactor = j.value("vertical_spatial_factor", 1.0);
    // Absent: written before the contact refinement existed.
    p.refineContacts = j.value("refine_contacts", false);
    p.contactMargin = j.value("contact_margin", p.contactMargin);
    p.contactPasses = j.value("contact_passes", p.contactPasses);
    p.contactStrips = j.value("contact_strips", 0.0); // absent: written before strips existed
  }
  catch (const nlohmann::json::exception& e)
  {
    throw Error(std::string("partition parameters are unreadable: ") + e.what());
  }
  return p;
}

} // namespace trestle
