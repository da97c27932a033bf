// The `salsa` command line: parses arguments, dispatches to a command, and maps
// errors to exit codes (DESIGN.md): 0 passed, 1 a threshold missed, 2 bad input
// or usage, 3 the environment failed, 130 interrupted.
#include <CLI/CLI.hpp>
#include <opencv2/core/utility.hpp>

#include <cstdio>
#include <string>
#include <vector>

#include "harness/commands.h"
#include "harness/errors.h"
#include "harness/interrupt.h"
#include "harness/metrics/metric_names.h"
#include "harness/version.h"

namespace h = salsa::harness;

namespace {

std::vector<h::Override> ParseSets(const std::vector<std::string>& sets) {
  std::vector<h::Override> out;
  for (const auto& s : sets) out.push_back(h::ParseOverride(s));
  return out;
}

// Error messages are one line: MuJoCo's own span several.
std::string OneLine(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  for (std::size_t i; (i = s.find('\n')) != std::string::npos;) s.replace(i, 1, "; ");
  return s;
}

std::string MetricList() {
  std::string s = "Metric names for thresholds:";
  int col = 0;
  for (const auto& m : h::KnownMetricNames()) {
    s += (col++ % 3 == 0 ? "\n  " : "  ") + m;
  }
  return s;
}

void AddCommon(CLI::App* cmd, h::CommonArgs* a, std::vector<std::string>* sets, const char* what) {
  cmd->add_option("SCENARIO", a->scenario, "scenario file (YAML)")->required();
  cmd->add_option("--out", a->out_dir, std::string("output folder (default runs/<scenario>-") + what + ")");
  cmd->add_option("--set", *sets,
                  "override a scenario key, dotted path, repeatable: --set camera.width_px=320")
      ->type_name("KEY=VALUE");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"salsa: a simulation-in-the-loop test harness for salient-landmark visual SLAM.\n"
               "Exit codes: 0 ran and met every threshold, 1 ran and missed one, 2 bad input or\n"
               "usage, 3 the environment failed (no EGL display, say), 130 interrupted."};
  app.set_version_flag("--version", std::string("salsa ") + h::Version());
  app.require_subcommand(1);
  app.fallthrough(false);
  app.option_defaults()->always_capture_default();

  h::CommonArgs run_args, record_args, eval_args;
  std::vector<std::string> run_sets, record_sets, eval_sets, render_sets, detect_sets;
  h::RenderArgs render_args;
  h::DetectArgs detect_args;

  CLI::App* run = app.add_subcommand(
      "run", "run a scenario end to end and score it; writes report.json, logs, maps, figures, junit.xml");
  AddCommon(run, &run_args, &run_sets, "run");
  run->footer(MetricList());

  CLI::App* record = app.add_subcommand(
      "record", "drive the scenario's path and write its sensor stream and truth as a dataset folder");
  AddCommon(record, &record_args, &record_sets, "record");

  CLI::App* render = app.add_subcommand(
      "render", "render one stereo frame, laser scan and the truth grid at a pose");
  AddCommon(render, &render_args.common, &render_sets, "render");
  render->add_option("--at", render_args.at, "robot pose x_m,y_m,heading_deg")->required();

  CLI::App* detect = app.add_subcommand(
      "detect", "run the salient-feature detector on one image and write every stage (paper Fig. 2-16)");
  detect->add_option("IMAGE", detect_args.image, "image file (PNG, JPEG, ...)")->required();
  detect->add_option("--out", detect_args.out_dir, "output folder (default runs/<image>-detect)");
  detect->add_option("--scenario", detect_args.scenario, "take the detector settings from this scenario");
  detect->add_option("--set", detect_sets, "override a scenario key (with --scenario): detector.ring_px=12")
      ->type_name("KEY=VALUE");

  CLI::App* eval = app.add_subcommand(
      "detect-eval", "score the detector on the scenario's camera frames against the truth masks, with baselines");
  AddCommon(eval, &eval_args, &eval_sets, "detect-eval");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help, version or the error
    return code == 0 ? h::kExitPassed : h::kExitBadInput;
  }

  h::InstallInterruptHandler();
  try {
    if (*run) {
      run_args.overrides = ParseSets(run_sets);
      return h::RunScenario(run_args);
    }
    if (*record) {
      record_args.overrides = ParseSets(record_sets);
      return h::RunRecord(record_args);
    }
    if (*render) {
      render_args.common.overrides = ParseSets(render_sets);
      return h::RunRender(render_args);
    }
    if (*detect) {
      detect_args.overrides = ParseSets(detect_sets);
      return h::RunDetect(detect_args);
    }
    if (*eval) {
      eval_args.overrides = ParseSets(eval_sets);
      return h::RunDetectEval(eval_args);
    }
  } catch (const h::InputError& e) {
    std::fprintf(stderr, "salsa: %s\n", OneLine(e.what()).c_str());
    return h::kExitBadInput;
  } catch (const h::EnvironmentError& e) {
    std::fprintf(stderr, "salsa: environment: %s\n", OneLine(e.what()).c_str());
    return h::kExitEnvironment;
  } catch (const h::InterruptedError&) {
    std::fprintf(stderr, "\nsalsa: interrupted; files already written are complete, nothing is half-written\n");
    return h::kExitInterrupted;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "salsa: internal error: %s\n", e.what());
    return 4;
  }
  return h::kExitBadInput;
}
