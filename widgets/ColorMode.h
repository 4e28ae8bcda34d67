#pragma once
// What the colour of a point in the cloud view shows.

#include <optional>
#include <string>

namespace trestle::widgets
{

enum class ColorMode
{
  Rgb,        ///< the red/green/blue columns (8 or 16 bit)
  Intensity,  ///< the intensity column on a grey ramp between robust percentiles
  Elevation,  ///< local z on a colour ramp between robust percentiles
  Class,      ///< the class column in the schema's colours; unlabelled grey
  Prediction, ///< the prediction column in the schema's colours
};

inline constexpr ColorMode kAllColorModes[] = { ColorMode::Rgb, ColorMode::Intensity,
  ColorMode::Elevation, ColorMode::Class, ColorMode::Prediction };

/// "rgb", "intensity", "elevation", "class", "prediction" (command line, settings).
std::string colorModeKey(ColorMode mode);
std::optional<ColorMode> parseColorMode(const std::string& key);

} // namespace trestle::widgets
