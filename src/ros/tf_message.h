// /tf's message type, tf2_msgs/TFMessage (a list of geometry_msgs/TransformStamped). Debian
// ships its header in libtf2-msgs-dev, which ros-core-dev does not pull in; CMake defines
// MMSIM_HAVE_TF2_MSGS when it is installed, and then the node uses it. Without it the same
// message is declared here: one field, the same name, MD5 sum and definition text on the wire,
// so tf2, rviz and rosbag take it as the real one (tf_message_test.cc checks the sum against
// the one genmsg computes from the definition).
#pragma once

#if MMSIM_HAVE_TF2_MSGS

#include <tf2_msgs/TFMessage.h>

namespace mm::ros {
using TfMessage = tf2_msgs::TFMessage;
}  // namespace mm::ros

#else

#include <geometry_msgs/TransformStamped.h>
#include <ros/message_traits.h>
#include <ros/serialization.h>

#include <boost/shared_ptr.hpp>
#include <string>
#include <vector>

namespace mm::ros {

struct TfMessage {
  std::vector<geometry_msgs::TransformStamped> transforms;
  using Ptr = boost::shared_ptr<TfMessage>;
  using ConstPtr = boost::shared_ptr<const TfMessage>;
};

}  // namespace mm::ros

namespace ros {
namespace message_traits {

template <>
struct IsMessage<mm::ros::TfMessage> : TrueType {};
template <>
struct IsMessage<const mm::ros::TfMessage> : TrueType {};
template <>
struct IsFixedSize<mm::ros::TfMessage> : FalseType {};
template <>
struct HasHeader<mm::ros::TfMessage> : FalseType {};

template <>
struct MD5Sum<mm::ros::TfMessage> {
  // md5 of "<md5 of geometry_msgs/TransformStamped> transforms" (ROS's rule for a message
  // whose one field is an array of another message).
  static const char* value() { return "94810edda583a504dfda3829e70d7eec"; }
  static const char* value(const mm::ros::TfMessage&) { return value(); }
  static const uint64_t static_value1 = 0x94810edda583a504ULL;
  static const uint64_t static_value2 = 0xdfda3829e70d7eecULL;
};

template <>
struct DataType<mm::ros::TfMessage> {
  static const char* value() { return "tf2_msgs/TFMessage"; }
  static const char* value(const mm::ros::TfMessage&) { return value(); }
};

template <>
struct Definition<mm::ros::TfMessage> {
  // The field, then the full text of the message it holds, as genmsg concatenates them.
  static const char* value() {
    static const std::string text = std::string("geometry_msgs/TransformStamped[] transforms\n\n") +
                                    std::string(80, '=') +
                                    "\nMSG: geometry_msgs/TransformStamped\n" +
                                    Definition<geometry_msgs::TransformStamped>::value();
    return text.c_str();
  }
  static const char* value(const mm::ros::TfMessage&) { return value(); }
};

}  // namespace message_traits

namespace serialization {

template <>
struct Serializer<mm::ros::TfMessage> {
  template <typename Stream, typename T>
  inline static void allInOne(Stream& stream, T m) {
    stream.next(m.transforms);
  }
  ROS_DECLARE_ALLINONE_SERIALIZER
};

}  // namespace serialization
}  // namespace ros

#endif
