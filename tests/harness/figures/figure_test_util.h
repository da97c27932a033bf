// Helpers for the figure tests: colour matching and an opt-in PNG dump.
#pragma once

#include <opencv2/core.hpp>
#include <string>

namespace salsa::harness::testing {

// True when every channel of `px` is within `tol` of `colour`.
bool Near(const cv::Vec3b& px, const cv::Scalar& colour, int tol = 40);

// The topmost row inside `rect` with a pixel Near `colour`, or -1.
int TopmostRow(const cv::Mat& img, const cv::Rect& rect, const cv::Scalar& colour, int tol = 40);

// Writes `img` to $SALSA_FIGURE_DUMP_DIR/<name>.png when that variable is set
// (to look at the figures); does nothing otherwise.
void MaybeDump(const cv::Mat& img, const std::string& name);

}  // namespace salsa::harness::testing
