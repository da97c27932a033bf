// index.html of a `salsa run` output folder: one self-contained page (inline
// CSS, no scripts, no fonts or anything from the network) to look at a run in
// a browser — scenario, seed, verdict, the thresholds (metric, value, bound,
// pass/fail), every metric, timing, provenance, and the run's figures that
// exist in the folder (map.png, map_online.png, map_dead_reckoning.png,
// errors.png, loop_closures/*.png, detection/frame_*/*.png, any other
// top-level *.png) as relative links. Every text is HTML-escaped.
//
// Also the small HTML helpers the sweep's page (sweep_html.h) shares.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "harness/io/thresholds.h"

namespace salsa::harness {

// & < > " ' as entities, other control characters but tab and newline as '?'.
std::string HtmlEscape(std::string_view text);

// "<!DOCTYPE html>..<body>" with the shared inline style sheet and `title`
// (escaped); close with HtmlPageEnd().
std::string HtmlPageBegin(const std::string& title);
std::string HtmlPageEnd();

// The PNG figures of a run folder that exist, relative to it with '/'
// separators, in the order above (each group sorted by path).
std::vector<std::string> RunFigurePaths(const std::filesystem::path& run_dir);

// The page, from run_dir/report.json and the images beside it. `thresholds`
// are the scenario's (report.json names only the missed ones); when empty, the
// thresholds table lists report.json's failures. Throws InputError when
// report.json is missing or not JSON.
std::string FormatRunIndexHtml(const std::filesystem::path& run_dir,
                               const std::vector<Threshold>& thresholds = {});

// Writes run_dir/index.html atomically (EnvironmentError when it cannot).
void WriteRunIndexHtml(const std::filesystem::path& run_dir,
                       const std::vector<Threshold>& thresholds = {});

}  // namespace salsa::harness
