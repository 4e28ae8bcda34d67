#pragma once
// The bridge-segmentation model: a Superpoint Transformer (paper Fig. 5, Eq. 2–3) over the
// superpoint hierarchy of one cloud, with its model file (weights + JSON header). LibTorch stays
// behind the pimpl: this header is cheap to include.
//
// Model file: "TRSTLMDL", uint32 format version, uint32 0, uint64 header length, the JSON header
// (class schema, input features, network shape, partition parameters, training manifest,
// validation metrics, the tensor table and a checksum), then raw little-endian float32 tensors.
// Loading parses data only; it never runs code from the file.

#include "core/cloud/ClassSchema.h"
#include "core/model/ModelConfig.h"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace trestle
{

struct Partition;
struct PartitionParameters;
class Progress;

/// Class probabilities of every level-1 superpoint.
struct SuperpointPrediction
{
  int classCount = 0;
  std::vector<float> probabilities; ///< level-1 count * classCount, schema order
  std::vector<std::uint8_t> classId; ///< arg max, as a schema class id
  std::vector<float> confidence; ///< probability of the arg max
};

class SuperpointTransformer
{
public:
  /// A fresh model with weights drawn from `seed` (the same seed gives the same weights).
  explicit SuperpointTransformer(const ClassSchema& schema, const ModelConfig& config = {},
    std::uint64_t seed = 0);
  ~SuperpointTransformer();
  SuperpointTransformer(SuperpointTransformer&&) noexcept;
  SuperpointTransformer& operator=(SuperpointTransformer&&) noexcept;

  /// Reads a model file. Throws FileError when it is not one, is truncated or corrupted, was
  /// made for other input features, or (when `requiredSchema` is given) for another schema.
  static SuperpointTransformer load(const std::filesystem::path& file,
    const ClassSchema* requiredSchema = nullptr);
  /// Writes the model file atomically (temporary + rename).
  void save(const std::filesystem::path& file) const;

  const ClassSchema& schema() const noexcept;
  const ModelConfig& config() const noexcept;
  /// Sets the softmax temperature of level 1 (ModelConfig::temperature; Calibration.h fits it).
  /// Throws Error outside [0.01, 100].
  void setTemperature(double temperature);
  std::size_t parameterCount() const;
  /// Every weight, in parameter order (for comparing two models).
  std::vector<float> flatParameters() const;

  /// Runs the network on a partitioned cloud (no labels needed). Throws Error when the
  /// partition lacks what the model needs.
  SuperpointPrediction predict(const Partition& partition, Progress* progress = nullptr) const;

  /// JSON texts kept in the header: the partition parameters the model was trained with, the
  /// training manifest (data, options, epochs) and the validation metrics.
  const std::string& partitionParametersJson() const noexcept;
  void setPartitionParametersJson(std::string json);
  const std::string& trainingManifestJson() const noexcept;
  void setTrainingManifestJson(std::string json);
  const std::string& validationMetricsJson() const noexcept;
  void setValidationMetricsJson(std::string json);

  struct Impl;
  Impl& impl() noexcept { return *impl_; }
  const Impl& impl() const noexcept { return *impl_; }

private:
  explicit SuperpointTransformer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// Gives every raw point its level-1 superpoint's class and confidence (either output may be
/// null). Arrays hold partition.cloudPointCount (= pointToVoxel.size()) entries.
void applyPrediction(const Partition& partition, const SuperpointPrediction& prediction,
  std::uint8_t* pointClass, float* pointConfidence);

/// Threads LibTorch may use (0 = every core, the default). Small graphs run faster on one
/// thread when the cores are shared with other jobs; the tests use one.
void setModelThreadCount(int threads);

/// Keeps freed memory in the process for reuse (glibc: no mmap for blocks under 1 GB, no trim)
/// instead of returning it to the system. The network allocates hundreds of MB of fresh
/// temporaries per step, and first-touch page faults on them cost more than the arithmetic in
/// this VM (training steps ran 2-3x faster). Process-wide: for command-line tools, not the GUI.
void retainFreedMemory();

/// Partition parameters as the JSON stored in model files (core/partition's
/// PartitionParametersJson: every field, so prediction partitions a new cloud as training did).
std::string partitionParametersToJson(const PartitionParameters& parameters);
/// The inverse; fields missing from older files read as what those files used. Throws Error on
/// unreadable JSON.
PartitionParameters partitionParametersFromJson(const std::string& json);

} // namespace trestle
