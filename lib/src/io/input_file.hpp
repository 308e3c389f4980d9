#pragma once
// Opening user-supplied input files (configs, text paths, run tables, rawlogs) safely: only
// regular files, never more than a size cap, so that a directory, /dev/zero, a named pipe, a
// /proc entry or a huge (sparse) file is an immediate, clear error instead of a hang, an endless
// read or a silent empty input (private to io/).

#include <cstdint>
#include <string>

namespace agtrack {

/// Size caps of the inputs agtrack reads.
inline constexpr std::uintmax_t kMaxConfigBytes = std::uintmax_t{1} << 20;     // 1 MiB
inline constexpr std::uintmax_t kMaxTextPathBytes = std::uintmax_t{64} << 20;  // 64 MiB
inline constexpr std::uintmax_t kMaxRunCsvBytes = std::uintmax_t{512} << 20;   // 512 MiB
inline constexpr std::uintmax_t kMaxRawlogBytes = std::uintmax_t{2} << 30;     // 2 GiB on disk

/// How a failure is reported: a config file is a ConfigError, anything else a DataError.
enum class InputKind { kConfig, kData };

/// Checks that `path` names a regular file of at most `max_bytes` and returns its size. Throws
/// (ConfigError or DataError by `kind`) naming the path, `what` it should be, and the problem.
std::uintmax_t checkInputFile(const std::string& path, const std::string& what,
                              std::uintmax_t max_bytes, InputKind kind);

/// Reads the whole file after the checks of checkInputFile. Also rejects a file whose content
/// does not match its reported size (/proc and /sys entries report 0 or 4096 bytes).
std::string readInputFile(const std::string& path, const std::string& what,
                          std::uintmax_t max_bytes, InputKind kind);

/// "12.3 MiB", "512 bytes": sizes in messages.
std::string describeBytes(std::uintmax_t bytes);

}  // namespace agtrack
