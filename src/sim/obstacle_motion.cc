#include "mm/sim/obstacle_motion.h"

#include <cstddef>

namespace mm::sim {

bool ObstacleMoves(const ObstacleConfig& post) {
  return !post.path.empty() || post.velocity_mps.x() != 0.0 || post.velocity_mps.y() != 0.0;
}

ObstacleState ObstacleAt(const ObstacleConfig& post, double t) {
  ObstacleState s;
  const std::vector<ObstacleWaypoint>& path = post.path;
  if (path.empty()) {
    s.p_W = post.position_m + t * post.velocity_mps;
    s.v_W = post.velocity_mps;
    return s;
  }
  if (t < path.front().t_s) {
    s.p_W = path.front().position_m;
    return s;
  }
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const ObstacleWaypoint& a = path[i];
    const ObstacleWaypoint& b = path[i + 1];
    if (t >= b.t_s) continue;
    s.v_W = (b.position_m - a.position_m) / (b.t_s - a.t_s);  // t_s strictly increases
    s.p_W = a.position_m + (t - a.t_s) * s.v_W;
    return s;
  }
  s.p_W = path.back().position_m;
  return s;
}

}  // namespace mm::sim
