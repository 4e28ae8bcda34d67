#include "core/cloud/PointCloud.h"

#include "core/util/Parallel.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <type_traits>
#include <limits>
#include <mutex>
#include <stdexcept>

namespace trestle
{

void PointCloud::resize(std::size_t n)
{
  xyz_.resize(3 * n);
  if (!labels_.empty())
    labels_.resize(n);
  if (!prediction_.empty())
    prediction_.resize(n);
  for (auto& c : columns_)
    c.resize(n);
  size_ = n;
}

std::array<double, 3> PointCloud::worldPosition(std::size_t i) const noexcept
{
  const float* p = xyz_.data() + 3 * i;
  return { origin_[0] + p[0], origin_[1] + p[1], origin_[2] + p[2] };
}

void PointCloud::ensureLabels()
{
  if (labels_.empty() && size_ > 0)
    labels_ = Array<std::uint8_t>(size_, kUnlabelled);
}

std::uint8_t* PointCloud::allocateLabels()
{
  labels_ = Array<std::uint8_t>(size_);
  return labels_.data();
}

std::uint8_t* PointCloud::allocatePrediction()
{
  prediction_ = Array<std::uint8_t>(size_);
  return prediction_.data();
}

void PointCloud::ensurePrediction()
{
  if (prediction_.empty() && size_ > 0)
    prediction_ = Array<std::uint8_t>(size_, kUnlabelled);
}

Column* PointCloud::findColumn(const std::string& name) noexcept
{
  for (auto& c : columns_)
    if (c.name() == name)
      return &c;
  return nullptr;
}

const Column* PointCloud::findColumn(const std::string& name) const noexcept
{
  for (const auto& c : columns_)
    if (c.name() == name)
      return &c;
  return nullptr;
}

const Column* PointCloud::intensityColumn() const noexcept
{
  auto equalsIgnoringCase = [](const std::string& a, const char* b)
  {
    std::size_t i = 0;
    for (; i < a.size() && b[i]; ++i)
      if (std::tolower(static_cast<unsigned char>(a[i])) != b[i])
        return false;
    return i == a.size() && !b[i];
  };
  for (const char* name : { "intensity", "scalar_intensity", "i" })
    for (const auto& c : columns_)
      if (equalsIgnoringCase(c.name(), name))
        return &c;
  return nullptr;
}

PointCloud PointCloud::subset(const std::vector<std::uint32_t>& points) const
{
  PointCloud out;
  out.origin_ = origin_;
  out.metadata_ = metadata_;
  out.labelOrigin_ = labelOrigin_;
  out.predictionOrigin_ = predictionOrigin_;
  const std::size_t n = points.size();
  out.size_ = n;
  out.xyz_.resize(3 * n);
  auto gatherBytes = [&points, n](const std::uint8_t* from, std::uint8_t* to, std::size_t width)
  {
    parallelForBlocks(n,
      [&](std::size_t b, std::size_t e)
      {
        for (std::size_t i = b; i < e; ++i)
          std::memcpy(to + i * width, from + static_cast<std::size_t>(points[i]) * width, width);
      },
      1 << 14);
  };
  gatherBytes(reinterpret_cast<const std::uint8_t*>(xyz_.data()),
    reinterpret_cast<std::uint8_t*>(out.xyz_.data()), 3 * sizeof(float));
  if (hasLabels())
  {
    out.labels_.resize(n);
    gatherBytes(labels_.data(), out.labels_.data(), 1);
  }
  if (hasPrediction())
  {
    out.prediction_.resize(n);
    gatherBytes(prediction_.data(), out.prediction_.data(), 1);
  }
  for (const Column& c : columns_)
  {
    Column& copy = out.columns_.emplace_back(c.name(), c.type(), n);
    gatherBytes(static_cast<const std::uint8_t*>(c.data()), static_cast<std::uint8_t*>(copy.data()),
      scalarSize(c.type()));
  }
  return out;
}

Column& PointCloud::addColumn(const std::string& name, ScalarType type)
{
  if (findColumn(name))
    throw std::invalid_argument("column '" + name + "' already exists");
  columns_.emplace_back(name, type, size_);
  return columns_.back();
}

Column PointCloud::takeColumn(const std::string& name)
{
  auto it = std::find_if(
    columns_.begin(), columns_.end(), [&](const Column& c) { return c.name() == name; });
  if (it == columns_.end())
    throw std::invalid_argument("no column '" + name + "'");
  Column c = std::move(*it);
  columns_.erase(it);
  return c;
}

Bounds PointCloud::bounds() const
{
  Bounds b;
  if (size_ == 0)
    return b;
  float lo[3] = { std::numeric_limits<float>::infinity(), std::numeric_limits<float>::infinity(),
    std::numeric_limits<float>::infinity() };
  float hi[3] = { -lo[0], -lo[1], -lo[2] };
  std::mutex m;
  const float* p = xyz_.data();
  parallelForBlocks(size_, [&](std::size_t s, std::size_t e) {
    float l[3] = { lo[0], lo[1], lo[2] }, h[3] = { hi[0], hi[1], hi[2] };
    for (std::size_t i = s; i < e; ++i)
      for (int k = 0; k < 3; ++k)
      {
        float v = p[3 * i + k];
        l[k] = std::min(l[k], v); // NaN compares false and is skipped
        h[k] = std::max(h[k], v);
      }
    std::lock_guard<std::mutex> lock(m);
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(lo[k], l[k]);
      hi[k] = std::max(hi[k], h[k]);
    }
  });
  if (!(lo[0] <= hi[0]))
    return b;
  for (int k = 0; k < 3; ++k)
  {
    b.min[k] = origin_[k] + lo[k];
    b.max[k] = origin_[k] + hi[k];
  }
  b.empty = false;
  return b;
}

std::size_t PointCloud::columnBytes() const noexcept
{
  std::size_t n = xyz_.bytes() + labels_.bytes() + prediction_.bytes();
  for (const auto& c : columns_)
    n += c.bytes();
  return n;
}

namespace
{
std::string lower(std::string s)
{
  for (auto& ch : s)
    ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

void copyAsClasses(const Column& column, std::uint8_t* out)
{
  column.visit([&](const auto* p) {
    using T = std::remove_const_t<std::remove_pointer_t<decltype(p)>>;
    parallelForBlocks(column.size(), [&](std::size_t b, std::size_t e) {
      if constexpr (std::is_same_v<T, std::uint8_t>)
        std::memcpy(out + b, p + b, e - b); // 255 already means unlabelled
      else
        for (std::size_t i = b; i < e; ++i)
        {
          const double v = static_cast<double>(p[i]);
          const bool ok = v >= 0 && v < 255 && v == std::floor(v);
          out[i] = ok ? static_cast<std::uint8_t>(v) : kUnlabelled;
        }
    });
  });
}
} // namespace

bool isLabelFieldName(const std::string& name) noexcept
{
  const std::string n = lower(name);
  return n == "class" || n == "label" || n == "classification" || n == "scalar_classification" ||
    n == "sem_class" || n == "scalar_class" || n == "scalar_label";
}

bool isPredictionFieldName(const std::string& name) noexcept
{
  const std::string n = lower(name);
  return n == "pred" || n == "prediction" || n == "scalar_pred" || n == "scalar_prediction";
}

void adoptLabelColumns(PointCloud& cloud)
{
  std::string labelName, predName;
  for (const auto& c : cloud.columns())
  {
    if (labelName.empty() && isLabelFieldName(c.name()))
      labelName = c.name();
    else if (predName.empty() && isPredictionFieldName(c.name()))
      predName = c.name();
  }
  if (!labelName.empty())
  {
    Column c = cloud.takeColumn(labelName);
    if (cloud.size())
      copyAsClasses(c, cloud.allocateLabels());
    cloud.setLabelOrigin({ c.name(), c.type() });
  }
  if (!predName.empty())
  {
    Column c = cloud.takeColumn(predName);
    if (cloud.size())
      copyAsClasses(c, cloud.allocatePrediction());
    cloud.setPredictionOrigin({ c.name(), c.type() });
  }
}

} // namespace trestle
