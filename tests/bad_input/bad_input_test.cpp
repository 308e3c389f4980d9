// The bad-input corpus (cases.txt): each hostile input must end in a clean error with the
// expected exit code and a message naming what is wrong, within 10 s and 1 GB, leaving nothing
// that looks like a finished run. Plus the races and kills a table cannot express.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <zlib.h>

#include <csignal>
#include <fstream>
#include <sstream>

#include "bad_input_runner.hpp"

namespace agtrack::test {
namespace {

namespace fs = std::filesystem;

constexpr long kMaxRssMb = 1024;

struct Case {
  std::string name;
  int exit_code = 0;
  std::vector<std::string> tokens;  // all must appear in stderr
  std::string args;                 // unexpanded
  int line = 0;
};

// gtest prints a parameter in test names and failures; the case name says it all.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

std::vector<std::string> split(const std::string& s, const std::string& sep) {
  std::vector<std::string> out;
  size_t from = 0;
  for (;;) {
    const size_t at = s.find(sep, from);
    out.push_back(trim(s.substr(from, at == std::string::npos ? std::string::npos : at - from)));
    if (at == std::string::npos) return out;
    from = at + sep.size();
  }
}

std::vector<Case> loadCases() {
  std::ifstream in(std::string(AGTRACK_SOURCE_DIR) + "/tests/bad_input/cases.txt");
  std::vector<Case> cases;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    const auto f = split(line, " | ");
    if (f.size() != 4) throw std::runtime_error("cases.txt:" + std::to_string(n) + ": 4 fields");
    Case c;
    c.name = f[0];
    c.exit_code = std::stoi(f[1]);
    c.tokens = split(f[2], " && ");
    c.args = f[3];
    c.line = n;
    cases.push_back(c);
  }
  return cases;
}

// C-like escapes: \n \t \r \0 \\ \xHH.
std::string unescape(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '\\' || i + 1 == s.size()) {
      out += s[i];
      continue;
    }
    const char e = s[++i];
    if (e == 'n') out += '\n';
    if (e == 't') out += '\t';
    if (e == 'r') out += '\r';
    if (e == '0') out += '\0';
    if (e == '\\') out += '\\';
    if (e == 'x') {
      out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    }
  }
  return out;
}

std::string readMaybeGzipped(const fs::path& path) {
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) throw std::runtime_error("cannot open " + path.string());
  std::string data;
  char buf[65536];
  int n = 0;
  while ((n = gzread(f, buf, sizeof buf)) > 0) data.append(buf, static_cast<size_t>(n));
  gzclose(f);
  return data;
}

void writeFile(const fs::path& path, const std::string& data) {
  std::ofstream(path, std::ios::binary) << data;
}

// Expands one <<kind:...>> placeholder into a path or text inside `scratch`.
std::string expand(const std::string& spec, const fs::path& scratch) {
  const auto parts = split(spec, ":");
  const std::string& kind = parts[0];
  const fs::path src(AGTRACK_SOURCE_DIR);
  if (kind == "out") return (scratch / "out").string();
  if (kind == "scratch") return scratch.string();
  if (kind == "src") return src.string();
  const fs::path target = scratch / parts.at(1);
  if (kind == "write" || kind == "repeat") {
    const size_t head = kind.size() + parts[1].size() + 2;
    std::string text = spec.substr(head);
    size_t count = 1;
    if (kind == "repeat") {
      count = std::stoul(parts[2]);
      text = text.substr(parts[2].size() + 1);
    }
    const std::string unit = unescape(text);
    std::string data;
    data.reserve(unit.size() * count);
    for (size_t i = 0; i < count; ++i) data += unit;
    writeFile(target, data);
  } else if (kind == "sparse") {
    writeFile(target, "");
    fs::resize_file(target, std::stoull(parts.at(2)));
  } else if (kind == "flip") {
    std::string data = readMaybeGzipped(src / parts.at(2));
    const size_t offset = std::stoul(parts.at(3), nullptr, 0);
    data.at(offset) = static_cast<char>(data.at(offset) ^ std::stoi(parts.at(4), nullptr, 0));
    writeFile(target, data);
  } else if (kind == "dir") {
    fs::create_directories(target);
  } else if (kind == "fifo") {
    mkfifo(target.c_str(), 0600);
  } else {
    throw std::runtime_error("unknown placeholder <<" + spec + ">>");
  }
  return target.string();
}

// Splits on blanks outside <<...>> and '...' and expands the placeholders.
std::vector<std::string> expandArgs(const std::string& line, const fs::path& scratch) {
  std::vector<std::string> args;
  std::string cur;
  bool have = false, quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    if (!quoted && line.compare(i, 2, "<<") == 0) {
      const size_t end = line.find(">>", i + 2);
      if (end == std::string::npos) throw std::runtime_error("unclosed << in " + line);
      cur += expand(line.substr(i + 2, end - i - 2), scratch);
      have = true;
      i = end + 1;
    } else if (line[i] == '\'') {
      quoted = !quoted;
      have = true;
    } else if (!quoted && (line[i] == ' ' || line[i] == '\t')) {
      if (have) args.push_back(cur);
      cur.clear();
      have = false;
    } else {
      cur += line[i];
      have = true;
    }
  }
  if (have) args.push_back(cur);
  return args;
}

fs::path freshScratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("agtrack_bad_input_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// What every clean error looks like: our own message, no crash report, no finished run.
void expectCleanFailure(const ProcessResult& r, const fs::path& scratch) {
  EXPECT_FALSE(r.timed_out) << "still running after the time limit";
  EXPECT_EQ(r.signal, 0) << "killed by signal " << r.signal << "\n" << r.err;
  EXPECT_LT(r.max_rss_mb, kMaxRssMb) << "peak RSS " << r.max_rss_mb << " MB";
  EXPECT_EQ(r.err.rfind("agtrack: ", 0), 0u) << r.err;
  for (const char* crash : {"__libc_start_main", "terminate called", "Sanitizer",
                            "runtime error:", "Message:", "Call stack"}) {
    EXPECT_EQ(r.err.find(crash), std::string::npos) << "crash report or MRPT dump:\n" << r.err;
  }
  EXPECT_TRUE(finishedRunMarkers(scratch).empty()) << "a metrics.json was left behind";
}

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, FailsCleanlyNamingTheCause) {
  const Case& c = GetParam();
  const fs::path scratch = freshScratch(c.name);
  const ProcessResult r =
      runAppProcess(expandArgs(c.args, scratch), scratch, {}, Launch::kForkedLibrary);
  SCOPED_TRACE("cases.txt:" + std::to_string(c.line) + " " + c.name + ": " + c.args);
  EXPECT_EQ(r.exit_code, c.exit_code) << r.err;
  for (const auto& token : c.tokens) {
    EXPECT_NE(r.err.find(token), std::string::npos) << "stderr lacks '" << token << "':\n" << r.err;
  }
  expectCleanFailure(r, scratch);
  fs::remove_all(scratch);
}

// The corpus runs in forks of this process (Launch::kForkedLibrary); the executable a user
// starts must end every case the same way. One case in kSampleEvery, spread over the file, runs
// both ways: the same exit code and the same stderr, byte for byte.
TEST(BadInputExecutable, EndsTheSampledCasesAsTheForkedRunsDo) {
  constexpr size_t kSampleEvery = 16;
  const std::vector<Case> cases = loadCases();
  size_t compared = 0;
  for (size_t i = 0; i < cases.size(); i += kSampleEvery) {
    const Case& c = cases[i];
    SCOPED_TRACE("cases.txt:" + std::to_string(c.line) + " " + c.name);
    ProcessResult runs[2];
    for (const Launch launch : {Launch::kForkedLibrary, Launch::kExecutable}) {
      const fs::path scratch = freshScratch(c.name);
      runs[launch == Launch::kExecutable] =
          runAppProcess(expandArgs(c.args, scratch), scratch, {}, launch);
      fs::remove_all(scratch);
    }
    EXPECT_EQ(runs[1].exit_code, runs[0].exit_code);
    EXPECT_EQ(runs[1].signal, runs[0].signal);
    EXPECT_EQ(runs[1].err, runs[0].err);
    ++compared;
  }
  EXPECT_GE(compared, cases.size() / kSampleEvery);
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(loadCases()),
                         [](const ::testing::TestParamInfo<Case>& param) {
                           return param.param.name;
                         });

}  // namespace
}  // namespace agtrack::test
