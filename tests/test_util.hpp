#pragma once
// Helpers shared by the test files.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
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

/// Folders of this test process alone (ctest runs tests as parallel processes, and other
/// checkouts on the machine may run the same tests), all removed with the object.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& prefix)
      : root_(std::filesystem::temp_directory_path() / (prefix + std::to_string(getpid()))) {}
  ~ScratchDir() { std::filesystem::remove_all(root_); }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  /// root/name, emptied (not created).
  std::filesystem::path fresh(const std::string& name) const {
    std::filesystem::remove_all(root_ / name);
    return root_ / name;
  }

 private:
  std::filesystem::path root_;
};

}  // namespace agtrack::test
