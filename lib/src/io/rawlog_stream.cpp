#include "rawlog_stream.hpp"

#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/serialization/CArchive.h>

#include <cstring>

#include "agtrack/io/path_loader.hpp"
#include "allocation_cap.hpp"
#include "checked_rawlog_stream.hpp"
#include "error_text.hpp"
#include "input_file.hpp"

namespace agtrack {

namespace {

// Largest single buffer one entry may need: a megapixel image or point cloud is a few tens of
// MiB; a corrupt length asks for gigabytes. And the most one entry may allocate in all (a
// corrupt observation count in a sensory frame grows a deque chunk by chunk).
constexpr std::size_t kMaxRawlogAllocation = std::size_t{256} << 20;
constexpr std::size_t kMaxRawlogEntryAllocations = std::size_t{256} << 20;
constexpr std::uint64_t kMaxRawlogDecodedBytes = std::uint64_t{8} << 30;
constexpr std::size_t kMaxRawlogEntries = 20000000;

}  // namespace

void forEachRawlogEntry(
    const std::string& path,
    const std::function<void(const mrpt::serialization::CSerializable::Ptr&, size_t)>& visit) {
  checkInputFile(path, "a rawlog", kMaxRawlogBytes, InputKind::kData);
  mrpt::io::CFileGZInputStream file;
  if (!file.open(path)) throw DataError(path + ": cannot open rawlog");
  CheckedRawlogStream stream(file);
  auto archive = mrpt::serialization::archiveFrom(stream);
  for (size_t entry = 0;; ++entry) {
    const uint64_t start = stream.getPosition();
    const std::string where = path + ": rawlog entry " + std::to_string(entry);
    if (start > kMaxRawlogDecodedBytes) {
      throw DataError(where + ": more than " + describeBytes(kMaxRawlogDecodedBytes) +
                      " of decompressed data (a compressed bomb?)");
    }
    if (entry >= kMaxRawlogEntries) {
      throw DataError(where + ": more than " + std::to_string(kMaxRawlogEntries) + " entries");
    }
    mrpt::serialization::CSerializable::Ptr obj;
    AllocationCap cap(kMaxRawlogAllocation, kMaxRawlogEntryAllocations);
    try {
      obj = archive.ReadObject();
    } catch (const mrpt::serialization::CExceptionEOF&) {
      if (!stream.problem().empty()) throw DataError(where + ": " + stream.problem());
      if (stream.getPosition() == start) return;  // clean end between entries
      throw DataError(where + " is truncated (file ends inside it)");
    } catch (const std::exception& e) {
      if (!stream.problem().empty()) throw DataError(where + ": " + stream.problem());
      if (cap.refusedTotal()) {
        throw DataError(where + " is corrupt: decoding it needs more than " +
                        describeBytes(kMaxRawlogEntryAllocations) +
                        " of memory in all (a length or count field is too large)");
      }
      if (cap.refused() > 0) {
        throw DataError(where + " is corrupt: a length field asks for " +
                        describeBytes(cap.refused()) + " (more than " +
                        describeBytes(kMaxRawlogAllocation) + " in one piece)");
      }
      throw DataError(where +
                      " cannot be read (corrupt or truncated file): " + errorMessageOnly(e.what()));
    }
    if (!obj) throw DataError(where + " is an empty (null) object: corrupt file");
    visit(obj, entry);
  }
}

bool decodedBool(const bool& stored, const std::string& where, const char* field) {
  unsigned char byte = 0;
  std::memcpy(&byte, &stored, 1);
  if (byte > 1) {
    throw DataError(where + " is corrupt: " + field + " holds the byte " + std::to_string(byte) +
                    ", not a bool (0 or 1)");
  }
  return byte == 1;
}

}  // namespace agtrack
