#pragma once
// Helpers shared by the test files.

#include <string>

namespace agtrack::test {

/// Runs `f` and returns the message of the exception of type E it threw, or "<no exception>".
template <typename E, typename F>
std::string errorMessage(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "<no exception>";
}

}  // namespace agtrack::test
