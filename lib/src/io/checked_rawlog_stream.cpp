#include "checked_rawlog_stream.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace agtrack {

namespace {

constexpr size_t kBlock = 64 * 1024;

// An MRPT object header: one byte 0x80 | name length, the class name, one version byte.
const std::string kMovementHeader =
    std::string(1, static_cast<char>(0x80 | 22)) + "CActionRobotMovement2D";
// After the header and its version byte: int32 estimation method (0 odometry, 1 scan matching),
// and for scan matching the header of a pose PDF object.
constexpr size_t kMethodOffset = 23 + 1;
constexpr size_t kNeeded = kMethodOffset + 4 + 1 + 32;

bool isPosePdfHeader(const char* p, size_t available) {
  const auto len = static_cast<unsigned char>(p[0]) & 0x7f;
  if (available < 1 + static_cast<size_t>(len)) return false;
  std::string name(p + 1, len);
  if (name.rfind("mrpt::poses::", 0) == 0) name = name.substr(13);
  return name.rfind("CPosePDF", 0) == 0;
}

}  // namespace

CheckedRawlogStream::CheckedRawlogStream(mrpt::io::CStream& in) : in_(in) {}

bool CheckedRawlogStream::fill() {
  if (end_) return false;
  // Drop what was handed out and checked, keep a tail so headers across blocks are seen whole.
  const size_t keep_from = std::min(next_, checked_);
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(keep_from));
  next_ -= keep_from;
  checked_ -= keep_from;
  const size_t old = buffer_.size();
  buffer_.resize(old + kBlock);
  const size_t got = in_.Read(buffer_.data() + old, kBlock);
  buffer_.resize(old + got);
  if (got == 0) end_ = true;
  check(checked_);
  return got > 0;
}

void CheckedRawlogStream::check(size_t from) {
  // A header is checked once kNeeded bytes of it are in the buffer (or the input has ended).
  const size_t limit =
      end_ ? buffer_.size() : (buffer_.size() > kNeeded ? buffer_.size() - kNeeded : 0);
  size_t at = from;
  for (;;) {
    const auto it = std::search(buffer_.begin() + static_cast<std::ptrdiff_t>(at), buffer_.end(),
                                kMovementHeader.begin(), kMovementHeader.end());
    const auto found = static_cast<size_t>(it - buffer_.begin());
    if (it == buffer_.end() || found >= limit) break;
    const size_t avail = buffer_.size() - found;
    if (avail >= kMethodOffset + 4) {
      std::int32_t method = 0;
      std::memcpy(&method, &buffer_[found + kMethodOffset], 4);
      const size_t pdf = found + kMethodOffset + 4;
      const bool ok = method == 0 || (method == 1 && pdf < buffer_.size() &&
                                      isPosePdfHeader(&buffer_[pdf], buffer_.size() - pdf));
      const uint64_t offset = position_ + found - next_;
      if (!ok && offset < pending_at_) {
        pending_at_ = offset;
        pending_problem_ = "a CActionRobotMovement2D at byte " + std::to_string(offset) +
                           " has an invalid estimation method " + std::to_string(method) +
                           " (corrupt file)";
      }
    }
    at = found + 1;
  }
  checked_ = std::max(checked_, limit);
}

size_t CheckedRawlogStream::Read(void* buffer, size_t count) {
  auto* out = static_cast<char*>(buffer);
  size_t done = 0;
  while (done < count) {
    // Only checked bytes are handed out.
    if (next_ >= checked_ && !fill() && next_ >= buffer_.size()) break;
    const size_t ready = std::min(checked_, buffer_.size()) - next_;
    if (ready == 0) {
      if (end_) break;
      continue;
    }
    if (position_ == pending_at_) {
      problem_ = pending_problem_;
      throw std::runtime_error(problem_);
    }
    size_t n = std::min(ready, count - done);
    if (pending_at_ > position_)
      n = static_cast<size_t>(std::min<uint64_t>(n, pending_at_ - position_));
    std::memcpy(out + done, buffer_.data() + next_, n);
    next_ += n;
    done += n;
    position_ += n;
  }
  return done;
}

size_t CheckedRawlogStream::Write(const void*, size_t) {
  throw std::logic_error("CheckedRawlogStream is read-only");
}

uint64_t CheckedRawlogStream::Seek(int64_t, mrpt::io::CStream::TSeekOrigin) {
  throw std::logic_error("CheckedRawlogStream cannot seek");
}

uint64_t CheckedRawlogStream::getTotalBytesCount() const { return in_.getTotalBytesCount(); }

}  // namespace agtrack
