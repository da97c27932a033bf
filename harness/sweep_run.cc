#include "harness/sweep_run.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <thread>

#include "harness/errors.h"
#include "harness/frontend_cache_key.h"
#include "harness/interrupt.h"
#include "harness/io/atomic_file.h"
#include "harness/io/content_hash.h"
#include "harness/progress.h"
#include "harness/scenario.h"
#include "harness/version.h"

extern char** environ;

namespace salsa::harness {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Running {
  const SweepTrial* trial = nullptr;
  fs::path staging;
  Clock::time_point start;
};

std::string HostName() {
  char name[256] = {0};
  if (gethostname(name, sizeof name - 1) != 0) return "host";
  return name;
}

// A trial is a pure function of the plan: its scenario file must still be the
// one that was planned.
void CheckScenarioUnchanged(const SweepTrial& t) {
  std::string now;
  try {
    now = FileContentHash(t.scenario);
  } catch (const std::runtime_error& e) {
    throw InputError(std::string(e.what()) + " (trial " + std::to_string(t.index) +
                     " of the plan)");
  }
  if (now != t.scenario_hash) {
    throw InputError(t.scenario.string() + ": changed since the sweep was planned (hash " + now +
                     ", planned " + t.scenario_hash + "); plan again into a new folder");
  }
}

fs::path SelfExecutable() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw EnvironmentError("cannot find this executable (/proc/self/exe): " + ec.message());
  return p;
}

// The environment of every trial: this one's, with CI=1 (no progress lines).
// A one-thread trial loses any LP_NUM_THREADS or OPENCV_FOR_THREADS_NUM set
// here, so that `run --threads 1` keeps Mesa and OpenCV on its one thread.
std::vector<std::string> ChildEnv(int trial_threads) {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) {
    const std::string s = *e;
    const bool replaced = s.rfind("CI=", 0) == 0 ||
                          (trial_threads == 1 && (s.rfind("LP_NUM_THREADS=", 0) == 0 ||
                                                  s.rfind("OPENCV_FOR_THREADS_NUM=", 0) == 0));
    if (!replaced) env.push_back(s);
  }
  env.push_back("CI=1");
  return env;
}

std::vector<char*> CStrings(std::vector<std::string>& v) {
  std::vector<char*> out;
  for (auto& s : v) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

pid_t Spawn(const fs::path& exe, const SweepTrial& t, const fs::path& staging, int trial_threads,
            const SweepRunOptions& options, std::vector<std::string> env) {
  std::vector<std::string> args = {exe.string(),
                                   "run",
                                   t.scenario.string(),
                                   "--out",
                                   (staging / "run").string(),
                                   "--threads",
                                   std::to_string(trial_threads)};
  // A trial keeps report.json and nees_pose.csv unless --keep all: it writes no more.
  if (!options.keep_all) {
    args.push_back("--outputs");
    args.push_back("report");
  }
  if (!options.frontend_cache.empty()) {
    args.push_back("--frontend-cache");
    args.push_back(fs::absolute(options.frontend_cache).string());
  }
  for (const auto& o : t.overrides) {
    args.push_back("--set");
    args.push_back(o.dotted_key + "=" + o.value);
  }
  const std::string log = (staging / "log.txt").string();
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
  auto argv = CStrings(args);
  auto envp = CStrings(env);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw EnvironmentError("cannot start " + exe.string() + ": " + std::strerror(rc));
  return pid;
}

std::string LogTail(const fs::path& log, int lines) {
  std::ifstream in(log);
  std::vector<std::string> all;
  for (std::string l; std::getline(in, l);) all.push_back(l);
  std::string out;
  for (std::size_t i = all.size() > static_cast<std::size_t>(lines) ? all.size() - lines : 0;
       i < all.size(); ++i) {
    out += all[i] + "\n";
  }
  return out;
}

// Moves run/report.json (and, unless keep_all, nothing else of the run) up
// into the staging folder, then writes trial.json and renames the folder into
// place.
void Finish(const fs::path& sweep_dir, const SweepPlan& plan, const Running& r, int exit_code,
            bool keep_all) {
  const SweepTrial& t = *r.trial;
  const fs::path run = r.staging / "run";
  std::error_code ec;
  for (const char* keep : {"report.json", "nees_pose.csv"}) {
    if (fs::exists(run / keep, ec)) fs::rename(run / keep, r.staging / keep, ec);
    if (ec) throw EnvironmentError("cannot move " + (run / keep).string() + ": " + ec.message());
  }
  if (!keep_all) fs::remove_all(run, ec);
  const TrialStatus status = StatusOfExit(exit_code);
  nlohmann::ordered_json overrides = nlohmann::ordered_json::array();
  for (const auto& o : t.overrides) overrides.push_back(o.dotted_key + "=" + o.value);
  nlohmann::ordered_json j = {
      {"id", t.id},
      {"index", t.index},
      {"plan_hash", plan.plan_hash},
      {"variant", plan.variants[t.variant].name},
      {"scenario", t.scenario.string()},
      {"scenario_name", t.scenario_name},
      {"seed", t.seed},
      {"overrides", overrides},
      {"exit_code", exit_code},
      {"status", TrialStatusName(status)},
      {"salsa_version", Version()},
      {"wall_s", std::chrono::duration<double>(Clock::now() - r.start).count()}};
  if (status == TrialStatus::kFailed) j["log_tail"] = LogTail(r.staging / "log.txt", 5);
  try {
    WriteFileAtomically(r.staging / "trial.json", j.dump(2) + "\n");
  } catch (const std::runtime_error& e) {
    throw EnvironmentError(e.what());
  }
  const fs::path final_dir = TrialDir(sweep_dir, t.id);
  fs::remove_all(final_dir, ec);
  fs::rename(r.staging, final_dir, ec);
  if (ec)
    throw EnvironmentError("cannot move " + r.staging.string() + " to " + final_dir.string() +
                           ": " + ec.message());
}

void StopAll(std::map<pid_t, Running>& running) {
  for (auto& [pid, r] : running) kill(pid, SIGINT);
  for (auto& [pid, r] : running) {
    int status = 0;
    waitpid(pid, &status, 0);
    std::error_code ec;
    fs::remove_all(r.staging, ec);
  }
  running.clear();
}

}  // namespace

const char* TrialStatusName(TrialStatus s) {
  switch (s) {
    case TrialStatus::kPassed:
      return "passed";
    case TrialStatus::kMissed:
      return "missed";
    case TrialStatus::kFailed:
      return "failed";
  }
  return "failed";
}

TrialStatus StatusOfExit(int exit_code) {
  if (exit_code == kExitPassed) return TrialStatus::kPassed;
  if (exit_code == kExitThresholdMissed) return TrialStatus::kMissed;
  return TrialStatus::kFailed;
}

fs::path TrialDir(const fs::path& sweep_dir, const std::string& id) {
  return sweep_dir / "trials" / id;
}

bool TrialDone(const fs::path& sweep_dir, const std::string& id) {
  std::error_code ec;
  const fs::path d = TrialDir(sweep_dir, id);
  return fs::is_regular_file(d / "trial.json", ec) && fs::is_regular_file(d / "report.json", ec);
}

namespace {

// Each pending trial's front-end cache entry (its key's hash), or "" where
// none applies (no cache, the scenario's faults turn it off, or it does not
// load: the trial itself then reports why).
std::vector<std::string> FrontEndKeys(const std::vector<const SweepTrial*>& pending,
                                      const fs::path& cache) {
  std::vector<std::string> keys(pending.size());
  if (cache.empty()) return keys;
  for (std::size_t i = 0; i < pending.size(); ++i) {
    try {
      const Scenario sc = LoadScenario(pending[i]->scenario, pending[i]->overrides);
      if (!FrontEndCacheUnsupported(sc)) keys[i] = FrontEndKeyFor(sc).hash;
    } catch (const std::exception&) {
    }
  }
  return keys;
}

}  // namespace

int TrialThreads(const SweepRunOptions& o) {
  if (o.trial_threads != 0) return o.trial_threads;
  return o.jobs > 1 ? 1 : 2;
}

SweepRunResult RunTrials(const fs::path& sweep_dir, const SweepPlan& plan,
                         const std::vector<int>& indices, const SweepRunOptions& options) {
  if (options.jobs < 1)
    throw InputError("-j " + std::to_string(options.jobs) + ": must be at least 1");
  const fs::path exe =
      options.salsa_executable.empty() ? SelfExecutable() : options.salsa_executable;
  if (options.trial_threads < 0 || options.trial_threads > 2) {
    throw InputError("--trial-threads " + std::to_string(options.trial_threads) +
                     ": must be 1 or 2");
  }
  const int trial_threads = TrialThreads(options);
  const std::vector<std::string> env = ChildEnv(trial_threads);
  std::error_code ec;
  fs::create_directories(sweep_dir / "trials", ec);
  if (ec)
    throw EnvironmentError("cannot create " + (sweep_dir / "trials").string() + ": " +
                           ec.message());

  SweepRunResult result;
  result.selected = static_cast<int>(indices.size());
  std::vector<const SweepTrial*> pending;
  for (const int i : indices) {
    const SweepTrial& t = plan.trials.at(i);
    if (TrialDone(sweep_dir, t.id)) {
      ++result.skipped;
    } else {
      CheckScenarioUnchanged(t);
      pending.push_back(&t);
    }
  }
  Progress progress("sweep: trial", static_cast<int>(pending.size()));
  std::map<pid_t, Running> running;
  // With a front-end cache, a trial whose entry another running trial is
  // building waits for it (and hits it) while trials of other entries go first.
  const std::vector<std::string> keys = FrontEndKeys(pending, options.frontend_cache);
  std::vector<bool> started(pending.size(), false);
  std::map<pid_t, std::string> building;  // running trial -> the entry it builds
  const auto entry_built = [&](const std::string& key) {
    return fs::exists(options.frontend_cache / key / "frames.bin", ec);
  };
  const auto next_trial = [&]() -> std::optional<std::size_t> {
    for (std::size_t i = 0; i < pending.size(); ++i) {
      if (started[i]) continue;
      const std::string& k = keys[i];
      bool waits = false;
      for (const auto& [pid, b] : building) waits = waits || (!k.empty() && b == k);
      if (!waits) return i;
    }
    return std::nullopt;
  };
  std::size_t launched = 0;
  int done = 0;
  while (launched < pending.size() || !running.empty()) {
    if (Interrupted()) {
      StopAll(running);
      throw InterruptedError();
    }
    while (static_cast<int>(running.size()) < options.jobs) {
      const auto i = next_trial();
      if (!i) break;
      started[*i] = true;
      ++launched;
      const SweepTrial& t = *pending[*i];
      Running r{&t,
                sweep_dir / "trials" / fmt::format(".partial-{}-{}-{}", t.id, HostName(), getpid()),
                Clock::now()};
      fs::remove_all(r.staging, ec);
      fs::create_directories(r.staging, ec);
      if (ec) throw EnvironmentError("cannot create " + r.staging.string() + ": " + ec.message());
      const pid_t pid = Spawn(exe, t, r.staging, trial_threads, options, env);
      running[pid] = r;
      if (!keys[*i].empty() && !entry_built(keys[*i])) building[pid] = keys[*i];
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      continue;
    }
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const Running r = it->second;
    running.erase(it);
    building.erase(pid);
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    if (Interrupted() || IsInterruptExit(code)) {
      fs::remove_all(r.staging, ec);
      StopAll(running);
      throw InterruptedError();
    }
    Finish(sweep_dir, plan, r, code, options.keep_all);
    switch (StatusOfExit(code)) {
      case TrialStatus::kPassed:
        ++result.passed;
        break;
      case TrialStatus::kMissed:
        ++result.missed;
        break;
      case TrialStatus::kFailed:
        ++result.failed;
        result.failed_ids.push_back(
            fmt::format("{} (trial {}, exit {})", r.trial->id, r.trial->index, code));
        break;
    }
    progress.Update(++done, fmt::format("failed {}  running {}", result.failed, running.size()));
  }
  progress.Finish();
  return result;
}

}  // namespace salsa::harness
