// Entry point of the GUI tests: one QApplication on the X display (xvfb-run in CI) for every test
// in the process, settings in a throw-away folder. Listing tests (ctest discovery) needs no
// display; without one every test skips and says why.

#include "widgets/CloudView.h"

#include <QApplication>
#include <QSettings>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  if (::testing::GTEST_FLAG(list_tests))
    return RUN_ALL_TESTS();

  std::unique_ptr<QApplication> app;
  QTemporaryDir settingsDir;
  if (std::getenv("DISPLAY"))
  {
    trestle::widgets::CloudView::installSurfaceFormat();
    app = std::make_unique<QApplication>(argc, argv);
    QCoreApplication::setOrganizationName("TrestleTests");
    QCoreApplication::setApplicationName("trestle-gui-tests");
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settingsDir.path());
  }
  return RUN_ALL_TESTS();
}
