// GoogleTest's shard variables are not passed on to the `salsa` processes the
// CLI tests start (shard_env_util.cc).
#pragma once

namespace salsa::harness::testing {

// Removes GTEST_SHARD_INDEX, GTEST_TOTAL_SHARDS and GTEST_SHARD_STATUS_FILE from
// this process's environment.
void ForgetGtestShard();

}  // namespace salsa::harness::testing
