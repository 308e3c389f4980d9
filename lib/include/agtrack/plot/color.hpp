#pragma once
// Colours for the plotting module: a plain RGB struct and a palette of distinguishable colours.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace agtrack {

/// 8-bit sRGB colour. RGB order (not OpenCV's BGR) because that is how people write colours.
struct Color {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;

  friend bool operator==(const Color& lhs, const Color& rhs) {
    return lhs.r == rhs.r && lhs.g == rhs.g && lhs.b == rhs.b;
  }
  friend bool operator!=(const Color& lhs, const Color& rhs) { return !(lhs == rhs); }
};

namespace colors {
inline constexpr Color kBlack{0, 0, 0};
inline constexpr Color kWhite{255, 255, 255};
inline constexpr Color kGray{127, 127, 127};
inline constexpr Color kLightGray{220, 220, 220};
inline constexpr Color kRed{214, 39, 40};
inline constexpr Color kBlue{31, 119, 180};
inline constexpr Color kGreen{44, 160, 44};
inline constexpr Color kOrange{255, 127, 14};
}  // namespace colors

/// Ten colours that stay distinguishable when several runs are overlaid (the Tableau 10 set
/// that matplotlib uses by default, so figures look familiar to readers).
const std::vector<Color>& defaultPalette();

/// Palette colour `index`, wrapping around after the last one.
Color paletteColor(std::size_t index);

}  // namespace agtrack
