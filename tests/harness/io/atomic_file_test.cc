#include "harness/io/atomic_file.h"

#include "harness/errors.h"

#include "tests/harness/io/temp_dir_test.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

namespace salsa::harness {
namespace {

// A fresh folder per test, removed afterwards.
class AtomicFile : public testing::TempDirTest {};

TEST_F(AtomicFile, WritesAndReplacesWithoutLeavingATemporaryFile) {
  const auto path = dir_ / "a.txt";
  WriteFileAtomically(path, "first");
  WriteFileAtomically(path, std::string("sec\0nd", 6));
  EXPECT_EQ(ReadAll(path), std::string("sec\0nd", 6));
  EXPECT_EQ(Entries(), 1);
}

TEST_F(AtomicFile, AMissingFolderIsAnErrorNamingThePath) {
  const auto path = dir_ / "no_such_dir" / "a.txt";
  try {
    WriteFileAtomically(path, "x");
    FAIL() << "expected EnvironmentError";
  } catch (const EnvironmentError& e) {  // exit 3, not an internal error
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(Entries(), 0);
}

TEST_F(AtomicFile, AFailedRenameRemovesTheTemporaryFile) {
  const auto path = dir_ / "target";
  std::filesystem::create_directories(path / "occupied");  // a non-empty folder cannot be replaced
  EXPECT_THROW(WriteFileAtomically(path, "x"), EnvironmentError);
  EXPECT_EQ(Entries(), 1);
}

TEST_F(AtomicFile, ImagesRoundTripThroughTheirFormat) {
  cv::Mat img(4, 5, CV_8UC3);
  cv::randu(img, 0, 255);
  const auto path = dir_ / "img.png";
  WriteImageAtomically(path, img);
  const cv::Mat back = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(back.size(), img.size());
  EXPECT_EQ(cv::norm(back, img, cv::NORM_INF), 0.0);
}

TEST_F(AtomicFile, AnImageWithoutAKnownExtensionIsAnError) {
  const cv::Mat img = cv::Mat::zeros(2, 2, CV_8U);
  EXPECT_THROW(WriteImageAtomically(dir_ / "img", img), std::runtime_error);
  EXPECT_THROW(WriteImageAtomically(dir_ / "img.nosuchformat", img), std::runtime_error);
  EXPECT_EQ(Entries(), 0);
}

}  // namespace
}  // namespace salsa::harness
