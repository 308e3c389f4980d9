#pragma once
// The line grammar of agtrack's ini files (private to io/). A line is a blank, a comment
// (`//`, `#` or `;` first), a section header `[name]`, `key = value` (a `//` comment may follow
// the value) or `@define NAME value`; `${NAME}` in a value or a later @define expands to NAME's
// value. Anything else is an error naming the file and line: a line without '=', a missing key,
// an unknown directive (@include, ...), $eval/$env (not supported), a NUL or control byte, a
// repeated key, section or @define. The format is the subset of MRPT's ini syntax whose meaning
// does not depend on the environment.

#include <string>
#include <vector>

namespace agtrack {

/// One `key = value` line, after expansion.
struct IniEntry {
  std::string section;  ///< as written (case kept for messages)
  std::string key;      ///< as written
  std::string value;    ///< trimmed, comment removed, ${NAME} expanded
  int line = 0;         ///< 1-based line number in the source
};

struct IniText {
  std::vector<IniEntry> entries;
  std::vector<IniEntry> sections;  ///< one per header: section and line (key and value empty)
};

/// Largest value after @define expansion (a chain of defines could otherwise double it per line).
inline constexpr size_t kMaxIniValueBytes = 64 * 1024;

/// Parses `text`; `source` names it in messages ("file.ini:12: ..."). Throws ConfigError. At least
/// one section header is required.
IniText parseIniLines(const std::string& text, const std::string& source);

}  // namespace agtrack
