#include "core/mesh/ClassMapping.h"

#include "core/util/Error.h"

#include <cctype>
#include <fstream>
#include <sstream>

namespace trestle
{

bool globMatch(const std::string& pattern, const std::string& text) noexcept
{
  // Iterative matcher with one backtrack point: linear in practice, no recursion.
  std::size_t p = 0, t = 0, star = std::string::npos, mark = 0;
  while (t < text.size())
  {
    if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == text[t]))
    {
      ++p;
      ++t;
    }
    else if (p < pattern.size() && pattern[p] == '*')
    {
      star = p++;
      mark = t;
    }
    else if (star != std::string::npos)
    {
      p = star + 1;
      t = ++mark;
    }
    else
      return false;
  }
  while (p < pattern.size() && pattern[p] == '*')
    ++p;
  return p == pattern.size();
}

ClassMapping ClassMapping::parse(const std::string& text, const ClassSchema& schema,
  const std::string& source)
{
  ClassMapping mapping;
  std::istringstream in(text);
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line))
  {
    ++lineNo;
    if (auto hash = line.find('#'); hash != std::string::npos)
      line.erase(hash);
    std::istringstream words(line);
    std::string pattern, cls, extra;
    if (!(words >> pattern))
      continue;
    const std::string where = (source.empty() ? "" : source + " ") + "line " + std::to_string(lineNo);
    if (!(words >> cls))
      throw Error(where + ": '" + pattern + "' has no class (expected '<name> <class>')");
    if (words >> extra)
      throw Error(where + ": unexpected '" + extra + "' after the class");
    std::uint8_t id = 0;
    if (const ClassInfo* info = schema.findByName(cls))
      id = info->id;
    else if (cls == schema.unlabelled().name)
      id = schema.unlabelled().id;
    else
    {
      bool numeric = !cls.empty();
      for (char c : cls)
        numeric = numeric && std::isdigit(static_cast<unsigned char>(c));
      const long value = numeric && cls.size() < 4 ? std::stol(cls) : -1;
      if (value < 0 || value > 255 ||
        (value != 255 && !schema.find(static_cast<std::uint8_t>(value))))
      {
        std::string names;
        for (const auto& c : schema.classes())
          names += (names.empty() ? "" : ", ") + c.name;
        throw Error(where + ": unknown class '" + cls + "' (schema " + schema.name() + " has " +
          names + ", or their ids)");
      }
      id = static_cast<std::uint8_t>(value);
    }
    mapping.addRule(pattern, id);
  }
  return mapping;
}

ClassMapping ClassMapping::fromFile(const std::filesystem::path& file, const ClassSchema& schema)
{
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw FileError(file, "cannot open the class mapping file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  try
  {
    return parse(buffer.str(), schema, ""); // FileError below names the file
  }
  catch (const FileError&)
  {
    throw;
  }
  catch (const Error& e)
  {
    throw FileError(file, e.what());
  }
}

ClassMapping ClassMapping::identity(const ClassSchema& schema)
{
  ClassMapping m;
  for (const auto& c : schema.classes())
    m.addRule(c.name, c.id);
  return m;
}

std::optional<std::uint8_t> ClassMapping::classOf(const std::string& name) const
{
  for (const Rule& r : rules_)
    if (globMatch(r.pattern, name))
      return r.classId;
  return std::nullopt;
}

void ClassMapping::addRule(std::string pattern, std::uint8_t classId)
{
  rules_.push_back({ std::move(pattern), classId });
}

std::string ClassMapping::toText() const
{
  std::string s = "# face-set name (OBJ group or material, * and ? allowed)  class\n";
  for (const Rule& r : rules_)
    s += r.pattern + " " + std::to_string(r.classId) + "\n";
  return s;
}

} // namespace trestle
