// When ctest runs this binary as one of several gtest shards (the sanitizer
// build: SALSA_WHOLE_BINARY_TESTS, cmake/salsa_module.cmake), GoogleTest's
// GTEST_SHARD_INDEX / GTEST_TOTAL_SHARDS are in the environment, and every
// `salsa` a test starts would inherit them: `salsa sweep run DIR` reads them as
// its own trial selection (harness/trial_selection.h) and would run a shard of
// the trials. GoogleTest has chosen this binary's tests before a global
// environment is set up, so the variables are removed then.
#include <gtest/gtest.h>

#include <cstdlib>

#include "tests/harness/shard_env.h"

namespace salsa::harness::testing {

void ForgetGtestShard() {
  unsetenv("GTEST_SHARD_INDEX");
  unsetenv("GTEST_TOTAL_SHARDS");
  unsetenv("GTEST_SHARD_STATUS_FILE");
}

namespace {

class ForgetTheShard : public ::testing::Environment {
 public:
  void SetUp() override { ForgetGtestShard(); }
};

[[maybe_unused]] ::testing::Environment* const kForgetTheShard =
    ::testing::AddGlobalTestEnvironment(new ForgetTheShard);

}  // namespace
}  // namespace salsa::harness::testing
