// The synthetic room the detector tests run on is one image on every compiler:
// its random shapes were drawn in an order the compiler chose (a call's
// arguments are evaluated in an unspecified order), so a clang build drew
// another room and three detector tests failed there on a scene they were
// never written for. Its bytes are pinned here (FNV-1a, 64 bits).
#include <gtest/gtest.h>

#include <cstdint>

#include "tests/core/saliency/synthetic_scene.h"

namespace salsa::saliency {
namespace {

std::uint64_t Fnv1a(const cv::Mat& m) {
  std::uint64_t h = 14695981039346656037ull;
  for (int r = 0; r < m.rows; ++r) {
    const uchar* p = m.ptr(r);
    for (std::size_t i = 0; i < m.cols * m.elemSize(); ++i) {
      h ^= p[i];
      h *= 1099511628211ull;
    }
  }
  return h;
}

TEST(SyntheticScene, IsTheSameImageOnEveryCompiler) {
  using testing::Camouflage;
  using testing::MakeSyntheticRoom;
  EXPECT_EQ(Fnv1a(MakeSyntheticRoom().bgr), 0x044e3f46d388aa27ull);
  EXPECT_EQ(Fnv1a(MakeSyntheticRoom({640, 480}, 7, Camouflage::kDarkerWall).bgr),
            0x12417d652e46305cull);
  EXPECT_EQ(Fnv1a(MakeSyntheticRoom({320, 240}).bgr), 0x13a669eda9c112e9ull);
}

}  // namespace
}  // namespace salsa::saliency
