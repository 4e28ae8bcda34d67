#include "core/io/LasHeader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace trestle::las
{
namespace
{
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "LAS is little endian; so is the host");

template<class T>
T load(const std::uint8_t* p) noexcept
{
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

template<class T>
void store(std::uint8_t* p, T v) noexcept
{
  std::memcpy(p, &v, sizeof v);
}

/// A fixed-width, NUL-padded character field, without the padding.
std::string fixedString(const std::uint8_t* p, std::size_t width)
{
  std::size_t n = 0;
  while (n < width && p[n] != 0)
    ++n;
  std::string s(reinterpret_cast<const char*>(p), n);
  while (!s.empty() && s.back() == ' ')
    s.pop_back();
  return s;
}

/// `p` points into a zero-filled buffer, so the padding is already there.
void storeFixedString(std::uint8_t* p, std::size_t width, const std::string& s)
{
  std::memcpy(p, s.data(), std::min(width, s.size()));
}

std::string number(double v)
{
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
} // namespace

std::size_t standardRecordLength(int pointFormat) noexcept
{
  static constexpr std::size_t kLengths[] = { 20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67 };
  if (pointFormat < 0 || pointFormat > 10)
    return 0;
  return kLengths[pointFormat];
}

Header parseHeader(const std::uint8_t* b, std::size_t available, std::uint64_t fileSize)
{
  if (available < kHeaderSize12 || fileSize < kHeaderSize12)
    throw Invalid("is too short for a LAS header (" + std::to_string(fileSize) +
                  " bytes; a LAS header alone takes 227)");
  if (std::memcmp(b, "LASF", 4) != 0)
    throw Invalid("does not start with the LAS signature \"LASF\"");
  Header h;
  h.fileSourceId = load<std::uint16_t>(b + 4);
  h.globalEncoding = load<std::uint16_t>(b + 6);
  std::memcpy(h.guid.data(), b + 8, 16);
  h.versionMajor = b[24];
  h.versionMinor = b[25];
  h.systemIdentifier = fixedString(b + 26, 32);
  h.generatingSoftware = fixedString(b + 58, 32);
  h.creationDay = load<std::uint16_t>(b + 90);
  h.creationYear = load<std::uint16_t>(b + 92);
  h.headerSize = load<std::uint16_t>(b + 94);
  h.pointDataOffset = load<std::uint32_t>(b + 96);
  h.vlrCount = load<std::uint32_t>(b + 100);
  h.pointFormatByte = b[104];
  h.recordLength = load<std::uint16_t>(b + 105);
  const std::uint32_t legacyCount = load<std::uint32_t>(b + 107);
  for (int i = 0; i < 5; ++i)
    h.pointsByReturn[i] = load<std::uint32_t>(b + 111 + 4 * i);
  for (int k = 0; k < 3; ++k)
  {
    h.scale[k] = load<double>(b + 131 + 8 * k);
    h.offset[k] = load<double>(b + 155 + 8 * k);
    h.max[k] = load<double>(b + 179 + 16 * k);
    h.min[k] = load<double>(b + 187 + 16 * k);
  }

  const std::string version =
    std::to_string(int(h.versionMajor)) + "." + std::to_string(int(h.versionMinor));
  if (h.versionMajor != 1 || h.versionMinor > 4)
    throw Invalid("is LAS version " + version + "; only LAS 1.0 to 1.4 can be read");
  const std::size_t minimumHeader =
    h.versionMinor >= 4 ? kHeaderSize14 : (h.versionMinor == 3 ? kHeaderSize13 : kHeaderSize12);
  if (h.headerSize < minimumHeader)
    throw Invalid("has a header size of " + std::to_string(h.headerSize) +
                  " bytes, less than the " + std::to_string(minimumHeader) + " that LAS " +
                  version + " requires");
  if (h.headerSize > fileSize)
    throw Invalid("has a header size of " + std::to_string(h.headerSize) +
                  " bytes, more than the whole file (" + std::to_string(fileSize) + " bytes)");
  if (h.pointDataOffset < h.headerSize || h.pointDataOffset > fileSize)
    throw Invalid("has an offset to point data of " + std::to_string(h.pointDataOffset) +
                  " bytes, outside the file (header " + std::to_string(h.headerSize) +
                  " bytes, file " + std::to_string(fileSize) + " bytes)");

  h.pointCount = legacyCount;
  if (h.versionMinor >= 3)
    h.waveformDataStart = load<std::uint64_t>(b + 227);
  if (h.versionMinor >= 4)
  {
    if (available < kHeaderSize14)
      throw Invalid("is too short for a LAS 1.4 header");
    h.evlrStart = load<std::uint64_t>(b + 235);
    h.evlrCount = load<std::uint32_t>(b + 243);
    const std::uint64_t count64 = load<std::uint64_t>(b + 247);
    // LAS 1.4 writers set the 64-bit count; the legacy one is 0 for formats 6-10 or big files.
    if (count64 != 0)
      h.pointCount = count64;
    for (int i = 0; i < 15; ++i)
      h.pointsByReturn[i] = load<std::uint64_t>(b + 255 + 8 * i);
  }

  const int format = h.pointFormat();
  const std::size_t standard = standardRecordLength(format);
  if (standard == 0)
    throw Invalid("has point data format " + std::to_string(format) +
                  ", which does not exist (LAS defines formats 0 to 10)");
  if (h.recordLength < standard)
    throw Invalid("declares point records of " + std::to_string(h.recordLength) +
                  " bytes, shorter than the " + std::to_string(standard) +
                  " bytes of point format " + std::to_string(format));
  for (int k = 0; k < 3; ++k)
  {
    if (!std::isfinite(h.scale[k]) || h.scale[k] == 0)
      throw Invalid("has an invalid coordinate scale factor (" + number(h.scale[k]) + ")");
    if (!std::isfinite(h.offset[k]))
      throw Invalid("has an invalid coordinate offset (" + number(h.offset[k]) + ")");
  }
  if (h.compressed())
    return h; // LAZ: the chunk table, not the record length, says where the points end
  const std::uint64_t pointBytesAvailable = fileSize - h.pointDataOffset;
  // Overflow-safe form of pointCount * recordLength > available.
  if (h.pointCount > pointBytesAvailable / h.recordLength)
    throw Invalid("claims " + std::to_string(h.pointCount) + " points of " +
                  std::to_string(h.recordLength) + " bytes, but holds only " +
                  std::to_string(pointBytesAvailable / h.recordLength) +
                  " (the file is truncated or its header is wrong)");
  return h;
}

std::vector<std::uint8_t> serializeHeader(const Header& h)
{
  std::vector<std::uint8_t> out(std::max<std::size_t>(h.headerSize, kHeaderSize12), 0);
  std::uint8_t* b = out.data();
  std::memcpy(b, "LASF", 4);
  store<std::uint16_t>(b + 4, h.fileSourceId);
  store<std::uint16_t>(b + 6, h.globalEncoding);
  std::memcpy(b + 8, h.guid.data(), 16);
  b[24] = h.versionMajor;
  b[25] = h.versionMinor;
  storeFixedString(b + 26, 32, h.systemIdentifier);
  storeFixedString(b + 58, 32, h.generatingSoftware);
  store<std::uint16_t>(b + 90, h.creationDay);
  store<std::uint16_t>(b + 92, h.creationYear);
  store<std::uint16_t>(b + 94, h.headerSize);
  store<std::uint32_t>(b + 96, h.pointDataOffset);
  store<std::uint32_t>(b + 100, h.vlrCount);
  b[104] = h.pointFormatByte;
  store<std::uint16_t>(b + 105, h.recordLength);
  // Formats 6-10 must leave the legacy fields 0; so must files with more than 2^32 - 1 points.
  const bool legacyFits = h.pointFormat() < 6 && h.pointCount <= 0xffffffffu;
  store<std::uint32_t>(b + 107, legacyFits ? static_cast<std::uint32_t>(h.pointCount) : 0u);
  for (int i = 0; i < 5; ++i)
    store<std::uint32_t>(b + 111 + 4 * i,
                         legacyFits ? static_cast<std::uint32_t>(
                                        std::min<std::uint64_t>(h.pointsByReturn[i], 0xffffffffu))
                                    : 0u);
  for (int k = 0; k < 3; ++k)
  {
    store<double>(b + 131 + 8 * k, h.scale[k]);
    store<double>(b + 155 + 8 * k, h.offset[k]);
    store<double>(b + 179 + 16 * k, h.max[k]);
    store<double>(b + 187 + 16 * k, h.min[k]);
  }
  if (h.headerSize >= kHeaderSize13)
    store<std::uint64_t>(b + 227, h.waveformDataStart);
  if (h.headerSize >= kHeaderSize14)
  {
    store<std::uint64_t>(b + 235, h.evlrStart);
    store<std::uint32_t>(b + 243, h.evlrCount);
    store<std::uint64_t>(b + 247, h.pointCount);
    for (int i = 0; i < 15; ++i)
      store<std::uint64_t>(b + 255 + 8 * i, h.pointsByReturn[i]);
  }
  return out;
}

std::optional<ScalarType> ExtraBytesDescriptor::elementType() const
{
  if (dataType == 0 || dataType > 30)
    return std::nullopt;
  static constexpr ScalarType kTypes[] = { ScalarType::UInt8,   ScalarType::Int8,
                                           ScalarType::UInt16,  ScalarType::Int16,
                                           ScalarType::UInt32,  ScalarType::Int32,
                                           ScalarType::UInt64,  ScalarType::Int64,
                                           ScalarType::Float32, ScalarType::Float64 };
  return kTypes[(dataType - 1) % 10];
}

int ExtraBytesDescriptor::elementCount() const
{
  if (dataType == 0)
    return options;
  return 1 + (dataType - 1) / 10;
}

std::size_t ExtraBytesDescriptor::bytes() const
{
  if (auto t = elementType())
    return scalarSize(*t) * static_cast<std::size_t>(elementCount());
  return options;
}

std::vector<ExtraBytesDescriptor> parseExtraBytes(const std::vector<std::uint8_t>& payload)
{
  if (payload.size() % kExtraBytesDescriptorSize != 0)
    throw Invalid("has an extra-bytes record of " + std::to_string(payload.size()) +
                  " bytes, not a whole number of 192-byte descriptors");
  std::vector<ExtraBytesDescriptor> list;
  for (std::size_t at = 0; at < payload.size(); at += kExtraBytesDescriptorSize)
  {
    const std::uint8_t* d = payload.data() + at;
    ExtraBytesDescriptor e;
    e.dataType = d[2];
    e.options = d[3];
    e.name = fixedString(d + 4, 32);
    e.description = fixedString(d + 160, 32);
    if (e.dataType > 30)
      throw Invalid("declares an extra-bytes attribute '" + e.name + "' of unknown data type " +
                    std::to_string(int(e.dataType)));
    if (e.dataType != 0)
    {
      for (int k = 0; k < 3; ++k)
      {
        if (e.options & 0x08)
          e.scale[k] = load<double>(d + 112 + 8 * k);
        if (e.options & 0x10)
          e.offset[k] = load<double>(d + 136 + 8 * k);
      }
    }
    if (e.bytes() == 0)
      continue; // an undocumented entry of zero bytes holds nothing
    list.push_back(std::move(e));
  }
  return list;
}

std::vector<std::uint8_t> serializeExtraBytes(const std::vector<ExtraBytesDescriptor>& list)
{
  std::vector<std::uint8_t> out(list.size() * kExtraBytesDescriptorSize, 0);
  if (list.empty())
    return out;
  for (std::size_t i = 0; i < list.size(); ++i)
  {
    std::uint8_t* d = out.data() + i * kExtraBytesDescriptorSize;
    const auto& e = list[i];
    d[2] = e.dataType;
    d[3] = e.options;
    storeFixedString(d + 4, 32, e.name);
    for (int k = 0; k < 3; ++k)
    {
      store<double>(d + 112 + 8 * k, (e.options & 0x08) ? e.scale[k] : 0.0);
      store<double>(d + 136 + 8 * k, (e.options & 0x10) ? e.offset[k] : 0.0);
    }
    storeFixedString(d + 160, 32, e.description);
  }
  return out;
}

std::uint8_t extraBytesTypeCode(ScalarType type) noexcept
{
  switch (type)
  {
    case ScalarType::UInt8:
      return 1;
    case ScalarType::Int8:
      return 2;
    case ScalarType::UInt16:
      return 3;
    case ScalarType::Int16:
      return 4;
    case ScalarType::UInt32:
      return 5;
    case ScalarType::Int32:
      return 6;
    case ScalarType::UInt64:
      return 7;
    case ScalarType::Int64:
      return 8;
    case ScalarType::Float32:
      return 9;
    case ScalarType::Float64:
      return 10;
  }
  return 10;
}

std::string toHex(const std::uint8_t* data, std::size_t n)
{
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out(2 * n, '0');
  for (std::size_t i = 0; i < n; ++i)
  {
    out[2 * i] = kDigits[data[i] >> 4];
    out[2 * i + 1] = kDigits[data[i] & 15];
  }
  return out;
}

std::optional<std::vector<std::uint8_t>> fromHex(const std::string& hex)
{
  if (hex.size() % 2 != 0)
    return std::nullopt;
  auto digit = [](char c) -> int
  {
    if (c >= '0' && c <= '9')
      return c - '0';
    if (c >= 'a' && c <= 'f')
      return c - 'a' + 10;
    if (c >= 'A' && c <= 'F')
      return c - 'A' + 10;
    return -1;
  };
  std::vector<std::uint8_t> out(hex.size() / 2);
  for (std::size_t i = 0; i < out.size(); ++i)
  {
    const int hi = digit(hex[2 * i]), lo = digit(hex[2 * i + 1]);
    if (hi < 0 || lo < 0)
      return std::nullopt;
    out[i] = static_cast<std::uint8_t>(hi * 16 + lo);
  }
  return out;
}

std::vector<std::uint8_t> serializeVlr(const Vlr& vlr)
{
  std::vector<std::uint8_t> out(kVlrHeaderSize + vlr.payload.size(), 0);
  std::uint8_t* b = out.data();
  storeFixedString(b + 2, 16, vlr.userId);
  store<std::uint16_t>(b + 18, vlr.recordId);
  store<std::uint16_t>(b + 20, static_cast<std::uint16_t>(vlr.payload.size()));
  storeFixedString(b + 22, 32, vlr.description);
  if (!vlr.payload.empty())
    std::memcpy(b + kVlrHeaderSize, vlr.payload.data(), vlr.payload.size());
  return out;
}

} // namespace trestle::las
