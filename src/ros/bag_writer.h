// `--bag FILE.bag`: every topic the sim publishes and every command it takes, written by
// librosbag in this process (no `rosbag record`, so nothing is lost to a subscriber queue),
// stamped with sim time.
#pragma once

#include <memory>
#include <string>

#include <rosbag/bag.h>

#include "ros/messages.h"

namespace mm::ros {

class BagWriter {
 public:
  /// Opens `path` for writing (replacing it). Throws std::runtime_error naming the file.
  explicit BagWriter(const std::string& path);
  ~BagWriter();
  BagWriter(const BagWriter&) = delete;
  BagWriter& operator=(const BagWriter&) = delete;

  /// `topic` as resolved (e.g. "/joint_states"), at sim time t (s).
  template <typename Msg>
  void Write(const std::string& topic, double t, const Msg& msg) {
    bag_.write(topic, BagTime(t), msg);
  }
  /// Closes the file; the destructor does it too.
  void Close();
  const std::string& path() const { return path_; }

 private:
  static ::ros::Time BagTime(double t);
  std::string path_;
  rosbag::Bag bag_;
};

}  // namespace mm::ros
