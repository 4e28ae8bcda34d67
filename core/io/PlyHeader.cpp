#include "core/io/PlyHeader.h"

#include "core/io/ByteSource.h"
#include "core/util/Error.h"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <string_view>

namespace trestle
{
namespace
{
constexpr std::size_t kFirstHeaderRead = 64 << 10;
constexpr std::size_t kMaxHeaderBytes = 16 << 20;

std::vector<std::string_view> splitWords(std::string_view line)
{
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size())
  {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t'))
      ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t')
      ++j;
    if (j > i)
      words.push_back(line.substr(i, j - i));
    i = j;
  }
  return words;
}

/// The text after the first word, without its leading blank (comments keep their spacing).
std::string restOfLine(std::string_view line, std::string_view keyword)
{
  std::string_view rest = line.substr(std::min(line.size(), keyword.size()));
  if (!rest.empty() && (rest.front() == ' ' || rest.front() == '\t'))
    rest.remove_prefix(1);
  return std::string(rest);
}
} // namespace

bool PlyElement::hasLists() const noexcept
{
  return std::any_of(
    properties.begin(), properties.end(), [](const PlyProperty& p) { return p.isList; });
}

std::size_t PlyElement::stride() const noexcept
{
  std::size_t s = 0;
  for (const auto& p : properties)
    s += scalarSize(p.type);
  return s;
}

const char* plyEncodingName(PlyEncoding encoding) noexcept
{
  switch (encoding)
  {
    case PlyEncoding::Ascii:
      return "ascii";
    case PlyEncoding::BinaryBigEndian:
      return "binary_big_endian";
    case PlyEncoding::BinaryLittleEndian:
      break;
  }
  return "binary_little_endian";
}

namespace
{

/// The header's text, up to and including its end_header line (read further only for headers
/// with very many comments).
std::string_view headerText(ByteSource& source)
{
  const std::string& name = source.name();
  std::size_t want = kFirstHeaderRead;
  for (;;)
  {
    std::size_t got = want;
    const char* p = source.view(0, got);
    const std::string_view text(p, got);
    if (text.size() < 4 || text.substr(0, 3) != "ply" || (text[3] != '\n' && text[3] != '\r'))
      throw FileError(name, got == 0 ? "is empty" : "is not a PLY file (it does not start with 'ply')");
    std::size_t at = 0;
    while ((at = text.find("end_header", at)) != std::string_view::npos)
    {
      if (text[at - 1] == '\n')
      {
        const std::size_t eol = text.find('\n', at);
        if (eol != std::string_view::npos)
          return text.substr(0, eol + 1);
      }
      at += 10;
    }
    if (got < want || want >= kMaxHeaderBytes)
      throw FileError(name, "PLY header has no end_header line (truncated or not a PLY file)");
    want *= 4;
  }
}

/// "format <encoding> 1.0"
PlyEncoding parseFormat(const std::vector<std::string_view>& words, const std::string& where,
  const std::string& name)
{
  if (words.size() != 3)
    throw FileError(name, where + "expected 'format <encoding> 1.0'");
  PlyEncoding encoding;
  if (words[1] == "ascii")
    encoding = PlyEncoding::Ascii;
  else if (words[1] == "binary_little_endian")
    encoding = PlyEncoding::BinaryLittleEndian;
  else if (words[1] == "binary_big_endian")
    encoding = PlyEncoding::BinaryBigEndian;
  else
    throw FileError(name, where + "unknown PLY encoding '" + std::string(words[1]) + "'");
  if (words[2].substr(0, 1) != "1")
    throw FileError(name, where + "unsupported PLY version '" + std::string(words[2]) + "'");
  return encoding;
}

/// "element <name> <count>"
PlyElement parseElement(const std::vector<std::string_view>& words, const std::string& where,
  const std::string& name)
{
  if (words.size() != 3)
    throw FileError(name, where + "expected 'element <name> <count>'");
  PlyElement e;
  e.name = std::string(words[1]);
  const auto* b = words[2].data();
  const auto* en = b + words[2].size();
  auto [ptr, ec] = std::from_chars(b, en, e.count);
  if (ec != std::errc() || ptr != en)
    throw FileError(name, where + "invalid count '" + std::string(words[2]) + "' for element '" +
      e.name + "'");
  return e;
}

/// "property <type> <name>" or "property list <count type> <item type> <name>", added to the
/// last element (a name appears once per element).
void addProperty(PlyHeader& header, const std::vector<std::string_view>& words,
  const std::string& where, const std::string& name)
{
  if (header.elements.empty())
    throw FileError(name, where + "property before any element");
  PlyProperty p;
  auto typeOf = [&](std::string_view t) {
    auto type = parseScalarType(t);
    if (!type)
      throw FileError(name, where + "unknown property type '" + std::string(t) + "'");
    return *type;
  };
  if (words.size() >= 2 && words[1] == "list")
  {
    if (words.size() != 5)
      throw FileError(name, where + "expected 'property list <count type> <item type> <name>'");
    p.isList = true;
    p.countType = typeOf(words[2]);
    if (isFloating(p.countType))
      throw FileError(name, where + "list count type must be an integer type");
    p.type = typeOf(words[3]);
    p.name = std::string(words[4]);
  }
  else
  {
    if (words.size() != 3)
      throw FileError(name, where + "expected 'property <type> <name>'");
    p.type = typeOf(words[1]);
    p.name = std::string(words[2]);
  }
  auto& props = header.elements.back().properties;
  if (std::any_of(props.begin(), props.end(), [&](const PlyProperty& q) { return q.name == p.name; }))
    throw FileError(name, where + "property '" + p.name + "' appears twice in element '" +
      header.elements.back().name + "'");
  props.push_back(std::move(p));
}

} // namespace

PlyHeader parsePlyHeader(ByteSource& source)
{
  const std::string& name = source.name();
  const std::string_view text = headerText(source);
  PlyHeader header;
  header.bodyOffset = text.size();
  bool haveFormat = false;
  std::size_t lineNumber = 0;
  std::size_t pos = 0;
  bool ended = false;
  while (pos < text.size() && !ended)
  {
    const std::size_t eol = text.find('\n', pos);
    std::string_view line = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++lineNumber;
    if (!line.empty() && line.back() == '\r')
      line.remove_suffix(1);
    if (lineNumber == 1)
      continue; // "ply"
    const auto words = splitWords(line);
    if (words.empty())
      continue;
    const std::string where = "PLY header line " + std::to_string(lineNumber) + ": ";
    const std::string_view key = words[0];
    if (key == "comment")
      header.comments.push_back(restOfLine(line, "comment"));
    else if (key == "obj_info")
      header.objInfo.push_back(restOfLine(line, "obj_info"));
    else if (key == "format")
    {
      header.encoding = parseFormat(words, where, name);
      haveFormat = true;
    }
    else if (key == "element")
      header.elements.push_back(parseElement(words, where, name));
    else if (key == "property")
      addProperty(header, words, where, name);
    else if (key == "end_header")
      ended = true;
    else
      throw FileError(name, where + "unexpected keyword '" + std::string(key) + "'");
  }
  if (!haveFormat)
    throw FileError(name, "PLY header has no format line");
  const auto vertex = std::find_if(header.elements.begin(), header.elements.end(),
    [](const PlyElement& e) { return e.name == "vertex"; });
  if (vertex == header.elements.end())
    throw FileError(name, "PLY file has no 'vertex' element");
  header.vertexElement = static_cast<std::size_t>(vertex - header.elements.begin());
  return header;
}

} // namespace trestle
