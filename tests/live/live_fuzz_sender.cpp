// Sends N malformed, truncated, stale or foreign messages to a running `agtrack live` on its
// pose and target streams (it binds the two endpoints as XPUB and waits for live to subscribe).
// Usage: live_fuzz_sender POSE_ENDPOINT TARGET_ENDPOINT N SEED. Exit 0 when all were sent.
#include <mrpt/io/CMemoryStream.h>
#include <mrpt/kinematics/CVehicleVelCmd_DiffDriven.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationRobotPose.h>
#include <mrpt/serialization/CArchive.h>
#include <zmq.h>

#include <cmath>
#include <iostream>
#include <random>
#include <string>

namespace {

std::string serialize(const mrpt::serialization::CSerializable& obj) {
  mrpt::io::CMemoryStream buf;
  auto ar = mrpt::serialization::archiveFrom(buf);
  ar.WriteObject(&obj);
  return std::string(static_cast<const char*>(buf.getRawBufferData()),
                     static_cast<std::size_t>(buf.getTotalBytesCount()));
}

// A pose that would be accepted but for its time stamp (`age_s` old).
std::string odometry(double age_s, double x = 1.0) {
  mrpt::obs::CObservationOdometry odo;
  odo.timestamp = mrpt::Clock::fromDouble(mrpt::Clock::toDouble(mrpt::Clock::now()) - age_s);
  odo.odometry = mrpt::poses::CPose2D(x, 2.0, 0.3);
  return serialize(odo);
}

bool waitSubscribed(void* xpub) {
  zmq_pollitem_t item{xpub, 0, ZMQ_POLLIN, 0};
  if (zmq_poll(&item, 1, 10000) <= 0) return false;
  char buf[256];
  return zmq_recv(xpub, buf, sizeof buf, 0) >= 1;
}

// Message i: topic frame + payload frame(s) of one of eight kinds, none acceptable.
void sendOne(void* sock, const std::string& topic, int i, std::mt19937& rng) {
  std::uniform_int_distribution<int> byte(0, 255);
  const std::string valid = odometry(0.0);
  std::string payload;
  std::string t = topic;
  switch (i % 8) {
    case 0:  // random bytes
      payload.resize(std::uniform_int_distribution<std::size_t>(0, 300)(rng));
      for (auto& c : payload) c = static_cast<char>(byte(rng));
      break;
    case 1:  // a valid message cut short
      payload =
          valid.substr(0, std::uniform_int_distribution<std::size_t>(0, valid.size() - 1)(rng));
      break;
    case 2: {  // the wrong class (a command on a pose stream)
      mrpt::kinematics::CVehicleVelCmd_DiffDriven cmd;
      payload = serialize(cmd);
      break;
    }
    case 3:  // the wrong topic
      t = "NOT_" + topic;
      payload = valid;
      break;
    case 4:  // topic frame only
      zmq_send(sock, t.data(), t.size(), 0);
      return;
    case 5:  // an hour old: stale
      payload = odometry(3600.0);
      break;
    case 6:  // from an hour ahead
      payload = odometry(-3600.0);
      break;
    default:  // non-finite pose
      payload = odometry(0.0, std::nan(""));
      break;
  }
  zmq_send(sock, t.data(), t.size(), ZMQ_SNDMORE);
  zmq_send(sock, payload.data(), payload.size(), 0);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::cerr << "usage: live_fuzz_sender POSE_ENDPOINT TARGET_ENDPOINT N SEED\n";
    return 2;
  }
  void* ctx = zmq_ctx_new();
  void* socks[2];
  const std::string topics[2] = {"AMR_POSE", "UAV_POSE"};
  for (int s = 0; s < 2; ++s) {
    socks[s] = zmq_socket(ctx, ZMQ_XPUB);
    const int hwm = 0, linger = 5000;
    zmq_setsockopt(socks[s], ZMQ_SNDHWM, &hwm, sizeof hwm);
    zmq_setsockopt(socks[s], ZMQ_LINGER, &linger, sizeof linger);
    if (zmq_bind(socks[s], argv[1 + s]) != 0 || !waitSubscribed(socks[s])) {
      std::cerr << "live_fuzz_sender: no subscriber on " << argv[1 + s] << "\n";
      return 1;
    }
  }
  const int n = std::stoi(argv[3]);
  std::mt19937 rng(static_cast<unsigned>(std::stoul(argv[4])));
  for (int i = 0; i < n; ++i) sendOne(socks[i % 2], topics[i % 2], i / 2, rng);
  for (void* s : socks) zmq_close(s);
  zmq_ctx_term(ctx);  // waits (linger) until everything is sent
  std::cout << "live_fuzz_sender: " << n << " messages sent\n";
  return 0;
}
