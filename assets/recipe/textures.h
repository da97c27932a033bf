// The texture recipe of the three-room scene (textures.cc): deterministic
// posters, the fridge front and the floor, drawn at any size.
#pragma once

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace salsa::recipe {

// The ten poster designs: travel, abstract, chart, movie, map, calendar,
// landscape, concert, chess, botanical.
const std::vector<std::string>& PosterNames();

// A texture by name (a poster name, "fridge_front" or "floor_wood") at `size`;
// an empty image for an unknown name. Same name and size, same pixels. At
// another aspect than the design's it is drawn at the design's and resized.
cv::Mat3b Texture(const std::string& name, cv::Size size);

// A design's own aspect (width / height); 0 for an unknown name.
double DesignAspect(const std::string& name);

// The pixel size of a w_m x h_m poster: the long side 512 px, the aspect kept.
cv::Size ImageSize(double w_m, double h_m);

}  // namespace salsa::recipe
