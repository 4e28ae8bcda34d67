// Edit > Preferences stores the language for the next start and the view defaults MainWindow
// reads, and sits after Redo in the Edit menu.

#include "PreferencesDialog.h"

#include "translations/TranslationCatalog.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using trestle::gui::PreferencesDialog;

namespace
{
QApplication& application()
{
  static int argc = 1;
  static char name[] = "preferences_tests";
  static char* argv[] = { name, nullptr };
  static QApplication* app = [] {
    qputenv("QT_QPA_PLATFORM", "offscreen"); // a plain dialog: no X display or GL needed
    QStandardPaths::setTestModeEnabled(true);
    auto* created = new QApplication(argc, argv);
    QCoreApplication::setOrganizationName("TrestlePreferencesTest");
    QCoreApplication::setApplicationName("preferences_tests");
    // ctest runs each test as its own process, two at a time: each process keeps its settings
    // in a folder of its own (as GuiTestMain does), or one test's clear() wipes another's values.
    static QTemporaryDir settingsDir;
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settingsDir.path());
    return created;
  }();
  return *app;
}

class PreferencesDialogTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    application();
    QSettings().clear();
  }
  void TearDown() override { QSettings().clear(); }
};
} // namespace

TEST_F(PreferencesDialogTest, StartsFromTheSystemLocaleAndStoredViewSettings)
{
  QSettings().setValue("view/pointBudget", 2'500'000ULL);
  QSettings().setValue("view/pointSize", 3.5);
  PreferencesDialog dialog;
  EXPECT_EQ(dialog.chosenLanguage(), "");
  EXPECT_DOUBLE_EQ(dialog.findChild<QDoubleSpinBox*>("pointBudgetSpin")->value(), 2.5);
  EXPECT_DOUBLE_EQ(dialog.findChild<QDoubleSpinBox*>("pointSizeSpin")->value(), 3.5);
}

TEST_F(PreferencesDialogTest, AcceptStoresKoreanAndTheViewDefaults)
{
  PreferencesDialog dialog;
  auto* language = dialog.findChild<QComboBox*>("languageCombo");
  ASSERT_NE(language, nullptr);
  const int korean = language->findData("ko");
  ASSERT_GE(korean, 0) << "the Korean catalogue is offered";
  EXPECT_EQ(language->itemText(korean), QString::fromUtf8("한국어")) << "named in Korean";
  language->setCurrentIndex(korean);
  dialog.findChild<QDoubleSpinBox*>("pointBudgetSpin")->setValue(4.0);
  dialog.findChild<QDoubleSpinBox*>("pointSizeSpin")->setValue(1.5);
  QSignalSpy changed(&dialog, &PreferencesDialog::languageChanged);
  dialog.accept();

  QSettings settings;
  EXPECT_EQ(settings.value(trestle::TranslationCatalog::kLanguageKey).toString(), "ko");
  EXPECT_EQ(settings.value("view/pointBudget").toULongLong(), 4'000'000ULL);
  EXPECT_DOUBLE_EQ(settings.value("view/pointSize").toDouble(), 1.5);
  ASSERT_EQ(changed.count(), 1);
  EXPECT_EQ(changed.front().front().toString(), "ko");
  EXPECT_EQ(trestle::TranslationCatalog::preferredLanguage(), "ko") << "used at the next start";
  for (QWidget* top : QApplication::topLevelWidgets())
    if (top->objectName() == "languageRestartNotice")
      top->close();
}

TEST_F(PreferencesDialogTest, KeepingTheLanguageSaysNothingAboutRestarting)
{
  QSettings().setValue(trestle::TranslationCatalog::kLanguageKey, "en");
  PreferencesDialog dialog;
  EXPECT_EQ(dialog.chosenLanguage(), "en");
  QSignalSpy changed(&dialog, &PreferencesDialog::languageChanged);
  dialog.accept();
  EXPECT_EQ(changed.count(), 0);
}

TEST_F(PreferencesDialogTest, CancelStoresNothing)
{
  PreferencesDialog dialog;
  dialog.findChild<QDoubleSpinBox*>("pointSizeSpin")->setValue(7.0);
  dialog.reject();
  EXPECT_FALSE(QSettings().contains("view/pointSize"));
}

TEST_F(PreferencesDialogTest, MenuEntryFollowsRedoInTheEditMenu)
{
  QMainWindow window;
  QMenu* file = window.menuBar()->addMenu("&File");
  file->addAction("&Quit")->setObjectName("actionQuit");
  QMenu* edit = window.menuBar()->addMenu("&Edit");
  edit->addAction("&Undo")->setObjectName("actionUndo");
  edit->addAction("&Redo")->setObjectName("actionRedo");
  edit->addAction("Select &all")->setObjectName("actionSelectAll");

  QAction* preferences = PreferencesDialog::addToMenu(window);
  ASSERT_NE(preferences, nullptr);
  const QList<QAction*> actions = edit->actions();
  const int redo = actions.indexOf(window.findChild<QAction*>("actionRedo"));
  const int at = actions.indexOf(preferences);
  ASSERT_GE(at, 0) << "in the Edit menu";
  EXPECT_GT(at, redo);
  EXPECT_LT(at, actions.indexOf(window.findChild<QAction*>("actionSelectAll")));
  EXPECT_EQ(file->actions().size(), 1) << "File menu untouched";
}

TEST_F(PreferencesDialogTest, MenuEntryGoesToTheFirstMenuWithoutRedo)
{
  QMainWindow window;
  QMenu* file = window.menuBar()->addMenu("&File");
  file->addAction("&Quit");
  QAction* preferences = PreferencesDialog::addToMenu(window);
  EXPECT_TRUE(file->actions().contains(preferences));
}
