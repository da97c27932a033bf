// The detector on rendered frames of the real three-room scene: each poster seen
// head-on from 2 m at camera height is detected, i.e. some selected feature has
// at least half of its pixels on that poster (the harness's true-positive rule,
// harness/detection_scoring.h).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/saliency/feature_detector.h"
#include "harness/detection_scoring.h"
#include "sim/world.h"

namespace salsa::harness {
namespace {

constexpr double kViewDistanceM = 2.0;

// 2 m in front of the body along its outward normal (its z axis, the scene
// convention for wall-mounted features), facing it.
sim::Pose2D HeadOnPose(const sim::World& world, const sim::FeatureObject& f) {
  const Eigen::Vector3d n = world.BodyRotationWorld(f.body_id).col(2);
  const Eigen::Vector2d n_xy = n.head<2>().normalized();
  const Eigen::Vector2d at = f.position_world.head<2>() + kViewDistanceM * n_xy;
  return sim::Pose2D{at.x(), at.y(), std::atan2(-n_xy.y(), -n_xy.x())};
}

class DetectorRendered : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    world_ = new sim::World(
        sim::World::Load(SALSA_SOURCE_DIR "/scenes/three_rooms/scene.xml", sim::WorldOptions{}));
  }
  static void TearDownTestSuite() {
    delete world_;
    world_ = nullptr;
  }
  static sim::World* world_;
};
sim::World* DetectorRendered::world_ = nullptr;

TEST_F(DetectorRendered, EachPosterSeenHeadOnAtTwoMetresIsDetected) {
  const saliency::FeatureDetector detector{saliency::DetectorOptions{}};
  int posters = 0;
  for (std::size_t i = 0; i < world_->features().size(); ++i) {
    const sim::FeatureObject& f = world_->features()[i];
    // The books' body frame is not turned to their spine face (its z axis is up),
    // so "head-on" is not defined by the convention; every other feature is a
    // wall-mounted poster or the fridge door, whose z axis is the outward normal.
    const Eigen::Vector3d n = world_->BodyRotationWorld(f.body_id).col(2);
    if (std::abs(n.z()) > 0.5) continue;
    ++posters;
    const sim::Pose2D pose = HeadOnPose(*world_, f);
    world_->SetRobotPose(pose);
    const sim::StereoFrame frame = world_->RenderStereo();
    const saliency::DetectionResult r = detector.Detect(frame.left_bgr);
    bool detected = false;
    for (const saliency::SalientFeature& s : r.features) {
      detected = detected || TruthObjectOf(s, frame.object_ids) == static_cast<int>(i);
    }
    EXPECT_TRUE(detected) << f.body_name << " from (" << pose.x_m << ", " << pose.y_m << ", "
                          << pose.theta_rad * 180.0 / M_PI << " deg): " << r.num_candidates
                          << " candidates, " << r.num_selected << " selected";
  }
  EXPECT_GE(posters, 10);  // the ten posters (and the fridge)
}

}  // namespace
}  // namespace salsa::harness
