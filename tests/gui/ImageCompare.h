#pragma once
// Screenshot comparison for the GUI tests: an image matches its baseline in tests/data/gui/ when
// it has the same size and few pixels differ by more than a small amount (software GL and EDL
// give a little noise). On failure the actual image and a difference image are written under the
// build tree so a person can look; TRESTLE_UPDATE_BASELINES=1 writes new baselines instead.

#include <QImage>
#include <QString>

#include <gtest/gtest.h>

namespace trestle::testing
{

struct ImageDifference
{
  double fractionDiffering = 1.0; ///< pixels whose largest channel difference exceeds the limit
  int largestDifference = 255;
  bool sameSize = false;
};

ImageDifference compareImages(const QImage& actual, const QImage& expected, int channelLimit = 40);

/// Passes when `actual` matches tests/data/gui/<name>.png within `maxFraction` differing pixels.
::testing::AssertionResult matchesBaseline(const QImage& actual, const QString& name,
  double maxFraction = 0.015);

} // namespace trestle::testing
