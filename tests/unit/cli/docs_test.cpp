// The docs that list code-defined things must match the code.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "agtrack/io/options.hpp"
#include "agtrack/io/run_output.hpp"

namespace agtrack {
namespace {

std::string readDoc(const std::string& name) {
  std::ifstream f(std::string(AGTRACK_SOURCE_DIR) + "/doc/" + name);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

TEST(Docs, OptionsReferenceMatchesTheRegistry) {
  EXPECT_EQ(readDoc("options.md"), optionsReferenceMarkdown())
      << "doc/options.md is stale: regenerate it with `agtrack options > doc/options.md`";
}

TEST(Docs, ColumnReferenceMatchesTheCsvWriter) {
  EXPECT_EQ(readDoc("columns.md"), csvColumnsMarkdown())
      << "doc/columns.md is stale: regenerate it with `agtrack columns > doc/columns.md`";
}

}  // namespace
}  // namespace agtrack
