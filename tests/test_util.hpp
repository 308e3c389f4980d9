#pragma once
// Helpers shared by the test files.

#include <gtest/gtest.h>

#include <initializer_list>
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

/// Expects `f` to throw E whose message contains every fragment.
template <typename E, typename F>
void expectThrowWith(F&& f, std::initializer_list<const char*> fragments) {
  try {
    f();
    ADD_FAILURE() << "nothing thrown";
  } catch (const E& e) {
    const std::string msg = e.what();
    for (const char* frag : fragments) {
      EXPECT_NE(msg.find(frag), std::string::npos) << "'" << msg << "' lacks '" << frag << "'";
    }
  }
}

}  // namespace agtrack::test
