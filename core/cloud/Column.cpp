#include "core/cloud/Column.h"

#include "core/util/Parallel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>

namespace trestle
{

Column::Column(std::string name, ScalarType type, std::size_t size)
  : name_(std::move(name))
  , type_(type)
  , size_(size)
  , bytes_(size * scalarSize(type))
{
}

void Column::resize(std::size_t size)
{
  bytes_.resize(size * scalarSize(type_));
  size_ = size;
}

double Column::get(std::size_t i) const
{
  return visit([i](const auto* p) { return static_cast<double>(p[i]); });
}

void Column::set(std::size_t i, double v)
{
  visit([i, v](auto* p) {
    using T = std::remove_pointer_t<decltype(p)>;
    if constexpr (std::is_floating_point_v<T>)
      p[i] = static_cast<T>(v);
    else
    {
      if (std::isnan(v))
        p[i] = T{};
      else
      {
        double r = std::round(v);
        r = std::clamp(r, static_cast<double>(std::numeric_limits<T>::lowest()),
          static_cast<double>(std::numeric_limits<T>::max()));
        p[i] = static_cast<T>(r);
      }
    }
  });
}

std::pair<double, double> Column::range() const
{
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  std::mutex m;
  visit([&](const auto* p) {
    parallelForBlocks(size_, [&](std::size_t b, std::size_t e) {
      double l = std::numeric_limits<double>::infinity(), h = -l;
      for (std::size_t i = b; i < e; ++i)
      {
        double v = static_cast<double>(p[i]);
        if (std::isfinite(v))
        {
          l = std::min(l, v);
          h = std::max(h, v);
        }
      }
      std::lock_guard<std::mutex> lock(m);
      lo = std::min(lo, l);
      hi = std::max(hi, h);
    });
  });
  if (lo > hi)
    return { std::nan(""), std::nan("") };
  return { lo, hi };
}

} // namespace trestle
