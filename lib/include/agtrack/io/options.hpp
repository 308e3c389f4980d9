#pragma once
// The registry of every configuration option agtrack accepts: section, key, type, default,
// range and documentation. The strict parser, the effective-config writer and the config
// reference in the docs are all generated from this one table, so they cannot drift apart.

#include <limits>
#include <string>
#include <vector>

namespace agtrack {

enum class OptionKind { kDouble, kInt, kBool, kString, kChoice, kVector, kMatrix };

struct OptionDef {
  std::string section;
  std::string key;
  OptionKind kind = OptionKind::kDouble;
  std::string default_value;  ///< as written in an ini file; "" = unset (optional options only)
  std::string help;           ///< one line: meaning and unit
  double min = -std::numeric_limits<double>::infinity();  ///< inclusive bounds for numbers,
  double max = std::numeric_limits<double>::infinity();   ///< applied to every vector entry
  bool min_exclusive = false;
  std::vector<std::string> choices;  ///< kChoice
  int rows = 0;           ///< kVector: entries, kMatrix: rows (0 = any number up to kMaxListRows)
  int cols = 0;           ///< kMatrix: columns
  bool optional = false;  ///< may be left unset ("" default)
};

/// Most entries (vector) or rows (matrix) an option of any length (rows = 0) accepts.
inline constexpr int kMaxListRows = 1000;

/// All options, in the order of the effective-config file.
const std::vector<OptionDef>& optionDefinitions();

/// One-line description of a section for the effective-config file and the docs.
std::string sectionHelp(const std::string& section);

/// The option with this (case-insensitive) section and key, or null.
const OptionDef* findOption(const std::string& section, const std::string& key);

/// Human-readable form of an option's type and range ("number > 0", "one of: a, b").
std::string describeExpected(const OptionDef& def);

/// The config reference (Markdown) generated from the registry, for README/doc.
std::string optionsReferenceMarkdown();

}  // namespace agtrack
