#include "input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "agtrack/io/config.hpp"
#include "agtrack/io/path_loader.hpp"

namespace agtrack {

namespace {

[[noreturn]] void fail(InputKind kind, const std::string& message) {
  if (kind == InputKind::kConfig) throw ConfigError(message);
  throw DataError(message);
}

// Closes the descriptor on every path out.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

const char* fileTypeName(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a named pipe";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a plain file";
}

// Opens without blocking (a named pipe would wait for a writer) and checks type and size.
int openChecked(const std::string& path, const std::string& what, std::uintmax_t max_bytes,
                InputKind kind, std::uintmax_t& size) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) fail(kind, path + ": cannot open " + what + ": " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int e = errno;
    ::close(fd);
    fail(kind, path + ": cannot inspect " + what + ": " + std::strerror(e));
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    fail(kind, path + ": not a regular file (" + fileTypeName(st.st_mode) + "); expected " + what);
  }
  size = static_cast<std::uintmax_t>(st.st_size);
  if (size > max_bytes) {
    ::close(fd);
    fail(kind, path + ": too large for " + what + " (" + describeBytes(size) + ", at most " +
                   describeBytes(max_bytes) + ")");
  }
  return fd;
}

}  // namespace

std::string describeBytes(std::uintmax_t bytes) {
  if (bytes < 1024) return std::to_string(bytes) + " bytes";
  const char* units[] = {"KiB", "MiB", "GiB", "TiB"};
  double v = static_cast<double>(bytes) / 1024.0;
  int u = 0;
  while (v >= 1024.0 && u < 3) {
    v /= 1024.0;
    ++u;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f %s", v, units[u]);
  return buf;
}

std::uintmax_t checkInputFile(const std::string& path, const std::string& what,
                              std::uintmax_t max_bytes, InputKind kind) {
  std::uintmax_t size = 0;
  const Descriptor fd(openChecked(path, what, max_bytes, kind, size));
  return size;
}

std::string readInputFile(const std::string& path, const std::string& what,
                          std::uintmax_t max_bytes, InputKind kind) {
  std::uintmax_t size = 0;
  const Descriptor fd(openChecked(path, what, max_bytes, kind, size));
  std::string data(static_cast<size_t>(size), '\0');
  size_t got = 0;
  // One byte more than reported: a file that grows or lies about its size is detected.
  char extra = 0;
  for (;;) {
    const bool in_data = got < data.size();
    const ssize_t n =
        ::read(fd.get(), in_data ? &data[got] : &extra, in_data ? data.size() - got : 1);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail(kind, path + ": read error: " + std::strerror(errno));
    if (n == 0) break;
    if (!in_data) {
      got = data.size() + 1;
      break;
    }
    got += static_cast<size_t>(n);
  }
  if (got != data.size()) {
    fail(kind, path + ": not a regular file (its size changes while it is read: a /proc or /sys " +
                   "entry?); expected " + what);
  }
  return data;
}

}  // namespace agtrack
