#include "ros/bag_writer.h"

#include <stdexcept>

namespace mm::ros {

BagWriter::BagWriter(const std::string& path) : path_(path) {
  try {
    bag_.open(path, rosbag::bagmode::Write);
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error("--bag " + path + ": cannot open it for writing: " + e.what());
  }
}

BagWriter::~BagWriter() { Close(); }

void BagWriter::Close() {
  if (bag_.isOpen()) bag_.close();
}

// A bag refuses time 0 (ros::TIME_MIN is 1 ns): the first tick goes in at 1 ns.
::ros::Time BagWriter::BagTime(double t) {
  const ::ros::Time stamp = RosTime(t);
  return stamp < ::ros::TIME_MIN ? ::ros::TIME_MIN : stamp;
}

}  // namespace mm::ros
