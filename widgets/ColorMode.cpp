#include "widgets/ColorMode.h"

namespace trestle::widgets
{

std::string colorModeKey(ColorMode mode)
{
  switch (mode)
  {
    case ColorMode::Rgb:
      return "rgb";
    case ColorMode::Intensity:
      return "intensity";
    case ColorMode::Elevation:
      return "elevation";
    case ColorMode::Class:
      return "class";
    case ColorMode::Prediction:
      return "prediction";
    case ColorMode::Error:
      return "error";
    case ColorMode::Confidence:
      return "confidence";
    case ColorMode::Superpoints:
      return "superpoints";
    case ColorMode::HeightAboveGround:
      return "height";
    case ColorMode::Linearity:
      return "linearity";
    case ColorMode::Planarity:
      return "planarity";
    case ColorMode::Scattering:
      return "scattering";
    case ColorMode::Verticality:
      return "verticality";
  }
  return "elevation";
}

std::optional<ColorMode> parseColorMode(const std::string& key)
{
  for (ColorMode mode : kAllColorModes)
    if (colorModeKey(mode) == key)
      return mode;
  return std::nullopt;
}

} // namespace trestle::widgets
