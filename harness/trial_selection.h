// Which trials of a plan this process runs: an explicit --index or --shard,
// else the index an existing engine hands its task, else all of them.
//
// Read in this order (the first one set wins):
//   --index I                      the one trial I (0-based)
//   --shard K/N                    trials i with i mod N == K (0 <= K < N)
//   SALSA_TRIAL_INDEX              one trial
//   SLURM_ARRAY_TASK_ID            with SLURM_ARRAY_TASK_COUNT (and _MIN, default 0):
//                                  one trial when the array has as many tasks as
//                                  the plan has trials or more, else shard
//                                  (ID - MIN) of COUNT
//   JOB_COMPLETION_INDEX           (Kubernetes Indexed Job) one trial
//   AWS_BATCH_JOB_ARRAY_INDEX      with AWS_BATCH_JOB_ARRAY_SIZE, as Slurm
//   CI_NODE_INDEX / CI_NODE_TOTAL  (GitLab `parallel:`, 1-based) shard INDEX-1 of TOTAL
//   GTEST_SHARD_INDEX / GTEST_TOTAL_SHARDS   shard INDEX of TOTAL
//   otherwise                      every trial
// An index past the last trial selects none (an array larger than the plan).
// A malformed value is an InputError naming the flag or variable.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace salsa::harness {

struct TrialSelection {
  std::vector<int> indices;  // ascending
  std::string source;        // "all", "--index", "--shard", or the variable that chose
  std::string
      status_file;  // GTEST_SHARD_STATUS_FILE to touch, when sharded by GoogleTest's variables
};

using EnvLookup = std::function<std::optional<std::string>(const char* name)>;

// The process environment.
std::optional<std::string> ProcessEnv(const char* name);

TrialSelection SelectTrials(int trial_count, const std::optional<int>& index,
                            const std::optional<std::string>& shard,
                            const EnvLookup& env = ProcessEnv);

}  // namespace salsa::harness
