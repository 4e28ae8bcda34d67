#pragma once
// One named, typed attribute column of a point cloud (intensity, gps_time, any PLY property).

#include "core/cloud/ScalarType.h"
#include "core/util/Array.h"

#include <cstddef>
#include <stdexcept>
#include <string>

namespace trestle
{

class Column
{
public:
  Column(std::string name, ScalarType type, std::size_t size);

  const std::string& name() const noexcept { return name_; }
  void rename(std::string name) { name_ = std::move(name); }
  ScalarType type() const noexcept { return type_; }
  std::size_t size() const noexcept { return size_; }
  std::size_t bytes() const noexcept { return bytes_.size(); }
  void resize(std::size_t size);

  void* data() noexcept { return bytes_.data(); }
  const void* data() const noexcept { return bytes_.data(); }

  /// Typed access; throws std::logic_error when T is not the column's type.
  template <class T>
  T* as()
  {
    check<T>();
    return reinterpret_cast<T*>(bytes_.data());
  }
  template <class T>
  const T* as() const
  {
    check<T>();
    return reinterpret_cast<const T*>(bytes_.data());
  }

  /// Calls f(ptr) with the column's data as a pointer of its own type.
  template <class F>
  decltype(auto) visit(F&& f)
  {
    return visitScalarType(type_, [&](auto v) { return f(reinterpret_cast<decltype(v)*>(bytes_.data())); });
  }
  template <class F>
  decltype(auto) visit(F&& f) const
  {
    return visitScalarType(
      type_, [&](auto v) { return f(reinterpret_cast<const decltype(v)*>(bytes_.data())); });
  }

  /// Value i converted to double (slow path: reports, tests, colour maps).
  double get(std::size_t i) const;
  /// Stores v at i, converted (and for integers rounded and clamped) to the column's type.
  void set(std::size_t i, double v);
  /// Minimum and maximum over finite values; {NaN, NaN} when there are none.
  std::pair<double, double> range() const;

private:
  template <class T>
  void check() const
  {
    if (scalarTypeOf<T>() != type_)
      throw std::logic_error("column '" + name_ + "' is " + std::string(scalarTypeName(type_)));
  }

  std::string name_;
  ScalarType type_;
  std::size_t size_;
  Array<std::byte> bytes_;
};

} // namespace trestle
