// Landmark map accuracy: which true object each estimated landmark stands for,
// and how far from it the filter put it.
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace salsa::harness {

// The truth label of an observation (or landmark) on no feature object.
inline constexpr std::string_view kNoObject = "none";

// One observation as the filter associated it: the landmark it went to (-1:
// none) and the ground-truth feature object under it (kNoObject if none).
struct LabelledObservation {
  int landmark_id = -1;
  std::string truth_object{kNoObject};
};

// Each landmark's truth label by majority vote of the observations associated
// to it: the truth_object with the most votes. Ties go to a feature object over
// kNoObject, then to the alphabetically first name. Observations with
// landmark_id < 0 vote for nothing. A landmark absent from the result had no
// observation; label it kNoObject.
std::map<int, std::string> MajorityLabels(const std::vector<LabelledObservation>& observations);

// One landmark of the final map.
struct EstimatedLandmark {
  int id = -1;
  double x_m = 0.0;
  double y_m = 0.0;
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();  // of (x_m, y_m)
  std::string truth_object{kNoObject};                   // MajorityLabels, or kNoObject
};

struct LandmarkError {
  int id = -1;
  std::string truth_object;
  double error_m = 0.0;    // |p_landmark - p_object|; NaN when the label is kNoObject
  bool duplicate = false;  // labelled with an object that a lower id already carries
};

struct LandmarkMetrics {
  int landmarks_mapped = 0;     // all landmarks in the map
  int objects_mapped = 0;       // distinct objects that at least one landmark is labelled with
  int duplicate_landmarks = 0;  // sum over objects of (landmarks labelled with it - 1)
  int false_landmarks = 0;      // landmarks labelled kNoObject
  // sqrt( (1/K) * sum_k |p_k - p_object(k)|^2 ) over the K landmarks labelled
  // with an object, duplicates included; NaN when K = 0.
  double landmark_rmse_m = 0.0;
  // The same over the M mapped objects, each by its first landmark only (lowest id), so
  // that a duplicate, near its object or far from it, moves neither way; NaN when M = 0.
  double object_landmark_rmse_m = 0.0;
  // false_landmarks / landmarks_mapped and duplicate_landmarks / landmarks_mapped;
  // NaN for an empty map.
  double false_landmark_frac = 0.0;
  double duplicate_landmark_frac = 0.0;
  std::vector<LandmarkError> per_landmark;  // ascending id
};

// Scores a map. `objects` gives each feature object's true world (x, y).
// Throws std::invalid_argument naming a label that is neither kNoObject nor a
// key of `objects`. "First" among landmarks of one object means lowest id.
LandmarkMetrics ComputeLandmarkMetrics(const std::vector<EstimatedLandmark>& landmarks,
                                       const std::map<std::string, Eigen::Vector2d>& objects);

}  // namespace salsa::harness
