// SuperpointTransformer::save / load: the model file (see SuperpointTransformer.h). Our own
// format on purpose: a JSON header and raw float32 blobs named by parameter, so that reading a
// file can never execute anything from it (unlike pickle or TorchScript archives).

#include "core/model/SuperpointTransformer.h"

#include "core/model/detail/ModelImpl.h"
#include "core/util/AtomicFile.h"
#include "core/util/Error.h"

#include <nlohmann/json.hpp>

#include <cstring>
#include <fstream>
#include <map>

namespace trestle
{
namespace
{

using nlohmann::json;

constexpr char kMagic[8] = { 'T', 'R', 'S', 'T', 'L', 'M', 'D', 'L' };
constexpr std::uint32_t kFormatVersion = 1;
constexpr std::uint64_t kMaxHeaderBytes = 64ull << 20;
constexpr std::uint64_t kMaxFileBytes = 2ull << 30;

std::uint64_t fnv1a(const char* data, std::size_t n)
{
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t i = 0; i < n; ++i)
  {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ull;
  }
  return h;
}

std::string hex64(std::uint64_t v)
{
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

template <class T>
void putLittleEndian(std::string& out, T v)
{
  for (std::size_t i = 0; i < sizeof(T); ++i)
    out.push_back(static_cast<char>((static_cast<std::uint64_t>(v) >> (8 * i)) & 0xff));
}

template <class T>
T getLittleEndian(const char* p)
{
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i)
    v |= static_cast<std::uint64_t>(static_cast<unsigned char>(p[i])) << (8 * i);
  return static_cast<T>(v);
}

json configToJson(const ModelConfig& c)
{
  return json{ { "point_hidden", c.pointHidden }, { "point_dim", c.pointDim }, { "dim", c.dim },
    { "heads", c.heads }, { "adjacency_hidden", c.adjacencyHidden },
    { "feed_forward_multiplier", c.feedForwardMultiplier }, { "level1_blocks", c.level1Blocks },
    { "level2_blocks", c.level2Blocks }, { "decoder_blocks", c.decoderBlocks },
    { "elevation_scale", c.elevationScale }, { "voxels_per_superpoint", c.voxelsPerSuperpoint },
    { "max_neighbours", c.maxNeighbours }, { "feature_version", c.featureVersion },
    { "temperature", c.temperature } };
}

/// Throws Error unless the header's input lists are those of the model's feature version.
void requireKnownInputs(const json& inputs, int featureVersion)
{
  if (inputs.at("voxel").get<std::vector<std::string>>() != modelVoxelInputNames(featureVersion) ||
    inputs.at("superpoint").get<std::vector<std::string>>() !=
      modelSuperpointInputNames(featureVersion) ||
    inputs.at("edge").get<std::vector<std::string>>() != modelEdgeInputNames())
    throw Error("it reads input features " + inputs.dump() +
      " that differ from the ones this Trestle computes");
}

ModelConfig configFromJson(const json& j)
{
  ModelConfig c;
  c.pointHidden = j.at("point_hidden").get<int>();
  c.pointDim = j.at("point_dim").get<int>();
  c.dim = j.at("dim").get<int>();
  c.heads = j.at("heads").get<int>();
  c.adjacencyHidden = j.at("adjacency_hidden").get<int>();
  c.feedForwardMultiplier = j.at("feed_forward_multiplier").get<int>();
  c.level1Blocks = j.at("level1_blocks").get<int>();
  c.level2Blocks = j.at("level2_blocks").get<int>();
  c.decoderBlocks = j.at("decoder_blocks").get<int>();
  c.elevationScale = j.at("elevation_scale").get<double>();
  // Files from before the field pooled every voxel at prediction.
  c.voxelsPerSuperpoint = j.value("voxels_per_superpoint", 0);
  c.maxNeighbours = j.value("max_neighbours", 0);
  c.featureVersion = j.value("feature_version", 1);
  c.temperature = j.value("temperature", 1.0);
  auto inRange = [](int v, int lo, int hi) { return v >= lo && v <= hi; };
  if (!inRange(c.pointHidden, 1, 4096) || !inRange(c.pointDim, 1, 4096) ||
    !inRange(c.dim, 1, 4096) || !inRange(c.heads, 1, 256) || c.dim % c.heads != 0 ||
    !inRange(c.adjacencyHidden, 1, 4096) || !inRange(c.feedForwardMultiplier, 1, 16) ||
    !inRange(c.level1Blocks, 0, 64) || !inRange(c.level2Blocks, 0, 64) ||
    !inRange(c.decoderBlocks, 0, 64) || !(c.elevationScale > 0) ||
    !inRange(c.voxelsPerSuperpoint, 0, 1 << 20) || !inRange(c.maxNeighbours, 0, 1 << 20) ||
    !inRange(c.featureVersion, 1, kFeatureVersion) ||
    !(c.temperature >= 0.01 && c.temperature <= 100.0))
    throw Error("network shape in the header is out of range");
  return c;
}

json parseEmbedded(const std::string& text)
{
  return text.empty() ? json::object() : json::parse(text);
}

std::string describeSchema(const json& schema)
{
  std::string s = "'" + schema.value("name", std::string("?")) + "' (";
  bool first = true;
  for (const auto& c : schema.value("classes", json::array()))
  {
    s += (first ? "" : ", ") + std::to_string(c.value("id", 0)) + " " +
      c.value("name", std::string("?"));
    first = false;
  }
  return s + ")";
}

} // namespace

void SuperpointTransformer::save(const std::filesystem::path& file) const
{
  std::string payload;
  json tensors = json::array();
  for (const auto& item : impl_->network->named_parameters())
  {
    const torch::Tensor t = item.value().detach().to(torch::kCPU, torch::kFloat32).contiguous();
    json shape = json::array();
    for (std::int64_t d : t.sizes())
      shape.push_back(d);
    tensors.push_back({ { "name", item.key() }, { "shape", shape },
      { "offset", payload.size() }, { "count", t.numel() } });
    const float* v = t.data_ptr<float>();
    for (std::int64_t i = 0; i < t.numel(); ++i)
    {
      std::uint32_t bits;
      std::memcpy(&bits, &v[i], 4);
      putLittleEndian(payload, bits);
    }
  }
  json classes = json::array();
  for (const ClassInfo& c : impl_->schema.classes())
    classes.push_back({ { "id", c.id }, { "name", c.name } });
  const json header{ { "format", "trestle-superpoint-transformer" },
    { "format_version", kFormatVersion },
    { "schema", { { "name", impl_->schema.name() }, { "fingerprint", impl_->schema.fingerprint() },
                  { "classes", classes } } },
    { "input_features", { { "voxel", modelVoxelInputNames(impl_->config.featureVersion) },
                          { "superpoint", modelSuperpointInputNames(impl_->config.featureVersion) },
                          { "edge", modelEdgeInputNames() } } },
    { "network", configToJson(impl_->config) }, { "parameter_count", parameterCount() },
    { "partition_parameters", parseEmbedded(impl_->partitionParameters) },
    { "training_manifest", parseEmbedded(impl_->trainingManifest) },
    { "validation_metrics", parseEmbedded(impl_->validationMetrics) },
    { "tensors", tensors }, { "payload_bytes", payload.size() },
    { "payload_fnv1a64", hex64(fnv1a(payload.data(), payload.size())) } };
  const std::string headerText = header.dump(1);
  std::string bytes(kMagic, sizeof kMagic);
  putLittleEndian(bytes, kFormatVersion);
  putLittleEndian(bytes, std::uint32_t{ 0 });
  putLittleEndian(bytes, static_cast<std::uint64_t>(headerText.size()));
  bytes += headerText;
  bytes += payload;

  writeFileAtomically(file, bytes);
}

namespace
{

/// The file's bytes after the magic, version and size checks, and its JSON header.
std::pair<std::string, json> readModelBytes(const std::filesystem::path& file,
  std::uint64_t& headerBytes)
{
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec)
    throw FileError(file, "cannot be read: " + ec.message());
  if (size < 24)
    throw FileError(file, "is not a Trestle model file (too short)");
  if (size > kMaxFileBytes)
    throw FileError(file, "is too large to be a Trestle model file");
  std::string bytes(static_cast<std::size_t>(size), '\0');
  {
    std::ifstream in(file, std::ios::binary);
    if (!in.read(bytes.data(), static_cast<std::streamsize>(size)))
      throw FileError(file, "cannot be read");
  }
  if (std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw FileError(file, "is not a Trestle model file (wrong magic bytes)");
  const auto version = getLittleEndian<std::uint32_t>(bytes.data() + 8);
  if (version != kFormatVersion)
    throw FileError(file, "has model format version " + std::to_string(version) +
        "; this Trestle reads version " + std::to_string(kFormatVersion));
  headerBytes = getLittleEndian<std::uint64_t>(bytes.data() + 16);
  if (headerBytes > kMaxHeaderBytes || 24 + headerBytes > size)
    throw FileError(file, "is truncated (the header runs past the end of the file)");
  json header;
  try
  {
    header = json::parse(bytes.begin() + 24, bytes.begin() + 24 + static_cast<std::ptrdiff_t>(headerBytes));
  }
  catch (const json::exception&)
  {
    throw FileError(file, "is corrupted (its header is not valid JSON)");
  }
  return { std::move(bytes), std::move(header) };
}

/// The class schema the model was trained for: `requiredSchema` when given (refused when the
/// model's fingerprint differs), else the one its header describes.
ClassSchema schemaOfModel(const json& schemaJson, const ClassSchema* requiredSchema)
{
  if (requiredSchema && schemaJson.at("fingerprint").get<std::string>() != requiredSchema->fingerprint())
  {
    json wanted{ { "name", requiredSchema->name() }, { "classes", json::array() } };
    for (const ClassInfo& c : requiredSchema->classes())
      wanted["classes"].push_back({ { "id", c.id }, { "name", c.name } });
    throw Error("it was trained for class schema " + describeSchema(schemaJson) + ", not for " +
      describeSchema(wanted));
  }
  if (requiredSchema)
    return *requiredSchema;
  json schemaText{ { "schema", schemaJson.at("name") }, { "version", 1 },
    { "classes", schemaJson.at("classes") } };
  ClassSchema schema = ClassSchema::fromJson(schemaText.dump());
  if (schema.fingerprint() != schemaJson.at("fingerprint").get<std::string>())
    throw Error("its class schema is inconsistent");
  return schema;
}

/// The network's weights from the payload, each tensor checked against the table's shape and
/// extent; every parameter must be there and nothing else.
void loadWeights(const json& header, const char* payload, std::uint64_t payloadBytes,
  model::SptNetwork& network)
{
  std::map<std::string, const json*> table;
  for (const json& t : header.at("tensors"))
    table[t.at("name").get<std::string>()] = &t;
  torch::NoGradGuard noGrad;
  std::size_t used = 0;
  for (auto& item : network->named_parameters())
  {
    const auto found = table.find(item.key());
    if (found == table.end())
      throw Error("weights of '" + item.key() + "' are missing");
    const json& t = *found->second;
    const std::vector<std::int64_t> shape = t.at("shape").get<std::vector<std::int64_t>>();
    if (shape != item.value().sizes().vec())
      throw Error("weights of '" + item.key() + "' have the wrong shape");
    const std::uint64_t offset = t.at("offset").get<std::uint64_t>();
    const std::uint64_t count = t.at("count").get<std::uint64_t>();
    if (count != static_cast<std::uint64_t>(item.value().numel()) || offset > payloadBytes ||
      count * 4 > payloadBytes - offset)
      throw Error("the tensor table entry of '" + item.key() + "' is inconsistent");
    torch::Tensor values = torch::empty(item.value().sizes(), torch::kFloat32);
    float* v = values.data_ptr<float>();
    for (std::uint64_t i = 0; i < count; ++i)
    {
      const auto bits = getLittleEndian<std::uint32_t>(payload + offset + 4 * i);
      std::memcpy(&v[i], &bits, 4);
    }
    item.value().copy_(values);
    ++used;
  }
  if (used != table.size())
    throw Error("it holds weights this network does not have (another network version?)");
}

} // namespace

SuperpointTransformer SuperpointTransformer::load(const std::filesystem::path& file,
  const ClassSchema* requiredSchema)
{
  std::uint64_t headerBytes = 0;
  const auto [bytes, header] = readModelBytes(file, headerBytes);
  const std::uint64_t size = bytes.size();
  auto impl = std::make_unique<Impl>();
  try
  {
    if (header.value("format", std::string()) != "trestle-superpoint-transformer")
      throw Error("it is not a Superpoint Transformer model");
    const json& schemaJson = header.at("schema");
    const ClassSchema schema = schemaOfModel(schemaJson, requiredSchema);
    impl->config = configFromJson(header.at("network"));
    requireKnownInputs(header.at("input_features"), impl->config.featureVersion);
    impl->schema = schema;
    impl->partitionParameters = header.at("partition_parameters").dump();
    impl->trainingManifest = header.at("training_manifest").dump();
    impl->validationMetrics = header.at("validation_metrics").dump();

    const std::uint64_t payloadBytes = header.at("payload_bytes").get<std::uint64_t>();
    if (24 + headerBytes + payloadBytes != size)
      throw Error(24 + headerBytes + payloadBytes > size
          ? "it is truncated (" + std::to_string(size) + " bytes, the header promises " +
            std::to_string(24 + headerBytes + payloadBytes) + ")"
          : "it has trailing bytes after the weights");
    const char* payload = bytes.data() + 24 + headerBytes;
    if (hex64(fnv1a(payload, payloadBytes)) != header.at("payload_fnv1a64").get<std::string>())
      throw Error("its weights are corrupted (checksum mismatch)");
    model::useAllCores();
    impl->network = model::SptNetwork(impl->config, static_cast<int>(impl->schema.size()));
    loadWeights(header, payload, payloadBytes, impl->network);
  }
  catch (const FileError&)
  {
    throw;
  }
  catch (const json::exception& e)
  {
    throw FileError(file, std::string("is corrupted (header field: ") + e.what() + ")");
  }
  catch (const Error& e)
  {
    throw FileError(file, std::string("cannot be used: ") + e.what());
  }
  impl->device = model::preferredDevice();
  impl->network->to(impl->device);
  return SuperpointTransformer(std::move(impl));
}

} // namespace trestle
