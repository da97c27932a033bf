// Captions for the pictures salsa writes: a title strip above a picture, text
// with a halo over one, and the stacking of strip, picture and colour bar.
// Deterministic, LINE_AA, FONT_HERSHEY_SIMPLEX.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace salsa::harness {

inline const cv::Scalar kCaptionInk(30, 30, 30);

// A white caption strip `width` wide: `title` in a larger font, then `lines` in
// a smaller one, one per row; a line too wide for `width` is drawn smaller
// (down to a floor, then it is cut at the right edge).
// Its height is CaptionStripHeight(lines.size()).
cv::Mat CaptionStrip(const std::string& title, const std::vector<std::string>& lines, int width);
int CaptionStripHeight(int lines);
// The width at which every line fits at its full font size.
int CaptionStripWidth(const std::string& title, const std::vector<std::string>& lines);

// The pictures one above the other, left-aligned, padded white to the widest.
// CV_8UC1 pictures are converted to BGR; empty ones are skipped.
cv::Mat StackVertically(const std::vector<cv::Mat>& pictures);

// Text with a white halo at `origin` (baseline left), legible over a picture.
void PutCaptionText(cv::Mat& img, const std::string& text, cv::Point origin, double scale,
                    const cv::Scalar& colour = kCaptionInk);

// Width in pixels of `text` at `scale` (thickness 1).
int CaptionTextWidth(const std::string& text, double scale);

}  // namespace salsa::harness
