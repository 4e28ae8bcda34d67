#include "Screenshot.h"

#include "core/cloud/PointCloud.h"
#include "core/io/CloudIO.h"
#include "widgets/CloudView.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QWindow>

#include <cstdio>

namespace trestle::gui
{

int takeScreenshot(const ScreenshotRequest& request)
{
  std::shared_ptr<PointCloud> cloud;
  try
  {
    cloud = std::make_shared<PointCloud>(readCloud(request.input.toStdString()));
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "trestle: %s\n", e.what());
    return 1;
  }
  if (cloud->empty())
  {
    std::fprintf(stderr, "trestle: %s: the file holds no points\n", qPrintable(request.input));
    return 1;
  }

  widgets::CloudView view;
  view.setWindowTitle(QStringLiteral("Trestle screenshot"));
  view.resize(request.size);
  view.show();
  // The GL context exists only once the window is exposed.
  QElapsedTimer waited;
  waited.start();
  while (!(view.windowHandle() && view.windowHandle()->isExposed()) && waited.elapsed() < 10000)
    QApplication::processEvents(QEventLoop::AllEvents, 50);
  if (!view.windowHandle() || !view.windowHandle()->isExposed())
  {
    std::fprintf(stderr, "trestle: the window was never shown; is there a display?\n");
    return 3;
  }

  view.setPointSize(request.pointSize);
  if (request.eyeDome)
    view.setEyeDomeLighting(*request.eyeDome);
  view.setCloud(cloud);
  if (!request.colorMode.isEmpty())
  {
    auto mode = widgets::parseColorMode(request.colorMode.toStdString());
    if (!mode)
    {
      std::fprintf(stderr, "trestle: unknown colour mode '%s' (rgb, intensity, elevation, class, "
                           "prediction)\n", qPrintable(request.colorMode));
      return 2;
    }
    if (!view.isColorModeAvailable(*mode))
    {
      std::fprintf(stderr, "trestle: %s has no data for colour mode '%s'\n",
        qPrintable(request.input), qPrintable(request.colorMode));
      return 2;
    }
    view.setColorMode(*mode);
  }
  const QString v = request.view.toLower();
  if (v == "top")
    view.setStandardView(widgets::StandardView::Top);
  else if (v == "front")
    view.setStandardView(widgets::StandardView::Front);
  else if (v == "side")
    view.setStandardView(widgets::StandardView::Side);
  else if (v == "iso")
    view.setStandardView(widgets::StandardView::Iso);
  else
  {
    std::fprintf(stderr, "trestle: unknown view '%s' (top, front, side, iso)\n", qPrintable(v));
    return 2;
  }

  const QImage image = view.renderImage();
  if (image.isNull() || !image.save(request.output, "PNG"))
  {
    std::fprintf(stderr, "trestle: cannot write %s\n", qPrintable(request.output));
    return 1;
  }
  std::printf("%s: %zu points, %dx%d\n", qPrintable(request.output), cloud->size(), image.width(),
    image.height());
  return 0;
}

} // namespace trestle::gui
