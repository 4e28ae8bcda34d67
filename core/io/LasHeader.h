#pragma once
// The LAS public header block, variable-length records and extra-bytes descriptors (LAS 1.0-1.4):
// parsing with the checks a hostile or damaged file needs, and serialising for the writer.
// Internal to core/io: the readers and writers of LasIO.cpp are its only users.

#include "core/cloud/ScalarType.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace trestle::las
{

inline constexpr std::size_t kHeaderSize12 = 227; ///< LAS 1.0-1.2
inline constexpr std::size_t kHeaderSize13 = 235;
inline constexpr std::size_t kHeaderSize14 = 375;
inline constexpr std::size_t kVlrHeaderSize = 54;
inline constexpr std::size_t kEvlrHeaderSize = 60;
inline constexpr std::size_t kExtraBytesDescriptorSize = 192;
inline constexpr const char* kSpecUserId = "LASF_Spec";
inline constexpr std::uint16_t kExtraBytesRecordId = 4;

struct Header
{
  std::uint8_t versionMajor = 1;
  std::uint8_t versionMinor = 2;
  std::uint16_t fileSourceId = 0;
  std::uint16_t globalEncoding = 0;
  std::array<std::uint8_t, 16> guid{};
  std::string systemIdentifier;
  std::string generatingSoftware;
  std::uint16_t creationDay = 0;
  std::uint16_t creationYear = 0;
  std::uint16_t headerSize = 0;
  std::uint32_t pointDataOffset = 0;
  std::uint32_t vlrCount = 0;
  std::uint8_t pointFormatByte = 0; ///< as stored: bits 7/6 mark LAZ compression
  std::uint16_t recordLength = 0;
  std::uint64_t pointCount = 0; ///< the 64-bit count of LAS 1.4 when it is set, else the legacy one
  std::array<std::uint64_t, 15> pointsByReturn{};
  std::array<double, 3> scale{ 0.001, 0.001, 0.001 };
  std::array<double, 3> offset{ 0, 0, 0 };
  std::array<double, 3> min{ 0, 0, 0 };
  std::array<double, 3> max{ 0, 0, 0 };
  std::uint64_t waveformDataStart = 0;
  std::uint64_t evlrStart = 0;
  std::uint32_t evlrCount = 0;

  int pointFormat() const noexcept { return pointFormatByte & 0x3f; }
  bool compressed() const noexcept { return (pointFormatByte & 0xc0) != 0; }
};

/// One variable-length record (or extended one) with its payload.
struct Vlr
{
  std::string userId;
  std::uint16_t recordId = 0;
  std::string description;
  std::vector<std::uint8_t> payload;
};

/// One attribute declared by the LAS 1.4 extra-bytes VLR.
struct ExtraBytesDescriptor
{
  std::uint8_t dataType = 0; ///< 0 undocumented, 1-10 scalar, 11-30 arrays of 2 or 3
  std::uint8_t options = 0;  ///< bit 3: scale valid, bit 4: offset valid
  std::string name;
  std::string description;
  std::array<double, 3> scale{ 1, 1, 1 };
  std::array<double, 3> offset{ 0, 0, 0 };

  /// Element type, or nullopt for undocumented bytes (data type 0).
  std::optional<ScalarType> elementType() const;
  /// 1, 2 or 3; for undocumented bytes the byte count (kept in `options`).
  int elementCount() const;
  std::size_t bytes() const;
};

/// Standard record size of a point format (0-10), or 0 when the format does not exist.
std::size_t standardRecordLength(int pointFormat) noexcept;

/// Parses and checks the public header; `fileSize` bounds every offset. Throws las::Invalid.
Header parseHeader(const std::uint8_t* bytes, std::size_t available, std::uint64_t fileSize);
/// The header bytes for `header` (its headerSize decides 1.2 or 1.4 layout).
std::vector<std::uint8_t> serializeHeader(const Header& header);

/// Reads the descriptors of an extra-bytes VLR payload. Throws las::Invalid on a malformed one.
std::vector<ExtraBytesDescriptor> parseExtraBytes(const std::vector<std::uint8_t>& payload);
std::vector<std::uint8_t> serializeExtraBytes(const std::vector<ExtraBytesDescriptor>& list);
/// The extra-bytes data type code (1-10) for a column type.
std::uint8_t extraBytesTypeCode(ScalarType type) noexcept;

/// Payload bytes as lowercase hex (VLRs carried through metadata) and back; nullopt on bad hex.
std::string toHex(const std::uint8_t* data, std::size_t n);
std::optional<std::vector<std::uint8_t>> fromHex(const std::string& hex);

/// Serialises one VLR (54-byte header + payload).
std::vector<std::uint8_t> serializeVlr(const Vlr& vlr);

/// A problem with the file's structure; LasIO turns it into a FileError naming the file.
class Invalid : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

} // namespace trestle::las
