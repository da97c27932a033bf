#include "harness/ablation.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "harness/errors.h"
#include "harness/io/number_format.h"
#include "harness/sweep_figures.h"

namespace salsa::harness {
namespace {

std::vector<Override> Set(std::initializer_list<std::pair<const char*, const char*>> kv) {
  std::vector<Override> out;
  for (const auto& [k, v] : kv) out.push_back({k, v});
  return out;
}

std::string Cell(const MetricStats* s) {
  if (!s || !std::isfinite(s->summary.median)) return "–";
  const auto n = [](double v) { return FormatNumber(v, 3); };
  if (!std::isfinite(s->median_ci.lo) || !std::isfinite(s->median_ci.hi))
    return n(s->summary.median);
  return fmt::format("{} [{}, {}]", n(s->summary.median), n(s->median_ci.lo), n(s->median_ci.hi));
}

const MetricStats* Find(const VariantSummary& v, const std::string& metric) {
  const auto it = v.metrics.find(metric);
  return it == v.metrics.end() ? nullptr : &it->second;
}

// YAML text (a --seeds value, a --set value) as a node; InputError naming
// `what` when it is not YAML.
YAML::Node Yaml(const std::string& text, const std::string& what) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(what + ": '" + text + "' is not a YAML value (" + e.msg + ")");
  }
}

nlohmann::ordered_json Number(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(RoundToSignificant(v, 6)) : nullptr;
}

}  // namespace

const std::vector<NamedVariant>& AblationLadder() {
  static const std::vector<NamedVariant> kLadder = {
      {"real", {}},
      {"known_association", Set({{"oracle.known_association", "true"}})},
      {"perfect_odometry", Set({{"oracle.perfect_odometry", "true"}})},
      {"both_oracles",
       Set({{"oracle.known_association", "true"}, {"oracle.perfect_odometry", "true"}})},
      {"paper_detector", Set({{"detector.preset", "paper"}})},
      {"all_candidates",
       Set({{"detector.min_contrast_ratio", "0"}, {"detector.min_saliency", "0"}})},
      {"uniformity_only", Set({{"detector.saliency_source", "uniformity"}})},
      {"entropy_only", Set({{"detector.saliency_source", "entropy"}})},
      {"spectral_residual", Set({{"detector.saliency_source", "spectral_residual"}})},
      {"fine_grained", Set({{"detector.saliency_source", "fine_grained"}})},
  };
  return kLadder;
}

const std::vector<std::string>& AblationMetrics() {
  static const std::vector<std::string> kMetrics = {"final_position_error_m", "ate_rmse_m",
                                                    "landmark_rmse_m",        "false_landmarks",
                                                    "detection_precision",    "detection_recall"};
  return kMetrics;
}

std::string AblationSpecYaml(const std::filesystem::path& scenario, const std::string& seeds,
                             const std::vector<Override>& overrides) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "scenarios" << YAML::Value << YAML::Flow << YAML::BeginSeq << scenario.string()
    << YAML::EndSeq;
  e << YAML::Key << "seeds" << YAML::Value << Yaml(seeds, "--seeds");
  if (!overrides.empty()) {
    e << YAML::Key << "set" << YAML::Value << YAML::BeginMap;
    for (const auto& o : overrides)
      e << YAML::Key << o.dotted_key << YAML::Value << YAML::Load(o.value);
    e << YAML::EndMap;
  }
  e << YAML::Key << "variants" << YAML::Value << YAML::BeginSeq;
  for (const auto& v : AblationLadder()) {
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << v.name;
    if (!v.set.empty()) {
      e << YAML::Key << "set" << YAML::Value << YAML::BeginMap;
      for (const auto& o : v.set)
        e << YAML::Key << o.dotted_key << YAML::Value << YAML::Load(o.value);
      e << YAML::EndMap;
    }
    e << YAML::EndMap;
  }
  e << YAML::EndSeq << YAML::EndMap;
  return "# The ablation ladder (salsa ablate, harness/ablation.h); rerun with\n"
         "#   salsa sweep <this folder>\n" +
         std::string(e.c_str()) + "\n";
}

std::string FormatAblationMarkdown(const std::string& scenario,
                                   const std::vector<VariantSummary>& variants) {
  std::string s = fmt::format(
      "# Ablation of {}\n\nMedian over each rung's trials with its bootstrap 95 % interval.\n\n"
      "| rung | trials |",
      scenario);
  for (const auto& m : AblationMetrics()) s += " " + m + " |";
  s += "\n|---|---|";
  for (std::size_t i = 0; i < AblationMetrics().size(); ++i) s += "---|";
  s += "\n";
  for (const auto& v : variants) {
    s += fmt::format("| {} | {} of {} |", v.name, v.completed, v.planned);
    for (const auto& m : AblationMetrics()) s += " " + Cell(Find(v, m)) + " |";
    s += "\n";
  }
  return s;
}

nlohmann::ordered_json AblationJson(const std::string& scenario, const SweepPlan& plan,
                                    const std::vector<VariantSummary>& variants) {
  nlohmann::ordered_json rungs = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < variants.size(); ++i) {
    const auto& v = variants[i];
    nlohmann::ordered_json set = nlohmann::ordered_json::array();
    if (i < plan.variants.size())
      for (const auto& o : plan.variants[i].overrides) set.push_back(o.dotted_key + "=" + o.value);
    nlohmann::ordered_json metrics = nlohmann::ordered_json::object();
    for (const auto& m : AblationMetrics()) {
      const MetricStats* st = Find(v, m);
      if (!st) {
        metrics[m] = nullptr;
        continue;
      }
      nlohmann::ordered_json ci = nlohmann::ordered_json::array();
      ci.push_back(Number(st->median_ci.lo));
      ci.push_back(Number(st->median_ci.hi));
      nlohmann::ordered_json j = nlohmann::ordered_json::object();
      j["median"] = Number(st->summary.median);
      j["median_ci"] = ci;
      j["mean"] = Number(st->summary.mean);
      j["n"] = st->summary.n;
      metrics[m] = j;
    }
    rungs.push_back({{"name", v.name},
                     {"set", set},
                     {"trials", v.planned},
                     {"completed", v.completed},
                     {"metrics", metrics}});
  }
  return {{"format", "salsa-ablation-1"}, {"scenario", scenario}, {"rungs", rungs}};
}

cv::Mat DrawAblationFigure(const SweepPlan& plan, const std::vector<TrialResult>& results) {
  std::vector<std::string> names;
  for (const auto& v : plan.variants) names.push_back(v.name);
  std::vector<cv::Mat> panels;
  bool any = false;
  for (const auto& m : AblationMetrics()) {
    BoxPlotInput in;
    in.title = m;
    in.y_label = m;
    in.names = names;
    in.values = TrialValuesByVariant(plan, results, m);
    in.size_px = {900, 560};
    cv::Mat p = DrawBoxPlot(in);
    any = any || !p.empty();
    if (p.empty()) p = cv::Mat(in.size_px, CV_8UC3, cv::Scalar::all(255));
    panels.push_back(p);
  }
  if (!any) return {};
  const int cols = 3, rows = static_cast<int>((panels.size() + cols - 1) / cols);
  cv::Mat out(rows * 560, cols * 900, CV_8UC3, cv::Scalar::all(255));
  for (std::size_t i = 0; i < panels.size(); ++i) {
    cv::Mat p = panels[i];
    if (p.size() != cv::Size(900, 560)) cv::resize(p, p, {900, 560});
    p.copyTo(out(
        cv::Rect(static_cast<int>(i % cols) * 900, static_cast<int>(i / cols) * 560, 900, 560)));
  }
  return out;
}

}  // namespace salsa::harness
