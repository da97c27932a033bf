#include "harness/provenance.h"

#include "harness/version.h"

namespace salsa::harness {

nlohmann::ordered_json RendererJson(const sim::RendererInfo& r) {
  return {{"egl_platform", r.egl_platform}, {"egl_device", r.egl_device},
          {"egl_vendor", r.egl_vendor},     {"egl_version", r.egl_version},
          {"gl_vendor", r.gl_vendor},       {"gl_renderer", r.gl_renderer},
          {"gl_version", r.gl_version}};
}

nlohmann::ordered_json SeedsJson(std::uint64_t scenario_seed, const StreamSeeds& s) {
  // Seeds as strings: 64-bit values do not survive JSON readers that use doubles.
  return {{"scenario", scenario_seed},
          {"streams",
           {{"odometry.rot1", std::to_string(s.odometry.rot1)},
            {"odometry.trans", std::to_string(s.odometry.trans)},
            {"odometry.rot2", std::to_string(s.odometry.rot2)},
            {"laser.range", std::to_string(s.laser_range)}}}};
}

nlohmann::ordered_json ProvenanceJson(const Scenario& sc, const sim::RendererInfo& info) {
  return {{"version", Version()},
          {"renderer", RendererJson(info)},
          {"seed", sc.seed},
          {"seed_streams", SeedsJson(sc.seed, SeedsFor(sc.seed))["streams"]}};
}

}  // namespace salsa::harness
