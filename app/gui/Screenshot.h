#pragma once
// `trestle --screenshot OUT.png FILE`: loads a cloud, draws it whole in a window of a given size
// and writes the frame as PNG (for tests and documentation).

#include <QSize>
#include <QString>

#include <optional>

namespace trestle::gui
{

struct ScreenshotRequest
{
  QString input;
  QString output;
  QSize size{ 1280, 800 };
  QString colorMode;    ///< empty: the cloud's default
  QString view = "iso"; ///< top, front, side, iso
  std::optional<bool> eyeDome;
  double pointSize = 2.0;
};

/// Returns the process exit code: 0 when the PNG was written; prints the reason otherwise.
int takeScreenshot(const ScreenshotRequest& request);

} // namespace trestle::gui
