// /tf's message type is tf2_msgs/TFMessage on the wire (name, sum, definition, layout),
// whether it comes from libtf2-msgs-dev's header or from tf_message.h.
#include "ros/tf_message.h"

#include <gtest/gtest.h>
#include <ros/serialization.h>

#include <cstring>
#include <string>
#include <vector>

namespace mm::ros {
namespace {

namespace traits = ::ros::message_traits;
namespace ser = ::ros::serialization;

TEST(TfMessage, IsTf2MsgsTfMessage) {
  EXPECT_STREQ(traits::datatype<TfMessage>(), "tf2_msgs/TFMessage");
  // genmsg's compute_md5 on tf2_msgs/msg/TFMessage.msg against Debian's geometry_msgs.
  EXPECT_STREQ(traits::md5sum<TfMessage>(), "94810edda583a504dfda3829e70d7eec");
  const std::string definition = traits::definition<TfMessage>();
  EXPECT_EQ(definition.rfind("geometry_msgs/TransformStamped[] transforms\n", 0), 0u);
  const std::string inner = traits::definition<geometry_msgs::TransformStamped>();
  ASSERT_GT(definition.size(), inner.size());
  EXPECT_EQ(definition.substr(definition.size() - inner.size()), inner);
  EXPECT_NE(definition.find("\nMSG: geometry_msgs/TransformStamped\n"), std::string::npos);
}

TEST(TfMessage, SerializesAsAnArrayOfTransformStamped) {
  TfMessage msg;
  msg.transforms.resize(2);
  msg.transforms[0].header.frame_id = "world";
  msg.transforms[0].child_frame_id = "odom";
  msg.transforms[1].header.frame_id = "odom";
  msg.transforms[1].child_frame_id = "base_link";
  msg.transforms[1].transform.translation.x = 1.5;
  const uint32_t size = ser::serializationLength(msg);
  EXPECT_EQ(size, 4 + ser::serializationLength(msg.transforms[0]) +
                      ser::serializationLength(msg.transforms[1]));
  std::vector<uint8_t> bytes(size);
  ser::OStream out(bytes.data(), size);
  ser::serialize(out, msg);
  // An array of messages: its length, then each element as on its own.
  uint32_t count = 0;
  std::memcpy(&count, bytes.data(), 4);
  EXPECT_EQ(count, 2u);
  ser::IStream in(bytes.data() + 4 + ser::serializationLength(msg.transforms[0]),
                  ser::serializationLength(msg.transforms[1]));
  geometry_msgs::TransformStamped second;
  ser::deserialize(in, second);
  EXPECT_EQ(second.child_frame_id, "base_link");
  EXPECT_EQ(second.transform.translation.x, 1.5);
  TfMessage back;
  ser::IStream all(bytes.data(), size);
  ser::deserialize(all, back);
  ASSERT_EQ(back.transforms.size(), 2u);
  EXPECT_EQ(back.transforms[0].child_frame_id, "odom");
}

}  // namespace
}  // namespace mm::ros
