// Progress: a one-line progress display on a terminal (done/total, rate, time
// left, and whatever the caller adds); silent when stderr is not a terminal or
// when the CI environment variable is set.
#pragma once

#include <chrono>
#include <string>

namespace salsa::harness {

class Progress {
 public:
  Progress(std::string label, int total);
  ~Progress();  // ends the line if one was drawn

  // Marks `done` items finished; `extra` is appended (e.g. "rtf 3.1").
  void Update(int done, const std::string& extra = "");
  void Finish();
  bool enabled() const { return enabled_; }

 private:
  std::string label_;
  int total_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

// True when progress should be shown: stderr is a terminal and CI is unset.
bool ProgressWanted();

}  // namespace salsa::harness
