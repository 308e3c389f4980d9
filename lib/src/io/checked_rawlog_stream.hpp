#pragma once
// The byte stream of a rawlog, read ahead in blocks and checked for the fields that MRPT's own
// decoders trust blindly, before MRPT sees them (private to io/).
//
// MRPT 2.5's CActionRobotMovement2D::serializeFrom reads its estimation method as a plain int
// and, for anything but odometry, reads a pose PDF whose absence it does not check: a corrupt
// method field (one flipped bit) makes it dereference a null pointer. Odometry actions are what
// an SF-format rawlog reference consists of, so such an entry is rejected here instead.

#include <mrpt/io/CStream.h>

#include <cstdint>
#include <string>
#include <vector>

namespace agtrack {

class CheckedRawlogStream : public mrpt::io::CStream {
 public:
  /// Reads from `in`. A failed check throws (std::runtime_error) when the decoder reaches the bad
  /// bytes, so the entry being read is the one at fault; problem() keeps the finding.
  explicit CheckedRawlogStream(mrpt::io::CStream& in);

  size_t Read(void* buffer, size_t count) override;
  size_t Write(const void* buffer, size_t count) override;
  uint64_t Seek(int64_t offset, mrpt::io::CStream::TSeekOrigin origin) override;
  uint64_t getTotalBytesCount() const override;
  /// Bytes handed out so far (the decompressed offset).
  uint64_t getPosition() const override { return position_; }
  /// What a failed check found ("" when none failed).
  const std::string& problem() const { return problem_; }

 private:
  bool fill();  // appends a block; false at the end of the input
  void check(size_t from);

  mrpt::io::CStream& in_;
  std::string problem_;
  std::string pending_problem_;       // found ahead, raised when reached
  uint64_t pending_at_ = UINT64_MAX;  // stream offset of the bad header
  std::vector<char> buffer_;          // read ahead, not yet handed out
  size_t next_ = 0;                   // first byte of buffer_ not yet handed out
  size_t checked_ = 0;                // buffer_[0, checked_) has been scanned
  uint64_t position_ = 0;
  bool end_ = false;
};

}  // namespace agtrack
