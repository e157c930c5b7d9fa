#pragma once
// Reading a drawn figure's pixels back, for the renderers' tests.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "iglic/render/surface.h"

namespace iglic::render {

/// Pixel (x, y) of `image`, 0xRRGGBB.
inline std::uint32_t pixel(const RenderedImage& image, int x, int y) {
  return image.rgb[static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
                   static_cast<std::size_t>(x)];
}

/// The mean of a pixel's channels, 0 (black) to 255 (white).
inline int brightness(std::uint32_t rgb) {
  return static_cast<int>(((rgb >> 16) & 0xffU) + ((rgb >> 8) & 0xffU) + (rgb & 0xffU)) / 3;
}

/// The darkest pixel within `radius` of the page point (x, y) at scale 1.
inline int darkest_near(const RenderedImage& image, double x, double y, int radius) {
  int darkest = 255;
  const int cx = static_cast<int>(std::floor(x));
  const int cy = static_cast<int>(std::floor(y));
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      darkest = std::min(darkest, brightness(pixel(image, cx + dx, cy + dy)));
    }
  }
  return darkest;
}

}  // namespace iglic::render
