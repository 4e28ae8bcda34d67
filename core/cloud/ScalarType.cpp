#include "core/cloud/ScalarType.h"

#include <array>

namespace trestle
{

std::size_t scalarSize(ScalarType type) noexcept
{
  return visitScalarType(type, [](auto v) { return sizeof(v); });
}

std::string_view scalarTypeName(ScalarType type) noexcept
{
  switch (type)
  {
    case ScalarType::Int8:
      return "char";
    case ScalarType::UInt8:
      return "uchar";
    case ScalarType::Int16:
      return "short";
    case ScalarType::UInt16:
      return "ushort";
    case ScalarType::Int32:
      return "int";
    case ScalarType::UInt32:
      return "uint";
    case ScalarType::Int64:
      return "long";
    case ScalarType::UInt64:
      return "ulong";
    case ScalarType::Float32:
      return "float";
    case ScalarType::Float64:
      return "double";
  }
  return "double";
}

std::optional<ScalarType> parseScalarType(std::string_view name) noexcept
{
  struct Alias
  {
    std::string_view name;
    ScalarType type;
  };
  static constexpr std::array<Alias, 20> kAliases{ {
    { "char", ScalarType::Int8 },
    { "int8", ScalarType::Int8 },
    { "uchar", ScalarType::UInt8 },
    { "uint8", ScalarType::UInt8 },
    { "short", ScalarType::Int16 },
    { "int16", ScalarType::Int16 },
    { "ushort", ScalarType::UInt16 },
    { "uint16", ScalarType::UInt16 },
    { "int", ScalarType::Int32 },
    { "int32", ScalarType::Int32 },
    { "uint", ScalarType::UInt32 },
    { "uint32", ScalarType::UInt32 },
    { "long", ScalarType::Int64 },
    { "int64", ScalarType::Int64 },
    { "ulong", ScalarType::UInt64 },
    { "uint64", ScalarType::UInt64 },
    { "float", ScalarType::Float32 },
    { "float32", ScalarType::Float32 },
    { "double", ScalarType::Float64 },
    { "float64", ScalarType::Float64 },
  } };
  for (const auto& a : kAliases)
    if (a.name == name)
      return a.type;
  return std::nullopt;
}

bool isFloating(ScalarType type) noexcept
{
  return type == ScalarType::Float32 || type == ScalarType::Float64;
}

} // namespace trestle
