#include "core/cloud/ClassSchema.h"

#include "core/cloud/DefaultSchema.h" // generated: kBridge4ClassJson
#include "core/util/Error.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace trestle
{
namespace
{
std::array<std::uint8_t, 3> parseColor(const std::string& s)
{
  if (s.size() != 7 || s[0] != '#')
    throw Error("class schema: colour '" + s + "' is not #rrggbb");
  std::array<std::uint8_t, 3> c{};
  for (int k = 0; k < 3; ++k)
  {
    std::size_t used = 0;
    int v = std::stoi(s.substr(1 + 2 * k, 2), &used, 16);
    if (used != 2)
      throw Error("class schema: colour '" + s + "' is not #rrggbb");
    c[k] = static_cast<std::uint8_t>(v);
  }
  return c;
}

ClassInfo parseClass(const nlohmann::json& j)
{
  ClassInfo c;
  int id = j.at("id").get<int>();
  if (id < 0 || id > 255)
    throw Error("class schema: id " + std::to_string(id) + " is outside 0..255");
  c.id = static_cast<std::uint8_t>(id);
  c.name = j.at("name").get<std::string>();
  if (j.contains("color"))
    c.color = parseColor(j.at("color").get<std::string>());
  int las = j.value("las_code", 0);
  if (las < 0 || las > 255)
    throw Error("class schema: LAS code " + std::to_string(las) + " is outside 0..255");
  c.lasCode = static_cast<std::uint8_t>(las);
  c.description = j.value("description", std::string());
  return c;
}
} // namespace

ClassSchema ClassSchema::fromJson(const std::string& text)
{
  ClassSchema s;
  try
  {
    auto j = nlohmann::json::parse(text);
    s.name_ = j.at("schema").get<std::string>();
    s.version_ = j.value("version", 1);
    if (j.contains("unlabelled"))
      s.unlabelled_ = parseClass(j.at("unlabelled"));
    std::set<int> ids;
    std::set<std::string> names;
    for (const auto& cj : j.at("classes"))
    {
      ClassInfo c = parseClass(cj);
      if (c.id == s.unlabelled_.id)
        throw Error("class schema: class '" + c.name + "' uses the unlabelled id");
      if (!ids.insert(c.id).second)
        throw Error("class schema: id " + std::to_string(c.id) + " is used twice");
      if (!names.insert(c.name).second)
        throw Error("class schema: name '" + c.name + "' is used twice");
      s.classes_.push_back(std::move(c));
    }
    if (s.classes_.empty())
      throw Error("class schema: it defines no classes");
  }
  catch (const nlohmann::json::exception& e)
  {
    throw Error(std::string("class schema: ") + e.what());
  }
  return s;
}

ClassSchema ClassSchema::fromFile(const std::filesystem::path& file)
{
  std::ifstream in(file);
  if (!in)
    throw FileError(file, "cannot open the class schema");
  std::stringstream ss;
  ss << in.rdbuf();
  try
  {
    return fromJson(ss.str());
  }
  catch (const Error& e)
  {
    throw FileError(file, e.what());
  }
}

const ClassSchema& ClassSchema::bridge4()
{
  static const ClassSchema schema = fromJson(kBridge4ClassJson);
  return schema;
}

const ClassInfo* ClassSchema::find(std::uint8_t id) const noexcept
{
  for (const auto& c : classes_)
    if (c.id == id)
      return &c;
  return nullptr;
}

const ClassInfo* ClassSchema::findByName(const std::string& name) const noexcept
{
  for (const auto& c : classes_)
    if (c.name == name)
      return &c;
  return nullptr;
}

std::string ClassSchema::label(std::uint8_t id) const
{
  if (const ClassInfo* c = find(id))
    return c->name;
  if (id == unlabelled_.id)
    return unlabelled_.name;
  return "id " + std::to_string(id) + " (not in schema)";
}

std::array<std::uint8_t, 3> ClassSchema::color(std::uint8_t id) const noexcept
{
  const ClassInfo* c = find(id);
  return c ? c->color : unlabelled_.color;
}

std::uint8_t ClassSchema::lasCode(std::uint8_t id) const noexcept
{
  const ClassInfo* c = find(id);
  return c ? c->lasCode : unlabelled_.lasCode;
}

std::uint8_t ClassSchema::idForLasCode(std::uint8_t code) const noexcept
{
  for (const auto& c : classes_)
    if (c.lasCode == code)
      return c.id;
  return unlabelled_.id;
}

std::string ClassSchema::fingerprint() const
{
  std::string f = name_ + ":";
  for (const auto& c : classes_)
    f += std::to_string(c.id) + "=" + c.name + ";";
  return f;
}

} // namespace trestle
