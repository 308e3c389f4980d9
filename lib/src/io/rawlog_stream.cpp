#include "rawlog_stream.hpp"

#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/serialization/CArchive.h>

#include "agtrack/io/path_loader.hpp"
#include "input_file.hpp"

namespace agtrack {

namespace {

// MRPT exceptions carry a banner, "Message: ...", a location and a backtrace: keep the message.
std::string mrptMessage(const std::string& s) {
  const auto m = s.find("Message:");
  const std::string line = m == std::string::npos ? s : s.substr(m + 8);
  const auto b = line.find_first_not_of(' ');
  const std::string rest = b == std::string::npos ? line : line.substr(b);
  return rest.substr(0, rest.find('\n'));
}

}  // namespace

void forEachRawlogEntry(
    const std::string& path,
    const std::function<void(const mrpt::serialization::CSerializable::Ptr&, size_t)>& visit) {
  checkInputFile(path, "a rawlog", kMaxRawlogBytes, InputKind::kData);
  mrpt::io::CFileGZInputStream file;
  if (!file.open(path)) throw DataError(path + ": cannot open rawlog");
  auto archive = mrpt::serialization::archiveFrom(file);
  for (size_t entry = 0;; ++entry) {
    const uint64_t start = file.getPosition();
    mrpt::serialization::CSerializable::Ptr obj;
    try {
      obj = archive.ReadObject();
    } catch (const mrpt::serialization::CExceptionEOF&) {
      if (file.getPosition() == start) return;  // clean end between entries
      throw DataError(path + ": rawlog entry " + std::to_string(entry) +
                      " is truncated (file ends inside it)");
    } catch (const std::exception& e) {
      throw DataError(path + ": rawlog entry " + std::to_string(entry) +
                      " cannot be read (corrupt or truncated file): " + mrptMessage(e.what()));
    }
    if (obj) visit(obj, entry);
  }
}

}  // namespace agtrack
