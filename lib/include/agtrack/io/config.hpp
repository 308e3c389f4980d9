#pragma once
// Strict configuration: MRPT ini syntax (sections, `//` comments, @define and ${NAME}) read by
// one line grammar (io/ini_lines.hpp) that names file:line for anything else, every value
// validated against the option registry (options.hpp).

#include <Eigen/Core>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace agtrack {

/// A user-facing configuration error (bad file, key or value). The app exits with code 2.
class ConfigError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class Config {
 public:
  /// Loads and validates an ini file: a regular file of at most 1 MiB. Throws ConfigError naming
  /// the file, line, section, key and value.
  static Config fromFile(const std::string& path);
  /// Same, from text; `source` names it in messages (e.g. "<embedded default.ini>").
  static Config fromText(const std::string& text, const std::string& source);
  /// The embedded config/default.ini.
  static Config embeddedDefault();

  /// Applies a command-line override "section.key=value", validated like a file entry.
  void set(const std::string& assignment);

  double getDouble(const std::string& section, const std::string& key) const;
  int getInt(const std::string& section, const std::string& key) const;
  bool getBool(const std::string& section, const std::string& key) const;
  std::string getString(const std::string& section, const std::string& key) const;
  Eigen::VectorXd getVector(const std::string& section, const std::string& key) const;
  Eigen::MatrixXd getMatrix(const std::string& section, const std::string& key) const;
  /// A path option: relative values from a file resolve against that file's folder, values from
  /// --set against the working directory.
  std::string getPath(const std::string& section, const std::string& key) const;
  /// False for an optional option left empty.
  bool isSet(const std::string& section, const std::string& key) const;

  /// The complete effective configuration (every option, defaults filled in, overrides applied)
  /// as a commented ini file that loads back to the same values.
  std::string effectiveIni() const;
  const std::string& source() const { return source_; }
  /// Overrides applied so far, in order.
  const std::vector<std::string>& overrides() const { return overrides_; }

 private:
  explicit Config(std::string source);
  void assign(const std::string& section, const std::string& key, const std::string& value,
              const std::string& where);
  const std::string& raw(const std::string& section, const std::string& key) const;

  std::string source_;
  std::string base_dir_;                        // folder of the config file ("" for text)
  std::vector<std::string> from_command_line_;  // "section.key" set by --set
  std::map<std::string, std::string> values_;   // "section.key" (lower case) -> raw text
  std::vector<std::string> overrides_;
};

// Strict value parsers, shared with other text inputs. Each throws ConfigError with `what`
// (e.g. "file.ini [robot] v_max") in the message.
double parseNumber(const std::string& text, const std::string& what);
int parseInteger(const std::string& text, const std::string& what);
bool parseBool(const std::string& text, const std::string& what);
/// "[a b c]", "[a, b, c]" or "a b c".
Eigen::VectorXd parseVector(const std::string& text, const std::string& what);
/// "[a b; c d]" (rows separated by ';').
Eigen::MatrixXd parseMatrix(const std::string& text, const std::string& what);

/// `text` without leading and trailing blanks (space, tab, CR, LF).
std::string trimBlanks(const std::string& text);
/// The items of a comma-separated list, each trimmed, split only at commas outside brackets
/// ("a, [1, 2], b" has three items). Empty items are kept ("a,,b" has three, "" one): the caller
/// decides whether they mean something. Throws ConfigError "`what`: ..." for an unbalanced
/// bracket.
std::vector<std::string> splitCommaList(const std::string& text, const std::string& what);
/// ASCII lower case (ini sections and keys are case-insensitive).
std::string toLower(std::string text);

/// Closest candidate by edit distance, or "" when none is reasonably close.
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace agtrack
