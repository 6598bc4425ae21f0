// How radiosity becomes what a screen shows, the same in every output a user looks at: the
// PNG's pixels and the exported meshes' colours, so a mesh opened in a viewer looks like the
// image.
#pragma once

#include <algorithm>
#include <cmath>

namespace radiosity {

struct ToneMap {
  double white = 1;  // the radiosity shown as white: the exposure

  // Linear display value in [0, 1]: what glTF's COLOR_0 holds (the viewer encodes it to sRGB).
  double linear(double radiosity) const { return std::clamp(radiosity / white, 0.0, 1.0); }
  // 8-bit sRGB of the same value: the PNG's pixels and the PLY's colours.
  unsigned char srgb(double radiosity) const {
    const double v = linear(radiosity);
    const double encoded = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055;
    return static_cast<unsigned char>(std::lround(255 * encoded));
  }
};

}  // namespace radiosity
