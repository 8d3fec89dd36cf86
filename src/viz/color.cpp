#include "viz/color.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "common/errors.hpp"

namespace ilosa::viz {
namespace {

using Knots = std::array<Rgb, 9>;

// matplotlib's colour maps at t = 0, 1/8, …, 1 (its _cm_listed data, rounded to 8 bits).
constexpr Knots kViridis{{{68, 1, 84},
                          {71, 45, 123},
                          {59, 82, 139},
                          {44, 114, 142},
                          {33, 145, 140},
                          {40, 174, 128},
                          {94, 201, 98},
                          {173, 220, 48},
                          {253, 231, 37}}};
constexpr Knots kMagma{{{0, 0, 4},
                        {28, 16, 68},
                        {79, 18, 123},
                        {129, 37, 129},
                        {181, 54, 122},
                        {229, 80, 100},
                        {251, 135, 97},
                        {254, 194, 135},
                        {252, 253, 191}}};
constexpr Knots kGreys{{{255, 255, 255},
                        {240, 240, 240},
                        {217, 217, 217},
                        {189, 189, 189},
                        {150, 150, 150},
                        {115, 115, 115},
                        {82, 82, 82},
                        {37, 37, 37},
                        {0, 0, 0}}};

const Knots& knots(Colormap map) {
  switch (map) {
    case Colormap::kViridis:
      return kViridis;
    case Colormap::kMagma:
      return kMagma;
    case Colormap::kGreys:
      return kGreys;
  }
  ILOSA_DEMAND(false);
  return kViridis;
}

constexpr std::array<Rgb, 10> kTab10{{{31, 119, 180},
                                      {255, 127, 14},
                                      {44, 160, 44},
                                      {214, 39, 40},
                                      {148, 103, 189},
                                      {140, 86, 75},
                                      {227, 119, 194},
                                      {127, 127, 127},
                                      {188, 189, 34},
                                      {23, 190, 207}}};

}  // namespace

Rgb colors::cycle(int i) { return kTab10[static_cast<std::size_t>(((i % 10) + 10) % 10)]; }

Colormap colormap_from_string(const std::string& name, const std::string& field) {
  if (name == "viridis") return Colormap::kViridis;
  if (name == "magma") return Colormap::kMagma;
  if (name == "greys") return Colormap::kGreys;
  throw InvalidInput(field + ": unknown colour map '" + name + "' (viridis, magma, greys)");
}

std::string to_string(Colormap map) {
  switch (map) {
    case Colormap::kViridis:
      return "viridis";
    case Colormap::kMagma:
      return "magma";
    case Colormap::kGreys:
      return "greys";
  }
  ILOSA_DEMAND(false);
  return {};
}

Rgb colormap_color(Colormap map, double t) {
  require(!std::isnan(t), "colour map position is NaN");
  const Knots& k = knots(map);
  const double s = std::clamp(t, 0.0, 1.0) * (k.size() - 1);
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(s), k.size() - 2);
  const double w = s - static_cast<double>(i);
  const auto mix = [w](std::uint8_t a, std::uint8_t b) {
    return static_cast<std::uint8_t>(std::lround(a + w * (static_cast<double>(b) - a)));
  };
  return {mix(k[i].r, k[i + 1].r), mix(k[i].g, k[i + 1].g), mix(k[i].b, k[i + 1].b)};
}

void ColorScale::validate(const std::string& field) const {
  require(std::isfinite(min) && std::isfinite(max) && min < max, field,
          ": needs finite min < max, got min ", min, ", max ", max);
}

double ColorScale::normalized(double value) const {
  require(!std::isnan(value), "colour scale: value is NaN");
  return std::clamp((value - min) / (max - min), 0.0, 1.0);
}

}  // namespace ilosa::viz
