#pragma once
// Margins and font sizes shared by the axes layout and its decorations (private to src/viz).
namespace ilosa::viz::detail {

inline constexpr int kMarginLeft = 66;      // y tick labels and the y label
inline constexpr int kMarginBottom = 48;    // x tick labels and the x label
inline constexpr int kMarginTopTitle = 30;  // with a title
inline constexpr int kMarginTop = 12;       // without
inline constexpr int kMarginRight = 16;
inline constexpr int kColorbarGap = 12;  // plot area → bar
inline constexpr int kColorbarWidth = 16;
inline constexpr int kColorbarMargin = 104;  // gap + bar + tick labels + label
inline constexpr int kTickLength = 5;
inline constexpr double kTickFont = 0.4;
inline constexpr double kLabelFont = 0.48;
inline constexpr double kTitleFont = 0.55;
inline constexpr double kLegendFont = 0.42;

}  // namespace ilosa::viz::detail
