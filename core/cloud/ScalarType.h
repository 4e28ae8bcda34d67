#pragma once
// The value types an attribute column can hold: the PLY scalar types plus 64-bit integers
// (LAS extra bytes, PCD).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace trestle
{

enum class ScalarType : std::uint8_t
{
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Int64,
  UInt64,
  Float32,
  Float64
};

std::size_t scalarSize(ScalarType type) noexcept;
/// PLY-style name: char uchar short ushort int uint long ulong float double.
std::string_view scalarTypeName(ScalarType type) noexcept;
/// Parses PLY names and their sized aliases (int8, uint8, ... float32, float64).
std::optional<ScalarType> parseScalarType(std::string_view name) noexcept;
bool isFloating(ScalarType type) noexcept;

template <class T>
constexpr ScalarType scalarTypeOf();
template <>
constexpr ScalarType scalarTypeOf<std::int8_t>() { return ScalarType::Int8; }
template <>
constexpr ScalarType scalarTypeOf<std::uint8_t>() { return ScalarType::UInt8; }
template <>
constexpr ScalarType scalarTypeOf<std::int16_t>() { return ScalarType::Int16; }
template <>
constexpr ScalarType scalarTypeOf<std::uint16_t>() { return ScalarType::UInt16; }
template <>
constexpr ScalarType scalarTypeOf<std::int32_t>() { return ScalarType::Int32; }
template <>
constexpr ScalarType scalarTypeOf<std::uint32_t>() { return ScalarType::UInt32; }
template <>
constexpr ScalarType scalarTypeOf<std::int64_t>() { return ScalarType::Int64; }
template <>
constexpr ScalarType scalarTypeOf<std::uint64_t>() { return ScalarType::UInt64; }
template <>
constexpr ScalarType scalarTypeOf<float>() { return ScalarType::Float32; }
template <>
constexpr ScalarType scalarTypeOf<double>() { return ScalarType::Float64; }

/// Calls f(T{}) with a value of the C++ type that `type` names; returns what f returns.
template <class F>
decltype(auto) visitScalarType(ScalarType type, F&& f)
{
  switch (type)
  {
    case ScalarType::Int8:
      return f(std::int8_t{});
    case ScalarType::UInt8:
      return f(std::uint8_t{});
    case ScalarType::Int16:
      return f(std::int16_t{});
    case ScalarType::UInt16:
      return f(std::uint16_t{});
    case ScalarType::Int32:
      return f(std::int32_t{});
    case ScalarType::UInt32:
      return f(std::uint32_t{});
    case ScalarType::Int64:
      return f(std::int64_t{});
    case ScalarType::UInt64:
      return f(std::uint64_t{});
    case ScalarType::Float32:
      return f(float{});
    case ScalarType::Float64:
      break;
  }
  return f(double{});
}

} // namespace trestle
