// What a scenario's faults did and how the run took them (report.json's
// fault_* and related metrics; README "Fault scenarios").
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace salsa::harness {

// What the motion faults did (SensorLoop).
struct MotionFaultCounts {
  int kidnaps = 0;          // carries that happened
  int odometry_spikes = 0;  // readings a spike was added to
  int slip_ticks = 0;       // readings wheel slip scaled
};

// What the faults did over a run (FaultInjector's, with the motion faults').
struct FaultCounts {
  int frames_dropped = 0;          // camera ticks whose frame camera_dropout withheld
  int frames_frozen = 0;           // camera ticks handed the held frame again (frozen_frames)
  int scans_dropped = 0;           // laser ticks whose scan laser_dropout withheld
  long long spurious_returns = 0;  // beams laser_spurious replaced
  int noisy_frames = 0;            // frames image_noise was added to
  int blurred_frames = 0;          // frames image_blur blurred
  int dimmed_frames = 0;           // frames rendered with the lights scaled (light_dim)
  int objects_moved = 0;           // object_moved faults that fired
  MotionFaultCounts motion;        // kidnaps, spikes, slip ticks
};

// An object_moved fault that fired.
struct ObjectMove {
  std::string body_name;
  double t_s = 0.0;
  int first_camera_frame = -1;  // the first camera frame rendered after the move
};

// One observation, as far as the moved-object metrics need it.
struct ObservationOfObject {
  int frame = -1;
  std::string truth_object;  // the body it lies on ("none" when none)
  bool associated = false;   // the filter updated landmark_id with it
  int landmark_id = -1;
};

// fault_frames_dropped, fault_frames_frozen, fault_scans_dropped,
// fault_spurious_returns, fault_noisy_frames, fault_blurred_frames,
// fault_dimmed_frames, fault_objects_moved, fault_kidnaps,
// fault_odometry_spikes, fault_slip_ticks.
void AddMetrics(const FaultCounts& c, std::map<std::string, double>* out);

// The growth of the position sigma over a camera outage: for each interval
// [from_s, to_s) the sigma (square root of the largest eigenvalue of the pose
// covariance's x-y block) at the last tick inside it minus at the last tick
// before it; the largest over the intervals. NaN when no interval holds a tick.
// t_s and covariances are per tick, of equal length.
double OutageSigmaGrowth(const std::vector<double>& t_s,
                         const std::vector<Eigen::Matrix3d>& covariances,
                         const std::vector<std::pair<double, double>>& outages);

struct MovedObjectMetrics {
  int observations = 0;        // observations of a moved object from its move on
  int stale_associations = 0;  // of those, associated with a landmark started before the move
};

// Over `moves`: an observation counts when its truth object is the moved body
// and its frame is at or after the move's first frame; it is stale when it was
// associated with a landmark whose first frame (landmark_first_frame) is before
// that frame: the filter pulled on the object's old place.
MovedObjectMetrics ComputeMovedObjectMetrics(const std::vector<ObservationOfObject>& observations,
                                             const std::map<int, int>& landmark_first_frame,
                                             const std::vector<ObjectMove>& moves);

// moved_object_observations, moved_object_stale_associations.
void AddMetrics(const MovedObjectMetrics& m, std::map<std::string, double>* out);

}  // namespace salsa::harness
