#pragma once
// Options bound to the members of an options struct, one row each: key, member, range and
// documentation, with the default taken from the member's initializer (a default-constructed
// S). The registry (options_table.cpp) gets its rows from here and the readers fill S from a
// Config through the same rows, so a bound option's default, range and key are written once.

#include <Eigen/Core>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "agtrack/io/config.hpp"
#include "agtrack/io/options.hpp"
#include "agtrack/io/path_loader.hpp"

namespace agtrack {

/// `value` as an ini literal: the shortest text that reads back to the same double, with a
/// short exponent ("1e-6", not "1e-06").
std::string formatOptionNumber(double value);
/// "[a b c]" (a vector) or "[a b; c d]" (a matrix) of formatOptionNumber entries.
std::string formatOptionMatrix(const Eigen::MatrixXd& value, bool vector);

/// Largest coordinate an option accepts [m]: the bound of a recorded path's coordinates.
inline constexpr double kMaxOptionCoordinate = kMaxPathCoordinate;

/// A registry row without range ("" section: set by the OptionBindings it goes into).
inline OptionDef optionRow(const std::string& section, const char* key, OptionKind kind,
                           const char* default_value, const char* help) {
  OptionDef d;
  d.section = section;
  d.key = key;
  d.kind = kind;
  d.default_value = default_value;
  d.help = help;
  return d;
}

template <class S>
class OptionBindings {
 public:
  using Reader = std::function<void(const Config&, const OptionDef&, S&)>;
  using Formatter = std::function<std::string(const S&)>;

  explicit OptionBindings(std::string section) : section_(std::move(section)) {}

  /// A number in [lo, hi] (lo excluded with lo_exclusive).
  OptionBindings& number(const char* key, double S::*member, double lo, double hi, const char* help,
                         bool lo_exclusive = false) {
    OptionDef d = row(key, OptionKind::kDouble, help);
    d.min = lo;
    d.max = hi;
    d.min_exclusive = lo_exclusive;
    return add(
        d, [member](const S& s) { return formatOptionNumber(s.*member); },
        [member](const Config& c, const OptionDef& def, S& s) {
          s.*member = c.getDouble(def.section, def.key);
        });
  }

  OptionBindings& integer(const char* key, int S::*member, int lo, int hi, const char* help) {
    OptionDef d = row(key, OptionKind::kInt, help);
    d.min = lo;
    d.max = hi;
    return add(
        d, [member](const S& s) { return std::to_string(s.*member); },
        [member](const Config& c, const OptionDef& def, S& s) {
          s.*member = c.getInt(def.section, def.key);
        });
  }

  OptionBindings& boolean(const char* key, bool S::*member, const char* help) {
    return add(
        row(key, OptionKind::kBool, help),
        [member](const S& s) { return std::string(s.*member ? "true" : "false"); },
        [member](const Config& c, const OptionDef& def, S& s) {
          s.*member = c.getBool(def.section, def.key);
        });
  }

  /// A text (kString); `optional` when it may be left empty.
  OptionBindings& text(const char* key, std::string S::*member, const char* help,
                       bool optional = false) {
    OptionDef d = row(key, OptionKind::kString, help);
    d.optional = optional;
    return add(
        d, [member](const S& s) { return s.*member; },
        [member](const Config& c, const OptionDef& def, S& s) {
          s.*member = c.getString(def.section, def.key);
        });
  }

  /// One of `names` (ini text -> value); every value of the member must have a name.
  template <class E>
  OptionBindings& choice(const char* key, E S::*member,
                         std::vector<std::pair<std::string, E>> names, const char* help) {
    OptionDef d = row(key, OptionKind::kChoice, help);
    for (const auto& entry : names) d.choices.push_back(entry.first);
    return add(
        d,
        [member, names](const S& s) {
          for (const auto& [name, value] : names) {
            if (value == s.*member) return name;
          }
          return std::string();  // no name: "" fails OptionTable.EveryDefaultIsInItsRange
        },
        [member, names](const Config& c, const OptionDef& def, S& s) {
          const std::string text = c.getString(def.section, def.key);
          for (const auto& [name, value] : names) {
            if (name == text) s.*member = value;
          }
        });
  }

  /// A fixed-size Eigen vector or matrix, every entry in [lo, hi].
  template <class M>
  OptionBindings& matrix(const char* key, M S::*member, double lo, double hi, const char* help) {
    constexpr bool kVector = M::ColsAtCompileTime == 1;
    return eigen(key, member, kVector, M::RowsAtCompileTime, kVector ? 0 : M::ColsAtCompileTime, lo,
                 hi, help);
  }

  /// A list of any length: a vector (cols = 0) or a matrix of `cols` columns and any number of
  /// rows (at most kMaxListRows), every entry in [lo, hi].
  OptionBindings& list(const char* key, Eigen::MatrixXd S::*member, int cols, double lo, double hi,
                       const char* help) {
    return eigen(key, member, cols == 0, 0, cols, lo, hi, help);
  }

  /// A row whose value is no member of S (read where it is used); declared here so that the
  /// section keeps one list in the registry's order.
  OptionBindings& unbound(OptionDef d) { return custom(std::move(d), nullptr, nullptr); }

  /// A row with its own formatter (the default) and reader, e.g. two members in one vector.
  OptionBindings& custom(OptionDef d, Formatter format, Reader read) {
    d.section = section_;
    return add(std::move(d), std::move(format), std::move(read));
  }

  /// The registry rows, with the defaults of a default-constructed S.
  std::vector<OptionDef> definitions() const {
    const S defaults{};
    std::vector<OptionDef> out;
    for (const Row& r : rows_) {
      OptionDef d = r.def;
      if (r.format) d.default_value = r.format(defaults);
      out.push_back(std::move(d));
    }
    return out;
  }

  /// Sets every bound member of `s` from `config` (validated against these rows already).
  void read(const Config& config, S& s) const {
    for (const Row& r : rows_) {
      if (r.read) r.read(config, r.def, s);
    }
  }

  /// Sets only the members of the rows named in `keys` (each must be a bound row).
  void readOnly(const Config& config, const std::vector<std::string>& keys, S& s) const {
    for (const std::string& key : keys) {
      bool found = false;
      for (const Row& r : rows_) {
        if (r.read && r.def.key == key) {
          r.read(config, r.def, s);
          found = true;
        }
      }
      if (!found) throw std::logic_error("agtrack: " + section_ + "." + key + " is not bound");
    }
  }

  const std::string& section() const { return section_; }

  /// Keys of the rows bound to S (the ones read() sets).
  std::vector<std::string> boundKeys() const {
    std::vector<std::string> keys;
    for (const Row& r : rows_) {
      if (r.read) keys.push_back(r.def.key);
    }
    return keys;
  }

  /// Keys of the bound rows whose values differ between `a` and `b` (compared as their ini
  /// text, which reads back to the same value).
  std::vector<std::string> differences(const S& a, const S& b) const {
    std::vector<std::string> keys;
    for (const Row& r : rows_) {
      if (r.format && r.format(a) != r.format(b)) keys.push_back(r.def.key);
    }
    return keys;
  }

 private:
  struct Row {
    OptionDef def;
    Formatter format;
    Reader read;
  };

  OptionDef row(const char* key, OptionKind kind, const char* help) const {
    return optionRow(section_, key, kind, "", help);
  }

  // A vector or matrix row of `rows` x `cols` (0: any number) entries in [lo, hi].
  template <class M>
  OptionBindings& eigen(const char* key, M S::*member, bool vector, int rows, int cols, double lo,
                        double hi, const char* help) {
    OptionDef d = row(key, vector ? OptionKind::kVector : OptionKind::kMatrix, help);
    d.rows = rows;
    d.cols = cols;
    d.min = lo;
    d.max = hi;
    return add(
        d, [member, vector](const S& s) { return formatOptionMatrix(s.*member, vector); },
        [member, vector](const Config& c, const OptionDef& def, S& s) {
          // A fixed-size member is read in the form of its shape; a dynamic one as the row says.
          constexpr int kCols = M::ColsAtCompileTime;
          if constexpr (kCols == 1) {
            s.*member = c.getVector(def.section, def.key);
          } else if constexpr (kCols != Eigen::Dynamic) {
            s.*member = c.getMatrix(def.section, def.key);
          } else if (vector) {
            s.*member = c.getVector(def.section, def.key);
          } else {
            s.*member = c.getMatrix(def.section, def.key);
          }
          (void)vector;  // not needed for a fixed-size member
        });
  }

  OptionBindings& add(OptionDef d, Formatter format, Reader read) {
    rows_.push_back({std::move(d), std::move(format), std::move(read)});
    return *this;
  }

  std::string section_;
  std::vector<Row> rows_;
};

}  // namespace agtrack
