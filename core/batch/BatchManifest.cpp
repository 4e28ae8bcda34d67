#include "core/batch/BatchManifest.h"

#include "core/util/Error.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <sstream>

namespace trestle::batch
{
namespace
{

std::string trim(const std::string& s)
{
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos)
    return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

std::string lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

/// One CSV record (RFC 4180 quoting: "a ""quoted"" field", commas inside quotes).
std::vector<std::string> splitCsv(const std::string& line)
{
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i)
  {
    const char c = line[i];
    if (quoted)
    {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"')
        fields.back() += '"', ++i;
      else if (c == '"')
        quoted = false;
      else
        fields.back() += c;
    }
    else if (c == '"')
      quoted = true;
    else if (c == ',')
      fields.emplace_back();
    else
      fields.back() += c;
  }
  for (auto& f : fields)
    f = trim(f);
  return fields;
}

/// A name from a file stem for text manifests: characters a folder name cannot safely hold
/// become '_'.
std::string nameFromStem(const std::filesystem::path& path)
{
  std::string name = path.stem().string();
  for (char& c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-'))
      c = '_';
  return name;
}

void addEntry(Manifest& m, std::string name, const std::string& path, const std::string& truth,
  int line, const std::filesystem::path& folder)
{
  BridgeEntry e;
  e.line = line;
  e.name = std::move(name);
  if (!path.empty())
  {
    std::filesystem::path p(path);
    e.cloud = p.is_relative() ? (folder / p).lexically_normal() : p;
    if (e.name.empty())
      e.name = nameFromStem(p);
  }
  if (!truth.empty())
  {
    // A truth with a folder separator or a cloud extension is a file; a bare word is a column.
    const std::filesystem::path t(truth);
    const bool looksLikeFile = truth.find('/') != std::string::npos || t.has_extension();
    if (looksLikeFile)
      e.truth = (t.is_relative() ? (folder / t).lexically_normal() : t).string();
    else
      e.truth = truth;
    e.truthIsColumn = !looksLikeFile;
  }
  if (path.empty())
    e.problem = "no cloud path";
  else if (!isValidBridgeName(e.name))
    e.problem = "the name '" + e.name +
      "' cannot name an output folder (use letters, digits, '.', '_' and '-')";
  else if (const int first = m.find(e.name); first >= 0)
    e.problem = "duplicate bridge name '" + e.name + "' (also on line " +
      std::to_string(m.bridges[first].line) + " of the manifest)";
  m.bridges.push_back(std::move(e));
}

} // namespace

int Manifest::find(const std::string& name) const
{
  for (std::size_t i = 0; i < bridges.size(); ++i)
    if (bridges[i].name == name)
      return static_cast<int>(i);
  return -1;
}

bool isValidBridgeName(const std::string& name)
{
  if (name.empty() || name == "." || name == ".." || name.size() > 200)
    return false;
  return std::all_of(name.begin(), name.end(), [](unsigned char c)
    { return std::isalnum(c) || c == '.' || c == '_' || c == '-'; });
}

Manifest parseManifest(const std::string& text, const std::string& format,
  const std::filesystem::path& folder)
{
  Manifest m;
  if (format == "json")
  {
    nlohmann::json doc;
    try
    {
      doc = nlohmann::json::parse(text);
    }
    catch (const nlohmann::json::exception& e)
    {
      throw Error(std::string("the manifest is not valid JSON: ") + e.what());
    }
    const nlohmann::json* list = &doc;
    if (doc.is_object() && doc.contains("bridges"))
      list = &doc["bridges"];
    if (!list->is_array())
      throw Error("the JSON manifest must be an array of bridges or an object with a "
                  "\"bridges\" array");
    int index = 0;
    for (const auto& item : *list)
    {
      ++index;
      auto field = [&](const char* a, const char* b = nullptr) -> std::string
      {
        for (const char* key : { a, b })
          if (key && item.is_object() && item.contains(key) && item[key].is_string())
            return item[key].get<std::string>();
        return {};
      };
      if (item.is_string())
        addEntry(m, {}, item.get<std::string>(), {}, index, folder);
      else
        addEntry(m, field("name"), field("path", "cloud"), field("truth", "labels"), index, folder);
    }
    return m;
  }
  std::istringstream in(text);
  std::string line;
  int lineNo = 0;
  if (format == "csv")
  {
    std::map<std::string, std::size_t> columns;
    while (std::getline(in, line))
    {
      ++lineNo;
      if (trim(line).empty() || trim(line)[0] == '#')
        continue;
      const std::vector<std::string> fields = splitCsv(line);
      if (columns.empty())
      {
        for (std::size_t i = 0; i < fields.size(); ++i)
          columns[lower(fields[i])] = i;
        if (!columns.count("path") && !columns.count("cloud"))
          throw Error("the CSV manifest's header (line " + std::to_string(lineNo) +
            ") names no 'path' column; expected name,path[,truth]");
        continue;
      }
      auto get = [&](const char* key) -> std::string
      {
        const auto it = columns.find(key);
        return it != columns.end() && it->second < fields.size() ? fields[it->second] : "";
      };
      const std::string path = columns.count("path") ? get("path") : get("cloud");
      addEntry(m, get("name"), path, columns.count("truth") ? get("truth") : get("labels"),
        lineNo, folder);
    }
    return m;
  }
  while (std::getline(in, line))
  {
    ++lineNo;
    const std::string entry = trim(line);
    if (entry.empty() || entry[0] == '#')
      continue;
    addEntry(m, {}, entry, {}, lineNo, folder);
  }
  return m;
}

Manifest readManifest(const std::filesystem::path& file)
{
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw FileError(file, "cannot be read (the batch manifest)");
  std::ostringstream text;
  text << in.rdbuf();
  const std::string ext = lower(file.extension().string());
  const std::string format = ext == ".json" ? "json" : ext == ".csv" ? "csv" : "text";
  const std::filesystem::path folder = std::filesystem::absolute(file).parent_path();
  try
  {
    Manifest m = parseManifest(text.str(), format, folder);
    m.file = std::filesystem::absolute(file);
    return m;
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

} // namespace trestle::batch
