#include "harness/sweep_results.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <limits>

#include "harness/errors.h"

namespace salsa::harness {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json ReadJson(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw InputError(file.string() + ": not valid JSON (" + std::string(e.what()) + ")");
  }
}

double Number(const json& v) {
  return v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

std::vector<double> ReadNees(const fs::path& file) {
  std::vector<double> out;
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    const auto comma = line.find(',');
    if (comma == std::string::npos)
      throw InputError(file.string() + ": malformed row '" + line + "'");
    try {
      out.push_back(std::stod(line.substr(comma + 1)));
    } catch (const std::exception&) {
      const std::string v = line.substr(comma + 1);
      if (v == "inf" || v == "nan") {
        out.push_back(v == "inf" ? std::numeric_limits<double>::infinity() : std::nan(""));
      } else {
        throw InputError(file.string() + ": malformed value '" + v + "'");
      }
    }
  }
  return out;
}

}  // namespace

std::vector<TrialResult> ReadTrialResults(const fs::path& sweep_dir, const SweepPlan& plan) {
  std::vector<TrialResult> out;
  out.reserve(plan.trials.size());
  std::error_code ec;
  for (const auto& t : plan.trials) {
    TrialResult r;
    r.trial = &t;
    const fs::path dir = TrialDir(sweep_dir, t.id);
    if (fs::is_regular_file(dir / "trial.json", ec)) {
      const json tj = ReadJson(dir / "trial.json");
      try {
        if (tj.at("id").get<std::string>() != t.id) {
          throw InputError((dir / "trial.json").string() + ": holds trial " +
                           tj.at("id").get<std::string>());
        }
        r.ran = true;
        r.exit_code = tj.at("exit_code").get<int>();
        r.status = StatusOfExit(r.exit_code);
        if (tj.contains("log_tail")) r.log_tail = tj.at("log_tail").get<std::string>();
        if (tj.contains("salsa_version"))
          r.salsa_version = tj.at("salsa_version").get<std::string>();
      } catch (const json::exception& e) {
        throw InputError((dir / "trial.json").string() + ": not a trial record (" +
                         std::string(e.what()) + ")");
      }
    }
    if (r.ran && fs::is_regular_file(dir / "report.json", ec)) {
      const json rep = ReadJson(dir / "report.json");
      try {
        r.passed = rep.at("passed").get<bool>();
        for (const auto& [k, v] : rep.at("metrics").items()) r.metrics[k] = Number(v);
        for (const auto& [k, v] : rep.at("timing").items()) {
          if (!v.is_object()) r.timing[k] = Number(v);
        }
        r.has_report = true;
      } catch (const json::exception& e) {
        throw InputError((dir / "report.json").string() + ": not a salsa report (" +
                         std::string(e.what()) + ")");
      }
      if (fs::is_regular_file(dir / "nees_pose.csv", ec))
        r.nees_pose = ReadNees(dir / "nees_pose.csv");
    }
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace salsa::harness
