#include "ini_lines.hpp"

#include <cctype>
#include <cstdio>
#include <map>

#include "agtrack/io/config.hpp"

namespace agtrack {

namespace {

struct Definition {
  std::string value;
  int line = 0;
};

// Parsing state of one text: where we are and what has been seen.
struct IniParser {
  explicit IniParser(const std::string& s) : source(s) {}
  const std::string& source;
  int line = 0;
  std::string section;  // current, as written
  bool have_section = false;
  std::map<std::string, int> section_lines;  // lower case -> first line
  std::map<std::string, int> key_lines;      // "section.key" lower case -> line
  std::map<std::string, Definition> defines;
  IniText out;

  [[noreturn]] void fail(const std::string& message) const {
    throw ConfigError(source + ":" + std::to_string(line) + ": " + message);
  }
};

bool isNameChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }

bool isName(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (!isNameChar(c)) return false;
  }
  return true;
}

// A define name must not start with a digit (5x would read like a number).
bool isIdentifier(const std::string& s) {
  return isName(s) && std::isdigit(static_cast<unsigned char>(s.front())) == 0;
}

// Text before a `//` comment.
std::string withoutComment(const std::string& s) { return s.substr(0, s.find("//")); }

void checkBytes(const IniParser& p, const std::string& raw) {
  for (char c : raw) {
    const auto u = static_cast<unsigned char>(c);
    if (u == 0) p.fail("NUL byte: binary data, not an ini file");
    if (u < 0x20 && c != '\t' && c != '\r') {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02x", u);
      p.fail(std::string("control character ") + hex + ": binary data, not an ini file");
    }
  }
}

// Replaces every ${NAME} by its definition; rejects $eval{...} and $env{...}.
std::string expand(const IniParser& p, const std::string& text) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '$' || i + 1 == text.size()) {
      out += text[i];
      continue;
    }
    if (text.compare(i, 6, "$eval{") == 0 || text.compare(i, 5, "$env{") == 0) {
      const std::string what = text.substr(i, text.find('{', i) - i);
      p.fail(what + "{...} is not supported (agtrack configs expand only ${NAME} of an @define)");
    }
    if (text[i + 1] != '{') {
      out += text[i];
      continue;
    }
    const size_t end = text.find('}', i + 2);
    if (end == std::string::npos) p.fail("'${' without a closing '}' in '" + text + "'");
    const std::string name = text.substr(i + 2, end - i - 2);
    const auto it = p.defines.find(name);
    if (it == p.defines.end()) {
      p.fail("unknown variable ${" + name + "} (define it first: @define " + name + " value)");
    }
    out += it->second.value;
    if (out.size() > kMaxIniValueBytes) {
      p.fail("value too long after expanding ${" + name + "} (more than " +
             std::to_string(kMaxIniValueBytes) + " bytes)");
    }
    i = end;
  }
  // Only concatenation can form a new "${" here; it would not load back from the effective
  // config (which holds expanded values), so it is refused.
  if (out.find("${") != std::string::npos) {
    p.fail("'" + text + "' expands to text containing '${', which is not a variable reference");
  }
  return out;
}

void parseSection(IniParser& p, const std::string& t) {
  const size_t close = t.find(']');
  const std::string name = close == std::string::npos ? "" : trimBlanks(t.substr(1, close - 1));
  const std::string rest =
      close == std::string::npos ? t : trimBlanks(withoutComment(t.substr(close + 1)));
  if (close == std::string::npos || !isName(name) || !rest.empty()) {
    p.fail("malformed section header '" + t + "' (expected [name] alone on the line)");
  }
  const auto [it, fresh] = p.section_lines.emplace(toLower(name), p.line);
  if (!fresh) {
    p.fail("section [" + name + "] appears again (first on line " + std::to_string(it->second) +
           "); keep one [" + name + "] section");
  }
  p.section = name;
  p.have_section = true;
  p.out.sections.push_back({name, "", "", p.line});
}

void parseDirective(IniParser& p, const std::string& t) {
  size_t word_end = 1;
  while (word_end < t.size() && isNameChar(t[word_end])) ++word_end;
  const std::string word = t.substr(0, word_end);
  if (word != "@define") {
    p.fail("unsupported directive '" + word + "' (agtrack configs know only @define NAME value" +
           (word == "@include" ? "; copy the included lines into this file)" : ")"));
  }
  const std::string rest = trimBlanks(withoutComment(t.substr(word_end)));
  if (word_end < t.size() && t[word_end] != ' ' && t[word_end] != '\t') {
    p.fail("malformed @define (expected @define NAME value)");
  }
  const size_t blank = rest.find_first_of(" \t");
  const std::string name = rest.substr(0, blank);
  if (!isIdentifier(name)) {
    p.fail("@define needs a NAME of letters, digits and _ (expected @define NAME value), got '" +
           rest + "'");
  }
  const auto it = p.defines.find(name);
  if (it != p.defines.end()) {
    p.fail("@define " + name + ": already defined on line " + std::to_string(it->second.line));
  }
  const std::string value = blank == std::string::npos ? "" : trimBlanks(rest.substr(blank));
  p.defines[name] = {expand(p, value), p.line};
}

void parseAssignment(IniParser& p, const std::string& t) {
  const size_t eq = t.find('=');
  if (eq == std::string::npos) {
    p.fail("'" + t + "' is not a section, key = value, comment or @define line");
  }
  const std::string key = trimBlanks(t.substr(0, eq));
  if (key.empty()) p.fail("'" + t + "' has no key before '='");
  if (!isName(key)) p.fail("'" + key + "' is not a key (letters, digits and _ only)");
  if (!p.have_section) p.fail("key '" + key + "' appears before any [section]");
  std::string value = trimBlanks(withoutComment(t.substr(eq + 1)));
  if (!value.empty() && value.back() == '\\') {
    p.fail("line continuation '\\' is not supported: put the value of '" + key + "' on one line");
  }
  const std::string id = toLower(p.section) + "." + toLower(key);
  const auto [it, fresh] = p.key_lines.emplace(id, p.line);
  if (!fresh) {
    p.fail("duplicate key '" + key + "' in [" + p.section + "] (first set on line " +
           std::to_string(it->second) + ")");
  }
  p.out.entries.push_back({p.section, key, expand(p, value), p.line});
}

}  // namespace

IniText parseIniLines(const std::string& text, const std::string& source) {
  IniParser p(source);
  size_t from = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;  // UTF-8 byte order mark
  while (from <= text.size()) {
    const size_t nl = text.find('\n', from);
    const std::string raw =
        text.substr(from, nl == std::string::npos ? std::string::npos : nl - from);
    ++p.line;
    checkBytes(p, raw);
    const std::string t = trimBlanks(raw);
    const bool comment = t.rfind("//", 0) == 0 || t.rfind('#', 0) == 0 || t.rfind(';', 0) == 0;
    if (t.empty() || comment) {
      // nothing to do
    } else if (t.front() == '[') {
      parseSection(p, t);
    } else if (t.front() == '@') {
      parseDirective(p, t);
    } else {
      parseAssignment(p, t);
    }
    if (nl == std::string::npos) break;
    from = nl + 1;
  }
  if (p.section_lines.empty()) {
    throw ConfigError(source +
                      ": no [section] (an empty config would silently run the built-in "
                      "defaults; run without CONFIG for config/default.ini)");
  }
  return p.out;
}

}  // namespace agtrack
