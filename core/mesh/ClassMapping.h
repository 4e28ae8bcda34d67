#pragma once
// Maps OBJ group / material names (or any face-set name) to class ids. The mapping file has one
// rule per line, "<name pattern> <class>", where the pattern may use * and ?, the class is a
// schema class name or a number, and # starts a comment; the first matching rule wins.

#include "core/cloud/ClassSchema.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace trestle
{

class ClassMapping
{
public:
  struct Rule
  {
    std::string pattern;
    std::uint8_t classId = 0;
  };

  /// Parses mapping text; `source` names it in errors. An unknown class name is an Error naming
  /// the line (a typo must not silently mislabel a whole component).
  static ClassMapping parse(const std::string& text, const ClassSchema& schema,
    const std::string& source = "mapping");
  static ClassMapping fromFile(const std::filesystem::path& file, const ClassSchema& schema);
  /// The mapping the scene generator writes: one rule per class name ("substructure 1" ...).
  static ClassMapping identity(const ClassSchema& schema);

  /// The class of a face set name, or nullopt when no rule matches.
  std::optional<std::uint8_t> classOf(const std::string& name) const;
  const std::vector<Rule>& rules() const noexcept { return rules_; }
  void addRule(std::string pattern, std::uint8_t classId);
  /// The text of the mapping in the file format.
  std::string toText() const;

private:
  std::vector<Rule> rules_;
};

/// Glob match with * (any run) and ? (one character), case-sensitive.
bool globMatch(const std::string& pattern, const std::string& text) noexcept;

} // namespace trestle
