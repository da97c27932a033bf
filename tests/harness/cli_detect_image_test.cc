// `salsa detect IMAGE` on images it cannot take: exit 2 with one line naming
// the file (no decoder chatter), an oversized image refused before it is
// decoded; and the kinds it converts (grey, BGRA, 16-bit) detected.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <fstream>
#include <sstream>

#include "tests/harness/cli_test_util.h"
#include "tests/harness/test_inputs_util.h"

namespace salsa::harness {
namespace {

namespace fs = std::filesystem;
using testing::RunSalsa;
using testing::TempDir;

void ExpectBadImage(const TempDir& dir, const std::string& file, const std::string& needle) {
  const auto r = RunSalsa("detect " + file + " --out out", dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("salsa: " + file + ": "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(needle), std::string::npos) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  EXPECT_FALSE(fs::exists(dir / "out")) << "output written for bad input";
}

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void WriteBytes(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

TEST(CliDetectImage, NotAnImage) {
  TempDir dir;
  dir.Write("notes.png", "just some text, not a PNG\n");
  ExpectBadImage(dir, "notes.png", "not a decodable image");
  ExpectBadImage(dir, "missing.png", "no such image file");
}

TEST(CliDetectImage, TruncatedPngIsOneLine) {
  TempDir dir;
  testing::WriteTestImage(dir / "full.png", 320, 240);
  const std::string png = Read(dir / "full.png");
  WriteBytes(dir / "cut.png", png.substr(0, png.size() / 2));
  ExpectBadImage(dir, "cut.png", "not a decodable image");
}

TEST(CliDetectImage, HeaderClaiming100000SquaredIsRefusedBeforeDecoding) {
  TempDir dir;
  testing::WriteTestImage(dir / "small.png", 64, 64);
  std::string png = Read(dir / "small.png");
  const std::string huge = {0, 1, char(0x86), char(0xA0)};  // 100000, big-endian
  png.replace(16, 4, huge);
  png.replace(20, 4, huge);
  WriteBytes(dir / "huge.png", png);
  ExpectBadImage(dir, "huge.png",
                 "100000x100000 pixels is over salsa detect's limit of 16777216 pixels");
}

TEST(CliDetectImage, RealImagesOverTheLimit) {
  TempDir dir;
  ASSERT_TRUE(
      cv::imwrite((dir / "big.png").string(), cv::Mat(10000, 10000, CV_8UC1, cv::Scalar(128))));
  ExpectBadImage(dir, "big.png", "10000x10000 pixels is over");
  ASSERT_TRUE(
      cv::imwrite((dir / "big.jpg").string(), cv::Mat(4100, 4100, CV_8UC1, cv::Scalar(128))));
  ExpectBadImage(dir, "big.jpg", "4100x4100 pixels is over");
  fs::remove(dir / "big.png");
  fs::remove(dir / "big.jpg");
  ASSERT_TRUE(
      cv::imwrite((dir / "big.bmp").string(), cv::Mat(4100, 4100, CV_8UC1, cv::Scalar(128))));
  ExpectBadImage(dir, "big.bmp", "4100x4100 pixels is over");
}

TEST(CliDetectImage, ThinImagesAreRefused) {
  TempDir dir;
  ASSERT_TRUE(
      cv::imwrite((dir / "row.png").string(), cv::Mat(1, 300, CV_8UC3, cv::Scalar(10, 200, 30))));
  ExpectBadImage(dir, "row.png", "300x1 pixels is too small");
  ASSERT_TRUE(
      cv::imwrite((dir / "column.png").string(), cv::Mat(300, 1, CV_8UC1, cv::Scalar(100))));
  ExpectBadImage(dir, "column.png", "1x300 pixels is too small");
}

TEST(CliDetectImage, FloatImageIsNamedByItsBitDepth) {
  TempDir dir;
  if (!cv::imwrite((dir / "f.tiff").string(), cv::Mat(64, 64, CV_32FC1, cv::Scalar(0.5)))) {
    GTEST_SKIP() << "this OpenCV writes no float TIFF";
  }
  ExpectBadImage(dir, "f.tiff", "a 32-bit float image");
}

// Grey, BGRA and 16-bit images become 8-bit BGR and are detected.
TEST(CliDetectImage, GreyBgraAnd16BitImagesAreDetected) {
  TempDir dir;
  testing::WriteTestImage(dir / "bgr.png", 320, 240);
  const cv::Mat bgr = cv::imread((dir / "bgr.png").string());
  cv::Mat grey, bgra, deep, deep_grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  cv::cvtColor(bgr, bgra, cv::COLOR_BGR2BGRA);
  bgr.convertTo(deep, CV_16U, 257.0);
  grey.convertTo(deep_grey, CV_16U, 257.0);
  const std::pair<const char*, cv::Mat> images[] = {
      {"grey.png", grey}, {"bgra.png", bgra}, {"deep.png", deep}, {"deep_grey.png", deep_grey}};
  for (const auto& [name, img] : images) {
    ASSERT_TRUE(cv::imwrite((dir / name).string(), img)) << name;
    const auto r = RunSalsa(std::string("detect ") + name + " --out out_" + name, dir.path());
    EXPECT_EQ(r.exit_code, 0) << name << ": " << r.out;
    EXPECT_TRUE(fs::exists(dir / ("out_" + std::string(name)) / "features.json")) << name;
  }
  // A 16-bit image is the same picture as its 8-bit original.
  const std::string a = Read(dir / "out_deep.png/features.json");
  ASSERT_EQ(RunSalsa("detect bgr.png --out out_bgr", dir.path()).exit_code, 0);
  const std::string b = Read(dir / "out_bgr/features.json");
  auto funnel = [](const std::string& json) { return json.substr(json.find("\"funnel\""), 120); };
  EXPECT_EQ(funnel(a), funnel(b));
}

}  // namespace
}  // namespace salsa::harness
