#include "viz/figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/atomic_file.hpp"
#include "common/errors.hpp"
#include "viz/detail/canvas.hpp"

namespace ilosa::viz {

void Range::validate(const std::string& field) const {
  require(std::isfinite(min) && std::isfinite(max) && min < max, field,
          ": needs finite min < max, got ", min, ":", max);
}

Range parse_range(const std::string& text, const std::string& field) {
  const auto colon = text.find(':');
  require(colon != std::string::npos && text.find(':', colon + 1) == std::string::npos, field,
          ": expected 'min:max', got '", text, "'");
  const auto number = [&](const std::string& part) {
    char* end = nullptr;
    const double v = std::strtod(part.c_str(), &end);
    require(!part.empty() && end == part.c_str() + part.size(), field, ": '", part,
            "' is not a number in '", text, "'");
    return v;
  };
  const Range r{number(text.substr(0, colon)), number(text.substr(colon + 1))};
  r.validate(field + " '" + text + "'");
  return r;
}

std::vector<double> nice_ticks(const Range& range, int max_ticks) {
  range.validate("tick range");
  require(max_ticks >= 2, "max_ticks: needs at least 2, got ", max_ticks);
  // The smallest step of the form {1, 2, 2.5, 5} × 10^k that gives at most max_ticks ticks.
  const double rough = range.span() / (max_ticks - 1);
  const double decade = std::pow(10.0, std::floor(std::log10(rough)));
  std::vector<double> ticks;
  for (double mantissa : {1.0, 2.0, 2.5, 5.0, 10.0, 20.0}) {
    const double step = mantissa * decade;
    const double first = std::ceil(range.min / step - 1e-9);
    const double last = std::floor(range.max / step + 1e-9);
    if (last - first + 1 > max_ticks) continue;
    // k · mantissa / 10^-e is the correctly rounded decimal (0.6, not 3 · 0.2 = 0.6000…01).
    const double inverse_decade = std::round(1 / decade);
    for (double k = first; k <= last; k += 1) {
      const double v = decade < 1 ? k * mantissa / inverse_decade : k * step;
      ticks.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
    }
    return ticks;
  }
  ILOSA_DEMAND(false);
  return ticks;
}

double ColorbarLayout::row_of(double value) const {
  const double t = scale.normalized(value);
  return bar.y + 0.5 + (1.0 - t) * (bar.height - 1);
}

Rgb Image::at(int x, int y) const {
  require(x >= 0 && y >= 0 && x < width && y < height, "image pixel (", x, ", ", y, ") outside ",
          width, " x ", height);
  const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

std::string encode_png(const Image& image) {
  require(image.width > 0 && image.height > 0 &&
              image.rgb.size() == static_cast<std::size_t>(image.width) * image.height * 3,
          "image: ", image.width, " x ", image.height, " with ", image.rgb.size(), " bytes");
  const cv::Mat rgb(image.height, image.width, CV_8UC3,
                    const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  // Fixed settings; OpenCV's PNG writer adds no time or text chunks, so bytes follow pixels.
  std::vector<uchar> bytes;
  const bool ok = cv::imencode(
      ".png", bgr, bytes,
      {cv::IMWRITE_PNG_COMPRESSION, 6, cv::IMWRITE_PNG_STRATEGY, cv::IMWRITE_PNG_STRATEGY_DEFAULT});
  ILOSA_DEMAND(ok);
  return std::string(bytes.begin(), bytes.end());
}

void save_png(const Image& image, const std::string& path) {
  write_file_atomically(path, encode_png(image));
}

void FigureOptions::validate() const {
  require(width_px >= 100 && width_px <= 20000, "figure width_px: needs 100 … 20000, got ",
          width_px);
  require(height_px >= 100 && height_px <= 20000, "figure height_px: needs 100 … 20000, got ",
          height_px);
  require(rows >= 1 && rows <= 10, "figure rows: needs 1 … 10, got ", rows);
  require(cols >= 1 && cols <= 10, "figure cols: needs 1 … 10, got ", cols);
}

namespace {
constexpr int kFigureTitleHeight = 34;
constexpr double kFigureTitleScale = 0.7;
}  // namespace

Figure::Figure(FigureOptions options) : options_(std::move(options)) {
  options_.validate();
  const int top = options_.title.empty() ? 0 : kFigureTitleHeight;
  const int cell_w = options_.width_px / options_.cols;
  const int cell_h = (options_.height_px - top) / options_.rows;
  for (int r = 0; r < options_.rows; ++r) {
    for (int c = 0; c < options_.cols; ++c) {
      axes_.push_back(std::make_unique<Axes>(
          PixelRect{c * cell_w, top + r * cell_h, cell_w, cell_h}, AxesOptions{}));
    }
  }
}

Figure::~Figure() = default;

Axes& Figure::axes(int row, int col) {
  require(row >= 0 && row < options_.rows && col >= 0 && col < options_.cols, "figure axes (", row,
          ", ", col, ") outside the ", options_.rows, " x ", options_.cols, " grid");
  return *axes_[static_cast<std::size_t>(row * options_.cols + col)];
}

const Axes& Figure::axes(int row, int col) const {
  return const_cast<Figure*>(this)->axes(row, col);
}

Image Figure::render() const {
  detail::Canvas canvas(options_.width_px, options_.height_px, options_.background);
  if (!options_.title.empty()) {
    canvas.text(options_.title, {0.5 * options_.width_px, 0.5 * kFigureTitleHeight},
                detail::Align::kCenter, detail::Align::kCenter, kFigureTitleScale, colors::kBlack);
  }
  for (const auto& axes : axes_) axes->render(canvas);
  const cv::Mat& m = canvas.image();
  Image image;
  image.width = m.cols;
  image.height = m.rows;
  image.rgb.assign(m.data, m.data + m.total() * m.elemSize());
  return image;
}

void Figure::save_png(const std::string& path) const { viz::save_png(render(), path); }

}  // namespace ilosa::viz
