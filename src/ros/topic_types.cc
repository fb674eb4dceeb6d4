#include "ros/topic_types.h"

#include <ros/master.h>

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

}  // namespace mm::ros
