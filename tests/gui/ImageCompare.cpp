#include "ImageCompare.h"

#include <QDir>
#include <QFileInfo>

#include <algorithm>
#include <cstdlib>

namespace trestle::testing
{

ImageDifference compareImages(const QImage& actualIn, const QImage& expectedIn, int channelLimit)
{
  ImageDifference result;
  if (actualIn.size() != expectedIn.size() || actualIn.isNull())
    return result;
  const QImage actual = actualIn.convertToFormat(QImage::Format_RGB32);
  const QImage expected = expectedIn.convertToFormat(QImage::Format_RGB32);
  result.sameSize = true;
  result.largestDifference = 0;
  std::size_t differing = 0;
  for (int y = 0; y < actual.height(); ++y)
  {
    const auto* a = reinterpret_cast<const QRgb*>(actual.constScanLine(y));
    const auto* e = reinterpret_cast<const QRgb*>(expected.constScanLine(y));
    for (int x = 0; x < actual.width(); ++x)
    {
      const int d = std::max({ std::abs(qRed(a[x]) - qRed(e[x])),
        std::abs(qGreen(a[x]) - qGreen(e[x])), std::abs(qBlue(a[x]) - qBlue(e[x])) });
      result.largestDifference = std::max(result.largestDifference, d);
      differing += d > channelLimit;
    }
  }
  result.fractionDiffering =
    static_cast<double>(differing) / (static_cast<double>(actual.width()) * actual.height());
  return result;
}

::testing::AssertionResult matchesBaseline(const QImage& actual, const QString& name,
  double maxFraction)
{
  const QString baselinePath = QStringLiteral(TRESTLE_SOURCE_DIR "/tests/data/gui/") + name + ".png";
  const QString outDir = QStringLiteral(TRESTLE_BINARY_DIR "/tests/gui/images");
  QDir().mkpath(outDir);
  const QString actualPath = outDir + "/" + name + "-actual.png";
  if (actual.isNull())
    return ::testing::AssertionFailure() << "no image was rendered for " << name.toStdString();
  if (std::getenv("TRESTLE_UPDATE_BASELINES"))
  {
    actual.save(baselinePath);
    return ::testing::AssertionSuccess() << "wrote baseline " << baselinePath.toStdString();
  }
  const QImage baseline(baselinePath);
  if (baseline.isNull())
  {
    actual.save(actualPath);
    return ::testing::AssertionFailure()
      << "no baseline " << baselinePath.toStdString() << "; the rendered image is "
      << actualPath.toStdString() << " (look at it, then copy it there or rerun with "
      << "TRESTLE_UPDATE_BASELINES=1)";
  }
  const ImageDifference diff = compareImages(actual, baseline);
  if (diff.sameSize && diff.fractionDiffering <= maxFraction)
    return ::testing::AssertionSuccess();

  actual.save(actualPath);
  QImage diffImage(actual.size(), QImage::Format_RGB32);
  if (diff.sameSize)
  {
    for (int y = 0; y < actual.height(); ++y)
      for (int x = 0; x < actual.width(); ++x)
      {
        const QRgb a = actual.pixel(x, y);
        const QRgb e = baseline.pixel(x, y);
        diffImage.setPixel(x, y, qRgb(std::abs(qRed(a) - qRed(e)), std::abs(qGreen(a) - qGreen(e)),
          std::abs(qBlue(a) - qBlue(e))));
      }
    diffImage.save(outDir + "/" + name + "-diff.png");
  }
  auto failure = ::testing::AssertionFailure();
  if (!diff.sameSize)
    failure << "size " << actual.width() << "x" << actual.height() << " differs from the baseline's "
            << baseline.width() << "x" << baseline.height();
  else
    failure << 100.0 * diff.fractionDiffering << " % of pixels differ (limit "
            << 100.0 * maxFraction << " %), largest channel difference " << diff.largestDifference;
  return failure << "; actual image: " << actualPath.toStdString()
                 << ", baseline: " << baselinePath.toStdString();
}

} // namespace trestle::testing
