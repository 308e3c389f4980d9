#include "zmq_link.hpp"

#include <mrpt/io/CMemoryStream.h>
#include <mrpt/serialization/CArchive.h>
#include <zmq.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "io/allocation_cap.hpp"
#include "io/option_bindings.hpp"

namespace agtrack::live {

ZmqContext::ZmqContext() : ctx_(zmq_ctx_new()) {
  if (!ctx_) throw std::runtime_error("cannot create a ZeroMQ context");
}
ZmqContext::~ZmqContext() { zmq_ctx_term(ctx_); }

ZmqSocket::ZmqSocket(const ZmqContext& ctx, Kind kind, const std::string& endpoint, bool bind,
                     std::string topic)
    : sock_(zmq_socket(ctx.get(), kind == Kind::kPub ? ZMQ_PUB : ZMQ_SUB)),
      topic_(std::move(topic)) {
  if (!sock_) throw std::runtime_error("cannot create a ZeroMQ socket");
  const int linger_ms = 100;
  zmq_setsockopt(sock_, ZMQ_LINGER, &linger_ms, sizeof linger_ms);
  // Room for a burst of a few seconds at 50 Hz per peer; beyond it ZeroMQ drops silently.
  const int hwm = 10000;
  zmq_setsockopt(sock_, kind == Kind::kPub ? ZMQ_SNDHWM : ZMQ_RCVHWM, &hwm, sizeof hwm);
  if (kind == Kind::kSub) {
    // Everything is received and the topic checked here, so that foreign messages are counted.
    zmq_setsockopt(sock_, ZMQ_SUBSCRIBE, "", 0);
  }
  const int rc = bind ? zmq_bind(sock_, endpoint.c_str()) : zmq_connect(sock_, endpoint.c_str());
  if (rc != 0) {
    const std::string why = zmq_strerror(zmq_errno());
    zmq_close(sock_);
    throw std::runtime_error(std::string("cannot ") + (bind ? "bind " : "connect ") + endpoint +
                             ": " + why);
  }
}

ZmqSocket::~ZmqSocket() { zmq_close(sock_); }

bool ZmqSocket::send(const mrpt::serialization::CSerializable& obj) {
  if (zmq_send(sock_, topic_.data(), topic_.size(), ZMQ_SNDMORE | ZMQ_DONTWAIT) < 0) return false;
  // The bytes of MRPT's mrpt_send_to_zmq (CArchive::WriteObject in one frame); its header does
  // not compile against MRPT 2.5's CMemoryStream, so the frame is built here.
  mrpt::io::CMemoryStream buf;
  auto ar = mrpt::serialization::archiveFrom(buf);
  ar.WriteObject(&obj);
  const auto n = static_cast<std::size_t>(buf.getTotalBytesCount());
  return zmq_send(sock_, buf.getRawBufferData(), n, ZMQ_DONTWAIT) == static_cast<int>(n);
}

namespace {

enum class Frames { kNone, kComplete, kBad };

// Reads one message (if any) into its topic and payload (at most `max_bytes`; the frames of a
// larger one are consumed). kBad: too large, or no payload frame.
Frames readFrames(void* sock, std::string& first, std::string& payload, std::size_t max_bytes) {
  bool ok = true;
  int part = 0;
  int more = 1;
  while (more) {
    zmq_msg_t msg;
    zmq_msg_init(&msg);
    if (zmq_msg_recv(&msg, sock, part == 0 ? ZMQ_DONTWAIT : 0) < 0) {
      zmq_msg_close(&msg);
      return part == 0 ? Frames::kNone : Frames::kBad;
    }
    const auto* data = static_cast<const char*>(zmq_msg_data(&msg));
    const std::size_t n = zmq_msg_size(&msg);
    if (part == 0) {
      first.assign(data, std::min<std::size_t>(n, 256));
    } else if (ok && payload.size() + n <= max_bytes) {
      payload.append(data, n);
    } else {
      ok = false;
    }
    more = zmq_msg_more(&msg);
    zmq_msg_close(&msg);
    ++part;
  }
  return ok && part > 1 ? Frames::kComplete : Frames::kBad;
}

}  // namespace

ZmqSocket::Received ZmqSocket::receive(mrpt::serialization::CSerializable::Ptr& obj,
                                       std::size_t max_bytes) {
  std::string topic, payload;
  const Frames f = readFrames(sock_, topic, payload, max_bytes);
  if (f == Frames::kNone) return Received::kNone;
  if (f == Frames::kBad || topic != topic_) return Received::kMalformed;
  try {
    // A corrupted length field must not ask for gigabytes (see allocation_cap.hpp).
    const AllocationCap cap(4 * max_bytes + 4096, 64 * max_bytes + 65536);
    mrpt::io::CMemoryStream buf;
    buf.assignMemoryNotOwn(payload.data(), payload.size());
    auto ar = mrpt::serialization::archiveFrom(buf);
    obj = ar.ReadObject();
    if (!obj || buf.getPosition() != payload.size()) return Received::kMalformed;
  } catch (const std::exception&) {
    return Received::kMalformed;
  }
  return Received::kObject;
}

bool waitReadable(const std::vector<ZmqSocket*>& socks, std::chrono::microseconds timeout) {
  zmq_pollitem_t items[4];
  const int n = static_cast<int>(std::min<std::size_t>(socks.size(), 4));
  for (int i = 0; i < n; ++i)
    items[i] = {socks[static_cast<std::size_t>(i)]->get(), 0, ZMQ_POLLIN, 0};
  const long ms = static_cast<long>((timeout.count() + 999) / 1000);
  return zmq_poll(items, n, ms) > 0;
}

namespace {

// HOST:PORT (TCP). ZeroMQ's tcp://HOST:PORT cannot be written in an ini file, where `//`
// starts a comment.
std::string endpoint(const Config& c, const std::string& key, const std::string& e) {
  const auto colon = e.rfind(':');
  const std::string host = colon == std::string::npos ? "" : e.substr(0, colon);
  const std::string port = colon == std::string::npos ? "" : e.substr(colon + 1);
  bool ok = !host.empty() && host.size() <= 253 && !port.empty() && port.size() <= 5;
  for (const char ch : host)
    ok =
        ok && (std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '-' || ch == '*');
  for (const char ch : port) ok = ok && std::isdigit(static_cast<unsigned char>(ch));
  if (ok) ok = std::stoi(port) >= 1 && std::stoi(port) <= 65535;
  if (!ok) {
    throw ConfigError(c.source() + " [live] " + key + " = '" + e +
                      "': expected HOST:PORT (TCP, e.g. 127.0.0.1:5601; port 1-65535; no "
                      "tcp:// prefix, `//` starts a comment in ini files)");
  }
  return "tcp://" + e;
}

std::string topic(const Config& c, const std::string& key, const std::string& t) {
  bool printable = !t.empty() && t.size() <= 64;
  for (const char ch : t) printable = printable && ch > ' ' && ch < 127;
  if (!printable) {
    throw ConfigError(c.source() + " [live] " + key + " = '" + t +
                      "': expected 1 to 64 printable characters without spaces");
  }
  return t;
}

}  // namespace

LiveSettings liveSettingsFromConfig(const Config& c) {
  const LiveOptions o = liveOptions(c);
  LiveSettings s;
  s.pose_endpoint = endpoint(c, "pose_endpoint", o.pose_endpoint);
  s.target_endpoint = endpoint(c, "target_endpoint", o.target_endpoint);
  s.command_endpoint = endpoint(c, "command_endpoint", o.command_endpoint);
  s.pose_topic = topic(c, "pose_topic", o.pose_topic);
  s.target_topic = topic(c, "target_topic", o.target_topic);
  s.command_topic = topic(c, "command_topic", o.command_topic);
  s.timeout_s = o.timeout_s;
  s.give_up_s = o.give_up_s;
  s.max_message_bytes = static_cast<std::size_t>(o.max_message_bytes);
  if (s.give_up_s < s.timeout_s) {
    throw ConfigError(c.source() + " [live] give_up_s = " + std::to_string(s.give_up_s) +
                      ": must be at least timeout_s = " + std::to_string(s.timeout_s));
  }
  return s;
}

}  // namespace agtrack::live
