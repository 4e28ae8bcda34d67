#pragma once
// Translated menu titles and tooltips of the colour modes (ColorMode.h stays plain C++ for the
// command line and settings keys).

#include "widgets/ColorMode.h"

#include <QCoreApplication>
#include <QString>

namespace trestle::widgets
{

class ColorModeText
{
  Q_DECLARE_TR_FUNCTIONS(ColorModeText)

public:
  /// Menu title with a mnemonic ("&Class").
  static QString title(ColorMode mode);
  static QString toolTip(ColorMode mode);
};

} // namespace trestle::widgets
