// compare-screenshot ACTUAL.png NAME: passes (exit 0) when the picture matches the baseline
// tests/data/gui/NAME.png as the GUI tests compare theirs (ImageCompare.h); otherwise says how
// it differs and exits 1. TRESTLE_UPDATE_BASELINES=1 writes the baseline instead. Lets the
// ctest of `trestle --screenshot` check what the binary drew, not only that it wrote a file.
#include "ImageCompare.h"

#include <QImage>

#include <cstdio>

int main(int argc, char** argv)
{
  if (argc != 3)
  {
    std::fprintf(stderr, "usage: compare-screenshot ACTUAL.png NAME\n");
    return 2;
  }
  const QImage actual(QString::fromLocal8Bit(argv[1]));
  if (actual.isNull())
  {
    std::fprintf(stderr, "compare-screenshot: cannot read %s\n", argv[1]);
    return 1;
  }
  const ::testing::AssertionResult match =
    trestle::testing::matchesBaseline(actual, QString::fromLocal8Bit(argv[2]));
  std::printf("%s: %s%s\n", argv[1], match ? "matches its baseline" : "differs: ", match.message());
  return match ? 0 : 1;
}
