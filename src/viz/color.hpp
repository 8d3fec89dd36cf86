#pragma once
// Colours and colour maps of the figures. A colour map turns a value into a colour through a
// ColorScale (value range → [0, 1] → colour); the colour bar of a heat map or field draws the
// same scale, so a test can check that a known value lands on a known colour.
#include <cstdint>
#include <string>

namespace ilosa::viz {

/// An 8-bit sRGB colour.
struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb& a, const Rgb& b) {
    return a.r == b.r && a.g == b.g && a.b == b.b;
  }
  friend bool operator!=(const Rgb& a, const Rgb& b) { return !(a == b); }
};

namespace colors {
inline constexpr Rgb kBlack{0, 0, 0};
inline constexpr Rgb kWhite{255, 255, 255};
inline constexpr Rgb kGrey{128, 128, 128};
inline constexpr Rgb kLightGrey{220, 220, 220};
inline constexpr Rgb kRed{214, 39, 40};
inline constexpr Rgb kGreen{44, 160, 44};
inline constexpr Rgb kBlue{31, 119, 180};
inline constexpr Rgb kOrange{255, 127, 14};
/// The i-th colour of the line cycle (matplotlib's "tab10", i taken modulo 10).
Rgb cycle(int i);
}  // namespace colors

/// Perceptually ordered colour maps (matplotlib's data, sampled at 9 knots, linear between).
enum class Colormap {
  kViridis,  ///< dark blue → green → yellow: magnitudes
  kMagma,    ///< black → purple → orange → light yellow: variances
  kGreys,    ///< white → black
};

/// "viridis", "magma", "greys"; InvalidInput naming `field` for anything else.
Colormap colormap_from_string(const std::string& name, const std::string& field = "colormap");
std::string to_string(Colormap map);

/// The map's colour at t ∈ [0, 1] (t is clamped; NaN is an internal error → InvalidInput).
Rgb colormap_color(Colormap map, double t);

/// A value range shown with a colour map: values below `min` get the first colour, above `max`
/// the last. Requires finite min < max (InvalidInput naming `field`).
struct ColorScale {
  double min = 0;
  double max = 1;
  Colormap map = Colormap::kViridis;
  /// Checks the range; `field` names it in the message.
  void validate(const std::string& field = "color scale") const;
  /// (value − min)/(max − min), clamped to [0, 1].
  double normalized(double value) const;
  Rgb color(double value) const { return colormap_color(map, normalized(value)); }
};

}  // namespace ilosa::viz
