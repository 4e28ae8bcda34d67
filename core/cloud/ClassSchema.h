#pragma once
// The set of classes a cloud is labelled with: ids, names, colours and LAS codes. Data, not code:
// another class set is another JSON file (resources/schemas/).

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace trestle
{

struct ClassInfo
{
  std::uint8_t id = 0;
  std::string name;
  std::array<std::uint8_t, 3> color{ 128, 128, 128 };
  std::uint8_t lasCode = 0;
  std::string description;
};

class ClassSchema
{
public:
  /// Parses the JSON text of a schema; throws Error with the reason when it is invalid.
  static ClassSchema fromJson(const std::string& json);
  static ClassSchema fromFile(const std::filesystem::path& file);
  /// The bridge-4class schema compiled in from resources/schemas/bridge-4class.json.
  static const ClassSchema& bridge4();

  const std::string& name() const noexcept { return name_; }
  int version() const noexcept { return version_; }
  const std::vector<ClassInfo>& classes() const noexcept { return classes_; }
  std::size_t size() const noexcept { return classes_.size(); }
  const ClassInfo& unlabelled() const noexcept { return unlabelled_; }

  /// The class with this id, or null (255 and unknown ids are not classes).
  const ClassInfo* find(std::uint8_t id) const noexcept;
  const ClassInfo* findByName(const std::string& name) const noexcept;
  /// Display name of any id: the class name, "unlabelled", or "id N (not in schema)".
  std::string label(std::uint8_t id) const;
  std::array<std::uint8_t, 3> color(std::uint8_t id) const noexcept;
  /// LAS classification code for an id (unlabelled's code for unknown ids).
  std::uint8_t lasCode(std::uint8_t id) const noexcept;
  /// Class id for a LAS code, or 255 when no class uses it.
  std::uint8_t idForLasCode(std::uint8_t code) const noexcept;
  /// A stable text digest of the schema (names and ids), stored in model and project files.
  std::string fingerprint() const;

private:
  std::string name_;
  int version_ = 1;
  std::vector<ClassInfo> classes_;
  ClassInfo unlabelled_{ 255, "unlabelled", { 60, 60, 60 }, 0, {} };
};

} // namespace trestle
