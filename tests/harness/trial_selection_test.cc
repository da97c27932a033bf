#include "harness/trial_selection.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <map>

#include "harness/errors.h"
#include "tests/harness/shard_env.h"

namespace salsa::harness {
namespace {

EnvLookup Env(std::map<std::string, std::string> vars) {
  return [vars](const char* name) -> std::optional<std::string> {
    const auto it = vars.find(name);
    if (it == vars.end()) return std::nullopt;
    return it->second;
  };
}

const EnvLookup kNoEnv = Env({});

TEST(TrialSelection, AllTrialsWithoutIndexShardOrEngine) {
  const auto s = SelectTrials(3, std::nullopt, std::nullopt, kNoEnv);
  EXPECT_EQ(s.indices, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(s.source, "all");
}

TEST(TrialSelection, ExplicitIndexAndShard) {
  EXPECT_EQ(SelectTrials(5, 3, std::nullopt, kNoEnv).indices, (std::vector<int>{3}));
  EXPECT_EQ(SelectTrials(7, std::nullopt, "1/3", kNoEnv).indices, (std::vector<int>{1, 4}));
  EXPECT_THROW(SelectTrials(5, 5, std::nullopt, kNoEnv), InputError);
  EXPECT_THROW(SelectTrials(5, 1, "0/2", kNoEnv), InputError);
  EXPECT_THROW(SelectTrials(5, std::nullopt, "3/3", kNoEnv), InputError);
  EXPECT_THROW(SelectTrials(5, std::nullopt, "1", kNoEnv), InputError);
  EXPECT_THROW(SelectTrials(5, std::nullopt, "a/2", kNoEnv), InputError);
  // The flag wins over an engine's variable.
  EXPECT_EQ(SelectTrials(5, 0, std::nullopt, Env({{"SLURM_ARRAY_TASK_ID", "4"}})).indices,
            (std::vector<int>{0}));
}

TEST(TrialSelection, EnginesInTheDocumentedOrder) {
  EXPECT_EQ(SelectTrials(9, {}, {}, Env({{"SALSA_TRIAL_INDEX", "2"}, {"SLURM_ARRAY_TASK_ID", "5"}}))
                .indices,
            (std::vector<int>{2}));
  auto slurm = SelectTrials(9, {}, {},
                            Env({{"SLURM_ARRAY_TASK_ID", "5"},
                                 {"SLURM_ARRAY_TASK_COUNT", "9"},
                                 {"JOB_COMPLETION_INDEX", "1"}}));
  EXPECT_EQ(slurm.indices, (std::vector<int>{5}));
  EXPECT_EQ(slurm.source, "SLURM_ARRAY_TASK_ID");
  EXPECT_EQ(
      SelectTrials(9, {}, {}, Env({{"JOB_COMPLETION_INDEX", "1"}, {"CI_NODE_INDEX", "1"}})).indices,
      (std::vector<int>{1}));
  EXPECT_EQ(SelectTrials(9, {}, {}, Env({{"AWS_BATCH_JOB_ARRAY_INDEX", "8"}})).indices,
            (std::vector<int>{8}));
  // GitLab is 1-based.
  EXPECT_EQ(SelectTrials(5, {}, {}, Env({{"CI_NODE_INDEX", "1"}, {"CI_NODE_TOTAL", "2"}})).indices,
            (std::vector<int>{0, 2, 4}));
  EXPECT_THROW(SelectTrials(5, {}, {}, Env({{"CI_NODE_INDEX", "0"}, {"CI_NODE_TOTAL", "2"}})),
               InputError);
  EXPECT_THROW(SelectTrials(5, {}, {}, Env({{"CI_NODE_INDEX", "1"}})), InputError);
  const auto g = SelectTrials(5, {}, {},
                              Env({{"GTEST_SHARD_INDEX", "1"},
                                   {"GTEST_TOTAL_SHARDS", "2"},
                                   {"GTEST_SHARD_STATUS_FILE", "/tmp/x"}}));
  EXPECT_EQ(g.indices, (std::vector<int>{1, 3}));
  EXPECT_EQ(g.status_file, "/tmp/x");
}

TEST(TrialSelection, ArraysSmallerThanThePlanShardAndLargerOnesIdle) {
  // 4 Slurm tasks over 10 trials: task 1 takes 1, 5, 9.
  EXPECT_EQ(
      SelectTrials(10, {}, {}, Env({{"SLURM_ARRAY_TASK_ID", "1"}, {"SLURM_ARRAY_TASK_COUNT", "4"}}))
          .indices,
      (std::vector<int>{1, 5, 9}));
  // An array starting at 1 (--array=1-4).
  EXPECT_EQ(SelectTrials(10, {}, {},
                         Env({{"SLURM_ARRAY_TASK_ID", "1"},
                              {"SLURM_ARRAY_TASK_COUNT", "4"},
                              {"SLURM_ARRAY_TASK_MIN", "1"}}))
                .indices,
            (std::vector<int>{0, 4, 8}));
  EXPECT_TRUE(SelectTrials(3, {}, {}, Env({{"JOB_COMPLETION_INDEX", "7"}})).indices.empty());
  EXPECT_THROW(SelectTrials(3, {}, {}, Env({{"SLURM_ARRAY_TASK_ID", "x"}})), InputError);
  EXPECT_THROW(SelectTrials(3, {}, {}, Env({{"SALSA_TRIAL_INDEX", "-1"}})), InputError);
}

// Run as a gtest shard (the sanitizer build), this binary's tests start `salsa`
// processes that must not take its shard for their own trial selection.
TEST(TrialSelection, TheCliTestsPassNoGtestShardToTheSalsaTheyStart) {
  EXPECT_EQ(std::getenv("GTEST_SHARD_INDEX"), nullptr) << "a test sees its gtest shard";
  EXPECT_EQ(std::getenv("GTEST_TOTAL_SHARDS"), nullptr);
  setenv("GTEST_SHARD_INDEX", "1", 1);
  setenv("GTEST_TOTAL_SHARDS", "2", 1);
  testing::ForgetGtestShard();
  EXPECT_EQ(std::getenv("GTEST_SHARD_INDEX"), nullptr);
  EXPECT_EQ(std::getenv("GTEST_TOTAL_SHARDS"), nullptr);
}

}  // namespace
}  // namespace salsa::harness
