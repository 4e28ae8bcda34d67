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
  Error,      ///< red where a labelled point's prediction differs from its label, grey elsewhere
  Confidence, ///< the `confidence` column (prediction confidence, 0..1), red (low) to green
  Superpoints, ///< distinct colours per superpoint of CloudView::superpointLevel()
  HeightAboveGround, ///< the partition's elevation feature (height above the ground model)
  Linearity,   ///< per-voxel PCA features of the partition (or point columns of that name)
  Planarity,
  Scattering,
  Verticality,
};

inline constexpr ColorMode kAllColorModes[] = { ColorMode::Rgb, ColorMode::Intensity,
  ColorMode::Elevation, ColorMode::Class, ColorMode::Prediction, ColorMode::Error,
  ColorMode::Confidence, ColorMode::Superpoints, ColorMode::HeightAboveGround,
  ColorMode::Linearity, ColorMode::Planarity, ColorMode::Scattering, ColorMode::Verticality };

/// "rgb", "intensity", "elevation", "class", "prediction", "error", "confidence", "superpoints",
/// "height", "linearity", "planarity", "scattering", "verticality" (command line, settings).
std::string colorModeKey(ColorMode mode);
std::optional<ColorMode> parseColorMode(const std::string& key);

} // namespace trestle::widgets
