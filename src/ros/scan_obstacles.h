// The controller node's obstacles: the published scan (sensor_msgs/LaserScan) turned into the
// circles of the velocity dampers (8) as `mmsim run`'s perception does it
// (mm/scenario/experiment/perception.h): each new scan placed at the base pose the input
// watchdog believes (the motion capture when fresh and plausible, else the odometry), its
// obstacles extracted, inflated and kept in the short-term memory.
#pragma once

#include <ros/time.h>
#include <sensor_msgs/LaserScan.h>

#include <vector>

#include "mm/control/controller_input.h"
#include "mm/control/obstacle_extraction.h"
#include "mm/control/obstacle_memory.h"
#include "mm/control/watchdog.h"
#include "mm/scenario/experiment/perception.h"

namespace mm::ros {

class ScanObstacles {
 public:
  /// `watchdog`: the controller section's (the base estimate's). Allocates the buffers; a scan
  /// with more beams than the sensor of `config` has makes Update allocate once.
  ScanObstacles(const scenario::PerceptionConfig& config, const control::WatchdogConfig& watchdog);

  /// Fills in->obstacles, num_obstacles and stamp.obstacles for the tick at in->t (q and the
  /// stamps from the measurement) from `scan`, the latest one (new when its stamp is not the
  /// last one's), and advances the base estimate with u_prev, the last command. The scan's
  /// stamp is read as a tick of dt (the sim stamps each scan with its tick's time).
  void Update(const sensor_msgs::LaserScan& scan, double dt, const control::VectorNd& u_prev,
              control::ControllerInput* in);

 private:
  void Take(const sensor_msgs::LaserScan& scan, const control::Vector3d& base, double t);

  scenario::PerceptionConfig config_;
  control::ObstacleExtractor extractor_;
  control::ObstacleMemory memory_;
  control::InputWatchdog estimator_;
  std::vector<control::CircleObstacle> fresh_;  // one scan's extraction, capacity
  std::vector<double> ranges_;                  // the scan's ranges as doubles
  ::ros::Time last_stamp_;
  bool any_scan_ = false;
  double stamp_ = 0.0;  // s: the tick of the scan the memory last took
};

}  // namespace mm::ros
