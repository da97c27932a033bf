#include "harness/trial_selection.h"

#include <cstdlib>

#include "harness/errors.h"

namespace salsa::harness {
namespace {

long long ParseIndex(const std::string& text, const std::string& what) {
  std::size_t used = 0;
  long long v = -1;
  try {
    v = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || v < 0) {
    throw InputError(what + "='" + text + "': expected a non-negative integer");
  }
  return v;
}

TrialSelection One(int trial_count, long long i, std::string source) {
  TrialSelection s{{}, std::move(source), ""};
  if (i < trial_count) s.indices.push_back(static_cast<int>(i));
  return s;
}

TrialSelection Shard(int trial_count, long long k, long long n, std::string source) {
  if (n < 1 || k >= n) {
    throw InputError(source + ": shard " + std::to_string(k) + " of " + std::to_string(n) +
                     " does not exist (0 <= shard < count)");
  }
  TrialSelection s{{}, std::move(source), ""};
  for (int i = 0; i < trial_count; ++i) {
    if (i % n == k) s.indices.push_back(i);
  }
  return s;
}

// Slurm and AWS Batch arrays: one trial per task, or shards when the array is smaller.
TrialSelection Array(int trial_count, const std::string& id_var, const std::string& id,
                     const std::optional<std::string>& count,
                     const std::optional<std::string>& min) {
  const long long base = min ? ParseIndex(*min, "array minimum") : 0;
  const long long i = ParseIndex(id, id_var);
  if (i < base)
    throw InputError(id_var + "=" + id + " is below the array's first index " +
                     std::to_string(base));
  if (count) {
    const long long n = ParseIndex(*count, id_var + " count");
    if (n >= 1 && n < trial_count) return Shard(trial_count, i - base, n, id_var);
  }
  return One(trial_count, i - base, id_var);
}

}  // namespace

std::optional<std::string> ProcessEnv(const char* name) {
  const char* v = std::getenv(name);
  if (!v || !*v) return std::nullopt;
  return std::string(v);
}

TrialSelection SelectTrials(int trial_count, const std::optional<int>& index,
                            const std::optional<std::string>& shard, const EnvLookup& env) {
  if (index && shard) throw InputError("--index and --shard exclude each other");
  if (index) {
    if (*index < 0 || *index >= trial_count) {
      throw InputError("--index " + std::to_string(*index) + ": the plan has trials 0 to " +
                       std::to_string(trial_count - 1));
    }
    return One(trial_count, *index, "--index");
  }
  if (shard) {
    const auto slash = shard->find('/');
    if (slash == std::string::npos)
      throw InputError("--shard '" + *shard + "': expected K/N, e.g. 0/4");
    return Shard(trial_count, ParseIndex(shard->substr(0, slash), "--shard K"),
                 ParseIndex(shard->substr(slash + 1), "--shard N"), "--shard");
  }
  if (auto v = env("SALSA_TRIAL_INDEX"))
    return One(trial_count, ParseIndex(*v, "SALSA_TRIAL_INDEX"), "SALSA_TRIAL_INDEX");
  if (auto v = env("SLURM_ARRAY_TASK_ID")) {
    return Array(trial_count, "SLURM_ARRAY_TASK_ID", *v, env("SLURM_ARRAY_TASK_COUNT"),
                 env("SLURM_ARRAY_TASK_MIN"));
  }
  if (auto v = env("JOB_COMPLETION_INDEX")) {
    return One(trial_count, ParseIndex(*v, "JOB_COMPLETION_INDEX"), "JOB_COMPLETION_INDEX");
  }
  if (auto v = env("AWS_BATCH_JOB_ARRAY_INDEX")) {
    return Array(trial_count, "AWS_BATCH_JOB_ARRAY_INDEX", *v, env("AWS_BATCH_JOB_ARRAY_SIZE"),
                 std::nullopt);
  }
  if (auto v = env("CI_NODE_INDEX")) {
    const long long i = ParseIndex(*v, "CI_NODE_INDEX");
    const auto total = env("CI_NODE_TOTAL");
    if (!total) throw InputError("CI_NODE_INDEX is set but CI_NODE_TOTAL is not");
    if (i < 1) throw InputError("CI_NODE_INDEX=" + *v + ": GitLab's node index is 1-based");
    return Shard(trial_count, i - 1, ParseIndex(*total, "CI_NODE_TOTAL"), "CI_NODE_INDEX");
  }
  if (auto v = env("GTEST_SHARD_INDEX")) {
    const auto total = env("GTEST_TOTAL_SHARDS");
    if (!total) throw InputError("GTEST_SHARD_INDEX is set but GTEST_TOTAL_SHARDS is not");
    TrialSelection s = Shard(trial_count, ParseIndex(*v, "GTEST_SHARD_INDEX"),
                             ParseIndex(*total, "GTEST_TOTAL_SHARDS"), "GTEST_SHARD_INDEX");
    if (auto f = env("GTEST_SHARD_STATUS_FILE")) s.status_file = *f;
    return s;
  }
  TrialSelection all{{}, "all", ""};
  for (int i = 0; i < trial_count; ++i) all.indices.push_back(i);
  return all;
}

}  // namespace salsa::harness
