#include "core/io/LasRecordLayout.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

namespace trestle::las
{
namespace
{
RecordField value(const char* name, ScalarType type, std::uint16_t offset)
{
  return RecordField{ name, type, offset, false, 0, 0xff };
}

RecordField bits(const char* name, std::uint16_t offset, std::uint8_t shift, std::uint8_t mask)
{
  return RecordField{ name, ScalarType::UInt8, offset, true, shift, mask };
}

void addRgb(std::vector<RecordField>& f, std::uint16_t at)
{
  f.push_back(value("red", ScalarType::UInt16, at));
  f.push_back(value("green", ScalarType::UInt16, at + 2));
  f.push_back(value("blue", ScalarType::UInt16, at + 4));
}

/// The 29-byte waveform packet of formats 4, 5, 9 and 10.
void addWavePacket(std::vector<RecordField>& f, std::uint16_t at)
{
  f.push_back(value("wave_packet_descriptor_index", ScalarType::UInt8, at));
  f.push_back(value("wave_packet_offset", ScalarType::UInt64, at + 1));
  f.push_back(value("wave_packet_size", ScalarType::UInt32, at + 9));
  f.push_back(value("wave_return_point", ScalarType::Float32, at + 13));
  f.push_back(value("wave_dx", ScalarType::Float32, at + 17));
  f.push_back(value("wave_dy", ScalarType::Float32, at + 21));
  f.push_back(value("wave_dz", ScalarType::Float32, at + 25));
}

template<class T>
T loadAt(const std::uint8_t* p) noexcept
{
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

/// Converts to D with rounding and clamping (NaN becomes 0): what a LAS field can hold.
template<class D, class S>
D convertClamped(S s, double factor) noexcept
{
  if constexpr (std::is_same_v<D, S>)
  {
    if (factor == 1.0)
      return s;
  }
  double v = static_cast<double>(s) * factor;
  if constexpr (std::is_floating_point_v<D>)
    return static_cast<D>(v);
  else
  {
    if (!(v == v))
      return D{};
    v = std::round(v);
    v = std::clamp(v,
                   static_cast<double>(std::numeric_limits<D>::lowest()),
                   static_cast<double>(std::numeric_limits<D>::max()));
    return static_cast<D>(v);
  }
}
} // namespace

std::vector<RecordField> standardFields(int format)
{
  std::vector<RecordField> f;
  if (format < 0 || format > 10)
    return f;
  f.push_back(value("intensity", ScalarType::UInt16, 12));
  if (format <= 5)
  {
    f.push_back(bits("return_number", 14, 0, 0x07));
    f.push_back(bits("number_of_returns", 14, 3, 0x07));
    f.push_back(bits("scan_direction_flag", 14, 6, 0x01));
    f.push_back(bits("edge_of_flight_line", 14, 7, 0x01));
    f.push_back(bits("classification", 15, 0, 0x1f));
    // synthetic, key-point, withheld: the same bit order as formats 6-10 use.
    f.push_back(bits("classification_flags", 15, 5, 0x07));
    f.push_back(value("scan_angle_rank", ScalarType::Int8, 16));
    f.push_back(value("user_data", ScalarType::UInt8, 17));
    f.push_back(value("point_source_id", ScalarType::UInt16, 18));
    const bool gps = format == 1 || format >= 3;
    if (gps)
      f.push_back(value("gps_time", ScalarType::Float64, 20));
    const std::uint16_t afterGps = gps ? 28 : 20;
    if (format == 2 || format == 3 || format == 5)
      addRgb(f, afterGps);
    if (format == 4)
      addWavePacket(f, 28);
    if (format == 5)
      addWavePacket(f, 34);
    return f;
  }
  f.push_back(bits("return_number", 14, 0, 0x0f));
  f.push_back(bits("number_of_returns", 14, 4, 0x0f));
  f.push_back(bits("classification_flags", 15, 0, 0x0f));
  f.push_back(bits("scanner_channel", 15, 4, 0x03));
  f.push_back(bits("scan_direction_flag", 15, 6, 0x01));
  f.push_back(bits("edge_of_flight_line", 15, 7, 0x01));
  f.push_back(value("classification", ScalarType::UInt8, 16));
  f.push_back(value("user_data", ScalarType::UInt8, 17));
  f.push_back(value("scan_angle", ScalarType::Int16, 18));
  f.push_back(value("point_source_id", ScalarType::UInt16, 20));
  f.push_back(value("gps_time", ScalarType::Float64, 22));
  if (format == 7 || format == 8 || format == 10)
    addRgb(f, 30);
  if (format == 8 || format == 10)
    f.push_back(value("nir", ScalarType::UInt16, 36));
  if (format == 9)
    addWavePacket(f, 30);
  if (format == 10)
    addWavePacket(f, 38);
  return f;
}

void decodeRecords(const std::uint8_t* records,
                   std::size_t count,
                   std::size_t stride,
                   std::size_t first,
                   const CoordinateMapping& m,
                   float* xyz,
                   const std::vector<DecodeTarget>& targets)
{
  float* out = xyz + 3 * first;
  const double sx = m.scale[0], sy = m.scale[1], sz = m.scale[2];
  const double tx = m.shift[0], ty = m.shift[1], tz = m.shift[2];
  for (std::size_t i = 0; i < count; ++i)
  {
    const std::uint8_t* r = records + i * stride;
    out[3 * i + 0] = static_cast<float>(loadAt<std::int32_t>(r + 0) * sx + tx);
    out[3 * i + 1] = static_cast<float>(loadAt<std::int32_t>(r + 4) * sy + ty);
    out[3 * i + 2] = static_cast<float>(loadAt<std::int32_t>(r + 8) * sz + tz);
  }
  for (const auto& t : targets)
  {
    const std::uint8_t* src = records + t.field.offset;
    if (t.field.bits)
    {
      auto* d = static_cast<std::uint8_t*>(t.out) + first;
      const unsigned shift = t.field.shift, mask = t.field.mask;
      for (std::size_t i = 0; i < count; ++i)
        d[i] = static_cast<std::uint8_t>((src[i * stride] >> shift) & mask);
      continue;
    }
    visitScalarType(t.field.type,
                    [&](auto tag)
                    {
                      using T = decltype(tag);
                      T* d = static_cast<T*>(t.out) + first;
                      for (std::size_t i = 0; i < count; ++i)
                        d[i] = loadAt<T>(src + i * stride);
                    });
  }
}

void encodeRecords(std::uint8_t* records,
                   std::size_t count,
                   std::size_t stride,
                   std::size_t first,
                   const CoordinateMapping& m,
                   const float* xyz,
                   const std::vector<EncodeSource>& sources)
{
  const float* in = xyz + 3 * first;
  for (std::size_t i = 0; i < count; ++i)
  {
    std::uint8_t* r = records + i * stride;
    for (int k = 0; k < 3; ++k)
    {
      const double v = std::round((static_cast<double>(in[3 * i + k]) - m.shift[k]) / m.scale[k]);
      const auto q = static_cast<std::int32_t>(v);
      std::memcpy(r + 4 * k, &q, 4);
    }
  }
  for (const auto& s : sources)
  {
    std::uint8_t* dst = records + s.field.offset;
    visitScalarType(s.type,
                    [&](auto srcTag)
                    {
                      using S = decltype(srcTag);
                      const S* src = static_cast<const S*>(s.data) + first;
                      if (s.field.bits)
                      {
                        const double mask = s.field.mask;
                        for (std::size_t i = 0; i < count; ++i)
                        {
                          double v = static_cast<double>(src[i]) * s.factor;
                          v = (v == v) ? std::clamp(std::round(v), 0.0, mask) : 0.0;
                          dst[i * stride] |=
                            static_cast<std::uint8_t>(static_cast<unsigned>(v) << s.field.shift);
                        }
                        return;
                      }
                      visitScalarType(s.field.type,
                                      [&](auto dstTag)
                                      {
                                        using D = decltype(dstTag);
                                        for (std::size_t i = 0; i < count; ++i)
                                        {
                                          const D v = convertClamped<D>(src[i], s.factor);
                                          std::memcpy(dst + i * stride, &v, sizeof v);
                                        }
                                      });
                    });
  }
}

} // namespace trestle::las
