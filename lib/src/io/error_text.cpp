#include "error_text.hpp"

#include "agtrack/io/config.hpp"

namespace agtrack {

std::string errorMessageOnly(const std::string& what) {
  const auto m = what.find("Message:");
  const std::string rest = trimBlanks(m == std::string::npos ? what : what.substr(m + 8));
  return trimBlanks(rest.substr(0, rest.find('\n')));
}

}  // namespace agtrack
