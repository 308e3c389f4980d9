#pragma once
// ZeroMQ sockets carrying MRPT-serialized objects (private to live/). A message is a topic frame
// followed by the object as mrpt::serialization's mrpt_send_to_zmq writes it (CArchive::
// WriteObject; one frame, or several that concatenate to it), so any MRPT program can read and
// write the streams.

#include <mrpt/serialization/CSerializable.h>

#include <chrono>
#include <string>
#include <vector>

#include "agtrack/io/config.hpp"

namespace agtrack::live {

using WallClock = std::chrono::steady_clock;

/// One ZeroMQ context; sockets close before it (declare it first).
class ZmqContext {
 public:
  ZmqContext();
  ~ZmqContext();
  ZmqContext(const ZmqContext&) = delete;
  ZmqContext& operator=(const ZmqContext&) = delete;
  void* get() const { return ctx_; }

 private:
  void* ctx_;
};

/// A PUB or SUB socket. SUB sockets subscribe to their topic; both linger at most 100 ms.
class ZmqSocket {
 public:
  enum class Kind { kPub, kSub };
  /// Binds (`bind`) or connects `endpoint`; throws std::runtime_error naming it.
  ZmqSocket(const ZmqContext& ctx, Kind kind, const std::string& endpoint, bool bind,
            std::string topic);
  ~ZmqSocket();
  ZmqSocket(const ZmqSocket&) = delete;
  ZmqSocket& operator=(const ZmqSocket&) = delete;
  void* get() const { return sock_; }
  const std::string& topic() const { return topic_; }

  /// Sends the topic frame and `obj`; false when the socket would block (message dropped).
  bool send(const mrpt::serialization::CSerializable& obj);

  /// What receive() got.
  enum class Received { kNone, kObject, kMalformed };
  /// Reads one message without waiting. kObject: `obj` holds the decoded object; kMalformed:
  /// wrong topic, oversized, truncated or undecodable (never throws for bad bytes).
  Received receive(mrpt::serialization::CSerializable::Ptr& obj, std::size_t max_bytes);

 private:
  void* sock_ = nullptr;
  std::string topic_;
};

/// Waits up to `timeout` for any of `socks` to be readable; false on timeout or a signal.
bool waitReadable(const std::vector<ZmqSocket*>& socks, std::chrono::microseconds timeout);

/// The validated [live] settings.
struct LiveSettings {
  std::string pose_endpoint, target_endpoint, command_endpoint;
  std::string pose_topic, target_topic, command_topic;
  double timeout_s = 0.25;
  double give_up_s = 5.0;
  std::size_t max_message_bytes = 65536;
};

/// [live] from a config; endpoints HOST:PORT become tcp://HOST:PORT. Throws ConfigError naming
/// the key for a malformed endpoint or topic, or give_up_s < timeout_s.
LiveSettings liveSettingsFromConfig(const Config& config);

}  // namespace agtrack::live
