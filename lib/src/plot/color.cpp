#include "agtrack/plot/color.hpp"

namespace agtrack {

const std::vector<Color>& defaultPalette() {
  static const std::vector<Color> kPalette = {
      {31, 119, 180}, {255, 127, 14},  {44, 160, 44},   {214, 39, 40},  {148, 103, 189},
      {140, 86, 75},  {227, 119, 194}, {127, 127, 127}, {188, 189, 34}, {23, 190, 207},
  };
  return kPalette;
}

Color paletteColor(std::size_t index) {
  const auto& palette = defaultPalette();
  return palette[index % palette.size()];
}

}  // namespace agtrack
