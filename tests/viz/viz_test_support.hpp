#pragma once
// Pixel inspection for the renderer tests.
#include <cstdlib>
#include <functional>

#include "viz/figure.hpp"

namespace ilosa::viz::testing {

/// Largest per-channel difference.
inline int color_distance(Rgb a, Rgb b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

/// Pixels in [x0, x1) × [y0, y1) for which `pred` holds.
inline int count_pixels(const Image& image, int x0, int y0, int x1, int y1,
                        const std::function<bool(Rgb)>& pred) {
  int n = 0;
  for (int y = std::max(0, y0); y < std::min(image.height, y1); ++y) {
    for (int x = std::max(0, x0); x < std::min(image.width, x1); ++x) n += pred(image.at(x, y));
  }
  return n;
}

inline bool not_white(Rgb c) { return color_distance(c, colors::kWhite) > 40; }

}  // namespace ilosa::viz::testing
