#include "widgets/ColorModeText.h"

namespace trestle::widgets
{

QString ColorModeText::title(ColorMode mode)
{
  switch (mode)
  {
    case ColorMode::Rgb:
      return tr("&RGB");
    case ColorMode::Intensity:
      return tr("&Intensity");
    case ColorMode::Elevation:
      return tr("&Elevation");
    case ColorMode::Class:
      return tr("&Class");
    case ColorMode::Prediction:
      return tr("&Prediction");
    case ColorMode::Error:
      return tr("Prediction e&rrors");
    case ColorMode::Confidence:
      return tr("C&onfidence");
    case ColorMode::Superpoints:
      return tr("&Superpoints");
    case ColorMode::HeightAboveGround:
      return tr("&Height above ground");
    case ColorMode::Linearity:
      return tr("&Linearity");
    case ColorMode::Planarity:
      return tr("Pla&narity");
    case ColorMode::Scattering:
      return tr("Sc&attering");
    case ColorMode::Verticality:
      return tr("&Verticality");
  }
  return {};
}

QString ColorModeText::toolTip(ColorMode mode)
{
  switch (mode)
  {
    case ColorMode::Rgb:
      return tr("Colour points by their recorded RGB colour");
    case ColorMode::Intensity:
      return tr("Colour points by return intensity");
    case ColorMode::Elevation:
      return tr("Colour points by height (z)");
    case ColorMode::Class:
      return tr("Colour points by their current class label");
    case ColorMode::Prediction:
      return tr("Colour points by the model's predicted class");
    case ColorMode::Error:
      return tr("Red where the prediction differs from the current label, grey elsewhere");
    case ColorMode::Confidence:
      return tr("Colour points by prediction confidence, red (unsure) to green (sure)");
    case ColorMode::Superpoints:
      return tr("A distinct colour for every superpoint of the chosen level");
    case ColorMode::HeightAboveGround:
      return tr("Colour points by their height above the ground model of the partition");
    case ColorMode::Linearity:
      return tr("Colour points by the linearity feature");
    case ColorMode::Planarity:
      return tr("Colour points by the planarity feature");
    case ColorMode::Scattering:
      return tr("Colour points by the scattering feature");
    case ColorMode::Verticality:
      return tr("Colour points by the verticality feature");
  }
  return {};
}

} // namespace trestle::widgets
