#include "core/eval/TruthCodes.h"

#include "core/util/Error.h"

#include <array>
#include <sstream>

namespace trestle
{

const ClassSchema& bridgeOrBackgroundSchema()
{
  static const ClassSchema schema = ClassSchema::fromJson(R"({
    "schema": "bridge-or-background", "version": 1,
    "classes": [
      { "id": 0, "name": "background", "color": "#9a9a8e", "las_code": 1 },
      { "id": 1, "name": "bridge", "color": "#3d7fd9", "las_code": 17 }
    ] })");
  return schema;
}

std::vector<int> parseCodeList(const std::string& text, const std::string& option)
{
  std::vector<int> codes;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
  {
    std::size_t used = 0;
    int code = -1;
    try
    {
      code = std::stoi(item, &used);
    }
    catch (const std::exception&)
    {
      used = 0;
    }
    if (used == 0 || used != item.size() || code < 0 || code > 255)
      throw Error(option + ": '" + item + "' is not a class code (0 to 255)");
    codes.push_back(code);
  }
  if (codes.empty())
    throw Error(option + ": give at least one class code, as in 17,26");
  return codes;
}

std::vector<std::uint8_t> mapTruthCodes(const std::uint8_t* codes, std::size_t n,
  const TruthCodeMapping& mapping)
{
  std::array<std::uint8_t, 256> table;
  table.fill(255);
  for (int c : mapping.background)
    table[static_cast<std::size_t>(c)] = 0;
  for (int c : mapping.bridge)
  {
    if (table[static_cast<std::size_t>(c)] == 0)
      throw Error("class code " + std::to_string(c) + " is listed both as bridge and background");
    table[static_cast<std::size_t>(c)] = 1;
  }
  std::vector<std::uint8_t> out(n);
  for (std::size_t i = 0; i < n; ++i)
    out[i] = table[codes[i]];
  return out;
}

std::vector<std::uint8_t> mergeBridgeClasses(const std::uint8_t* predicted, std::size_t n,
  const ClassSchema& schema)
{
  const ClassInfo* background = schema.findByName("background");
  if (!background)
    throw Error("class schema '" + schema.name() +
      "' has no class named background to score bridge against");
  std::array<std::uint8_t, 256> table;
  table.fill(255);
  for (const ClassInfo& c : schema.classes())
    table[c.id] = c.id == background->id ? 0 : 1;
  std::vector<std::uint8_t> out(n);
  for (std::size_t i = 0; i < n; ++i)
    out[i] = table[predicted[i]];
  return out;
}

} // namespace trestle
