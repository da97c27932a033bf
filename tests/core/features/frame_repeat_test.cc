#include "core/features/frame_repeat.h"

#include <gtest/gtest.h>

namespace salsa::features {
namespace {

cv::Mat Image(int seed) {
  cv::Mat m(24, 32, CV_8UC3);
  cv::RNG rng(seed);
  rng.fill(m, cv::RNG::UNIFORM, 0, 256);
  return m;
}

TEST(RepeatedFrameCheck, TheFirstPairIsNewAndAnIdenticalPairRepeats) {
  RepeatedFrameCheck check;
  const cv::Mat l = Image(1), r = Image(2);
  EXPECT_FALSE(check.IsRepeat(l, r));
  EXPECT_TRUE(check.IsRepeat(l, r));                  // the same buffers
  EXPECT_TRUE(check.IsRepeat(l.clone(), r.clone()));  // the same pixels in new buffers
}

TEST(RepeatedFrameCheck, OneChangedPixelInEitherImageIsANewPair) {
  RepeatedFrameCheck check;
  cv::Mat l = Image(1), r = Image(2);
  EXPECT_FALSE(check.IsRepeat(l, r));
  cv::Mat l2 = l.clone();
  l2.at<cv::Vec3b>(5, 7)[2] ^= 1;
  EXPECT_FALSE(check.IsRepeat(l2, r));
  cv::Mat r2 = r.clone();
  r2.at<cv::Vec3b>(0, 0)[0] ^= 1;
  EXPECT_FALSE(check.IsRepeat(l2, r2));
  EXPECT_TRUE(check.IsRepeat(l2, r2));
}

TEST(RepeatedFrameCheck, KeepsACopySoACallerReusingItsBufferIsNotFooled) {
  RepeatedFrameCheck check;
  cv::Mat l = Image(1), r = Image(2);
  EXPECT_FALSE(check.IsRepeat(l, r));
  Image(3).copyTo(l);  // the caller writes the next frame into the same buffer
  EXPECT_FALSE(check.IsRepeat(l, r));
}

TEST(SameImage, ComparesSizeTypeAndPixels) {
  EXPECT_TRUE(SameImage(cv::Mat(), cv::Mat()));
  EXPECT_FALSE(SameImage(Image(1), Image(1)(cv::Rect(0, 0, 16, 24))));
  cv::Mat grey;
  cv::extractChannel(Image(1), grey, 0);
  EXPECT_FALSE(SameImage(Image(1), grey));
  EXPECT_TRUE(SameImage(Image(4), Image(4)));
}

}  // namespace
}  // namespace salsa::features
