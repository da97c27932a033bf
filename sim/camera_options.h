// The robot's rectified stereo camera: resolution, field of view, baseline,
// mounting height, frame rate. The YAML `camera:` section mirrors these fields.
#pragma once

#include <optional>
#include <string>

namespace salsa::sim {

// Pinhole intrinsics in OpenCV's convention (pixel centres at integers).
struct CameraIntrinsics {
  double fx = 0.0;  // focal length along x, pixels
  double fy = 0.0;  // focal length along y, pixels
  double cx = 0.0;  // principal point x, pixels
  double cy = 0.0;  // principal point y, pixels
};

struct StereoCameraOptions {
  int width_px = 640;        // image width, pixels, [1, 4096]
  int height_px = 480;       // image height, pixels, [1, 4096]
  double fovy_deg = 60.0;    // vertical field of view, degrees, (1, 179)
  double baseline_m = 0.12;  // distance between the two optical centres, metres, > 0
  double height_m = 1.2;     // optical centres above the floor, metres, > 0
  double rate_hz = 5.0;      // frames per second, > 0; tick_hz / rate_hz must be an integer
  bool shadows = false;      // render shadows (slower on llvmpipe)
  bool reflections = false;  // render reflective materials (one more pass)

  // fx = fy = (height/2) / tan(fovy/2), cx = (width-1)/2, cy = (height-1)/2:
  // the projection MuJoCo's renderer uses for a square-pixel viewport.
  CameraIntrinsics Intrinsics() const;

  // nullopt when valid, else a message naming the field and its value, e.g.
  // "camera.width_px must be in [1, 4096], got 0".
  std::optional<std::string> Validate() const;
};

}  // namespace salsa::sim
