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

nlohmann::ordered_json FaultsJson(const std::vector<Fault>& faults) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < faults.size(); ++i) out.push_back(faults[i].Describe(i));
  return out;
}

nlohmann::ordered_json ProvenanceJson(const Scenario& sc, const sim::RendererInfo& info) {
  const StreamSeeds seeds = SeedsFor(sc.seed);
  nlohmann::ordered_json j = {{"version", Version()},
                              {"renderer", RendererJson(info)},
                              {"seed", sc.seed},
                              {"seed_streams", SeedsJson(sc.seed, seeds)["streams"]}};
  if (!sc.faults.empty()) {  // a fault-free run's provenance is as it always was
    j["seed_streams"]["fault.image_noise"] = std::to_string(seeds.fault_image_noise);
    j["seed_streams"]["fault.laser_spurious"] = std::to_string(seeds.fault_laser_spurious);
    j["faults"] = FaultsJson(sc.faults);
  }
  return j;
}

}  // namespace salsa::harness
