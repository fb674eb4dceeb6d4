#include "ros/topic_types.h"

#include <ros/master.h>
#include <ros/this_node.h>

namespace mm::ros {

void CheckTopicTypes(const TopicTypes& expected, const std::string& node) {
  ::ros::master::V_TopicInfo advertised;
  if (!::ros::master::getTopics(advertised)) return;  // the master is away: nothing to check
  for (const auto& [topic, type] : expected) {
    for (const ::ros::master::TopicInfo& info : advertised) {
      if (info.name != topic || info.datatype == type) continue;
      throw TopicTypeError(node + ": topic " + topic + " is advertised as " + info.datatype +
                           "; " + node + " takes " + type + " on it (remap it with " + topic +
                           ":=OTHER, or publish " + type + ")");
    }
  }
}

int MasterSubscriberCount(const std::string& topic) {
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ::ros::this_node::getName();
  if (!::ros::master::execute("getSystemState", args, result, payload, false)) return 0;
  if (payload.getType() != XmlRpc::XmlRpcValue::TypeArray || payload.size() < 2) return 0;
  XmlRpc::XmlRpcValue& subscribers = payload[1];  // [[topic, [node, ...]], ...]
  for (int i = 0; i < subscribers.size(); ++i) {
    if (static_cast<std::string>(subscribers[i][0]) == topic) return subscribers[i][1].size();
  }
  return 0;
}

}  // namespace mm::ros
