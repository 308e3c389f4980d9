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

TEST(Docs, LayerTableMatchesTheBuild) {
  // CMake writes the layer table from lib/CMakeLists.txt (lib/layers.cmake); doc/design.md
  // holds a copy between two markers.
  std::ifstream f(std::string(AGTRACK_BINARY_DIR) + "/doc/layers.md");
  ASSERT_TRUE(f) << "the build tree has no doc/layers.md";
  std::stringstream generated;
  generated << f.rdbuf();
  const std::string design = readDoc("design.md");
  const std::string begin =
      "<!-- layers: generated from lib/CMakeLists.txt, copy of build/doc/layers.md -->\n";
  const std::string end = "<!-- end of layers -->";
  const size_t a = design.find(begin);
  const size_t b = design.find(end);
  ASSERT_NE(a, std::string::npos) << "doc/design.md has no layer table marker";
  ASSERT_NE(b, std::string::npos) << "doc/design.md has no end-of-layers marker";
  EXPECT_EQ(design.substr(a + begin.size(), b - a - begin.size()), generated.str())
      << "doc/design.md's layer table is stale: copy build/doc/layers.md between its markers";
}

TEST(Docs, ColumnReferenceMatchesTheCsvWriter) {
  EXPECT_EQ(readDoc("columns.md"), csvColumnsMarkdown())
      << "doc/columns.md is stale: regenerate it with `agtrack columns > doc/columns.md`";
}

}  // namespace
}  // namespace agtrack
