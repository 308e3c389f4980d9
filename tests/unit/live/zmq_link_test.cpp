#include "live/zmq_link.hpp"

#include <gtest/gtest.h>
#include <mrpt/io/CMemoryStream.h>
#include <mrpt/kinematics/CVehicleVelCmd_DiffDriven.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationRobotPose.h>
#include <mrpt/serialization/CArchive.h>
#include <zmq.h>

#include <thread>

#include "agtrack/io/config.hpp"
#include "live/messages.hpp"

namespace agtrack::live {
namespace {

Config liveConfig(const std::string& overrides) {
  Config c = Config::fromText("[live]\n" + overrides + "\n", "live.ini");
  return c;
}

TEST(LiveSettings, DefaultsAreLoopbackEndpoints) {
  const LiveSettings s = liveSettingsFromConfig(liveConfig(""));
  EXPECT_EQ(s.pose_endpoint, "tcp://127.0.0.1:5601");
  EXPECT_EQ(s.target_topic, "UAV_POSE");
  EXPECT_DOUBLE_EQ(s.timeout_s, 0.25);
}

TEST(LiveSettings, RejectsAnOutOfRangePortNamingTheKey) {
  try {
    liveSettingsFromConfig(liveConfig("pose_endpoint = 127.0.0.1:99999"));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("live.ini [live] pose_endpoint"), std::string::npos)
        << e.what();
  }
}

TEST(LiveSettings, AUrlInAnIniFileLosesItsCommentAndIsRejected) {
  EXPECT_THROW(liveSettingsFromConfig(liveConfig("pose_endpoint = tcp://127.0.0.1:5601")),
               ConfigError);
  EXPECT_EQ(liveSettingsFromConfig(liveConfig("pose_endpoint = robot-1.lan:7000")).pose_endpoint,
            "tcp://robot-1.lan:7000");
}

TEST(LiveSettings, RejectsATopicWithSpacesAndGiveUpBeforeTimeout) {
  EXPECT_THROW(liveSettingsFromConfig(liveConfig("command_topic = CMD VEL")), ConfigError);
  EXPECT_THROW(liveSettingsFromConfig(liveConfig("timeout_s = 2\ngive_up_s = 1")), ConfigError);
  EXPECT_THROW(liveConfig("timeout_s = 0"), ConfigError);  // range-checked by the table
}

// A PUB/SUB pair on inproc, connected (inproc needs no slow-joiner wait once connected).
struct Pair {
  ZmqContext ctx;
  ZmqSocket pub{ctx, ZmqSocket::Kind::kPub, "inproc://agtrack-test", true, "AMR_POSE"};
  ZmqSocket sub{ctx, ZmqSocket::Kind::kSub, "inproc://agtrack-test", false, "AMR_POSE"};
  ZmqSocket::Received next(mrpt::serialization::CSerializable::Ptr& obj) {
    for (int i = 0; i < 100; ++i) {
      const auto r = sub.receive(obj, 65536);
      if (r != ZmqSocket::Received::kNone) return r;
      waitReadable({&sub}, std::chrono::milliseconds(10));
    }
    return ZmqSocket::Received::kNone;
  }
};

TEST(ZmqSocket, RoundTripsAnOdometryObservation) {
  Pair p;
  mrpt::obs::CObservationOdometry odo;
  odo.timestamp = mrpt::Clock::fromDouble(1000.5);
  odo.odometry = mrpt::poses::CPose2D(1.0, -2.0, 0.5);
  ASSERT_TRUE(p.pub.send(odo));
  mrpt::serialization::CSerializable::Ptr obj;
  ASSERT_EQ(p.next(obj), ZmqSocket::Received::kObject);
  const auto pose = poseFromObject(obj);
  ASSERT_TRUE(pose.has_value());
  EXPECT_DOUBLE_EQ(pose->pose(0), 1.0);
  EXPECT_DOUBLE_EQ(pose->pose(1), -2.0);
  EXPECT_NEAR(pose->pose(2), 0.5, 1e-12);
  EXPECT_NEAR(pose->stamp_s, 1000.5, 1e-6);
  EXPECT_FALSE(targetFromObject(obj, "UAV_POSE").has_value());  // wrong class
  EXPECT_FALSE(commandFromObject(obj).has_value());
}

TEST(ZmqSocket, TargetNeedsItsLabel) {
  Pair p;
  mrpt::obs::CObservationRobotPose rp;
  rp.sensorLabel = "OTHER";
  rp.pose.mean = mrpt::poses::CPose3D(1, 2, 3, 0.1, 0, 0);
  ASSERT_TRUE(p.pub.send(rp));
  mrpt::serialization::CSerializable::Ptr obj;
  ASSERT_EQ(p.next(obj), ZmqSocket::Received::kObject);
  EXPECT_FALSE(targetFromObject(obj, "UAV_POSE").has_value());
  rp.sensorLabel = "UAV_POSE";
  ASSERT_TRUE(p.pub.send(rp));
  ASSERT_EQ(p.next(obj), ZmqSocket::Received::kObject);
  const auto t = targetFromObject(obj, "UAV_POSE");
  ASSERT_TRUE(t.has_value());
  EXPECT_DOUBLE_EQ(t->z, 3.0);
}

TEST(ZmqSocket, TruncatedAndForeignMessagesAreMalformed) {
  Pair p;
  mrpt::kinematics::CVehicleVelCmd_DiffDriven cmd;
  cmd.lin_vel = 0.3;
  // Topic frame, then the first half of a serialized object.
  mrpt::io::CMemoryStream buf;
  auto ar = mrpt::serialization::archiveFrom(buf);
  ar.WriteObject(&cmd);
  const auto n = static_cast<std::size_t>(buf.getTotalBytesCount());
  zmq_send(p.pub.get(), "AMR_POSE", 8, ZMQ_SNDMORE);
  zmq_send(p.pub.get(), buf.getRawBufferData(), n / 2, 0);
  zmq_send(p.pub.get(), "OTHER", 5, ZMQ_SNDMORE);  // wrong topic, valid object
  zmq_send(p.pub.get(), buf.getRawBufferData(), n, 0);
  zmq_send(p.pub.get(), "AMR_POSE", 8, 0);  // no payload
  mrpt::serialization::CSerializable::Ptr obj;
  for (int i = 0; i < 3; ++i) EXPECT_EQ(p.next(obj), ZmqSocket::Received::kMalformed) << i;
  ASSERT_TRUE(p.pub.send(cmd));
  ASSERT_EQ(p.next(obj), ZmqSocket::Received::kObject);
  ASSERT_TRUE(commandFromObject(obj).has_value());
  EXPECT_DOUBLE_EQ((*commandFromObject(obj))(0), 0.3);
}

}  // namespace
}  // namespace agtrack::live
