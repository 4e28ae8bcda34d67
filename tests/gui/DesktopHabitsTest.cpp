// Desktop habits of the main window: every menu action explains itself (tooltip, status tip) and
// has a key, the keys are unique, the help overlay opens with F1 and ?, and what the user set
// (window, docks, brush radius, point size) is there again in the next session.

#include "ImageCompare.h"
#include "ReviewPanel.h"
#include "WindowFixture.h"
#include "translations/TranslationCatalog.h"
#include "widgets/BrushTool.h"

#include <QAction>
#include <QDialog>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QStatusBar>
#include <QTableWidget>
#include <QTranslator>
#include <map>

namespace trestle
{
namespace
{
using testing::WindowFixture;

QString plain(QString text)
{
  return text.remove('&');
}

class DesktopHabitsTest : public WindowFixture
{
protected:
  std::vector<std::pair<QString, QAction*>> menuActions() const
  {
    std::vector<std::pair<QString, QAction*>> all;
    std::function<void(QMenu*, const QString&)> walk = [&](QMenu* menu, const QString& path)
    {
      for (QAction* a : menu->actions())
      {
        if (a->isSeparator())
          continue;
        if (a->menu())
        {
          if (a->menu()->objectName() != "recentFilesMenu" && plain(a->text()) != "Open Recent")
            walk(a->menu(), path + plain(a->text()) + " > ");
        }
        else
          all.emplace_back(path + plain(a->text()), a);
      }
    };
    for (QAction* top : window_->menuBar()->actions())
      if (top->menu())
        walk(top->menu(), plain(top->text()) + " > ");
    return all;
  }
};

TEST_F(DesktopHabitsTest, EveryMenuActionHasATooltipAndAUniqueKey)
{
  // Colour modes past the tenth and About are the only actions without a key.
  const QStringList keyless{ "View > Colour by > Planarity",
                             "View > Colour by > Scattering",
                             "View > Colour by > Verticality",
                             "Help > About Trestle" };
  std::map<QString, QString> owner;
  const auto actions = menuActions();
  ASSERT_GT(actions.size(), 50u) << "file, edit, view, annotate, jobs, review, help";
  for (const auto& [path, action] : actions)
  {
    EXPECT_FALSE(action->toolTip().isEmpty()) << path.toStdString();
    EXPECT_NE(plain(action->toolTip()), plain(action->text()))
      << path.toStdString() << " has only Qt's default tooltip (its text)";
    if (!keyless.contains(path))
    {
      EXPECT_FALSE(action->shortcut().isEmpty()) << path.toStdString() << " has no key";
    }
    for (const QKeySequence& key : action->shortcuts())
    {
      const QString text = key.toString();
      EXPECT_FALSE(owner.count(text)) << text.toStdString() << " is both "
                                      << owner[text].toStdString() << " and " << path.toStdString();
      owner[text] = path;
    }
  }
}

TEST_F(DesktopHabitsTest, QuestionMarkAndF1OpenTheKeyOverlay)
{
  const std::function<void()> presses[] = {
    [&] { QTest::keyClick(window_.get(), Qt::Key_F1); },
    [&] { QTest::keyClick(window_.get(), '?'); }, // the key and the text a keyboard sends
  };
  int which = 0;
  for (const auto& press : presses)
  {
    QApplication::setActiveWindow(window_.get());
    press();
    QDialog* overlay = nullptr;
    ASSERT_TRUE(QTest::qWaitFor(
      [&]
      {
        overlay = window_->findChild<QDialog*>(QStringLiteral("keyboardShortcutsDialog"));
        return overlay && overlay->isVisible();
      },
      2000))
      << (which == 0 ? "F1" : "?");
    overlay->close();
    EXPECT_TRUE(QTest::qWaitFor(
      [&] { return !window_->findChild<QDialog*>("keyboardShortcutsDialog"); }, 2000))
      << "the overlay closes";
    ++which;
  }
}

TEST_F(DesktopHabitsTest, SettingsComeBackInTheNextSession)
{
  ASSERT_TRUE(openAndWait(writeSyntheticPly("bridge.ply", 5'000)));
  window_->brushTool()->setRadius(55);
  const double size = window_->cloudView()->pointSize();
  QTest::keyClick(window_.get(), Qt::Key_Plus);
  EXPECT_EQ(window_->cloudView()->pointSize(), size + 1);
  window_->reviewPanel()->hide();
  window_->resize(900, 700);
  const QSize windowSize = window_->size();
  window_->close();
  window_ = std::make_unique<gui::MainWindow>();
  window_->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
  EXPECT_DOUBLE_EQ(window_->brushTool()->status().radius, 55);
  EXPECT_EQ(window_->cloudView()->pointSize(), size + 1);
  EXPECT_FALSE(window_->reviewPanel()->isVisible()) << "dock state restored";
  EXPECT_EQ(window_->size(), windowSize);
  EXPECT_EQ(QSettings().value("openDirectory").toString().isEmpty(), true)
    << "the folder is only remembered from the file dialogs";
}

TEST_F(DesktopHabitsTest, ClassesHideAndSoloFromTheKeyboard)
{
  ASSERT_TRUE(openAndWait(writeSyntheticPly("bridge.ply", 5'000)));
  const QImage all = window_->cloudView()->renderImage();
  QTest::keyClick(window_.get(), Qt::Key_F1, Qt::ShiftModifier); // hide background
  EXPECT_TRUE(window_->cloudView()->hiddenClasses().test(0));
  EXPECT_FALSE(window_->cloudView()->hiddenClasses().test(2));
  EXPECT_GT(testing::compareImages(window_->cloudView()->renderImage(), all).fractionDiffering,
            0.002)
    << "the ground (2000 of the 5000 points) disappears";
  QTest::keyClick(window_.get(), Qt::Key_F4, Qt::ControlModifier | Qt::ShiftModifier); // parapet
  const auto hidden = window_->cloudView()->hiddenClasses();
  EXPECT_TRUE(hidden.test(0) && hidden.test(1) && hidden.test(2) && !hidden.test(3));
  QTest::keyClick(window_.get(), Qt::Key_F12, Qt::ShiftModifier);
  EXPECT_TRUE(window_->cloudView()->hiddenClasses().none());
}

TEST_F(DesktopHabitsTest, StatusBarShowsPointsBrushClassAndLevel)
{
  ASSERT_TRUE(openAndWait(writeSyntheticPly("bridge.ply", 5'000)));
  QTest::keyClick(window_.get(), Qt::Key_3);
  QTest::keyClick(window_.get(), Qt::Key_0, Qt::AltModifier);
  QStringList texts;
  for (QLabel* label : window_->statusBar()->findChildren<QLabel*>())
    texts << label->text();
  const QString all = texts.join(" | ");
  EXPECT_TRUE(all.contains(QLocale().toString(5000) + " points")) << all.toStdString();
  EXPECT_TRUE(all.contains("superstructure")) << all.toStdString();
  EXPECT_TRUE(all.contains("raw points")) << all.toStdString();
}

/// The window built after the Korean catalogue is installed, as `trestle --lang ko` does.
class KoreanWindowTest : public WindowFixture
{
protected:
  void SetUp() override
  {
    if (!qApp)
      GTEST_SKIP() << "no X display (run the GUI tests under xvfb-run)";
    ASSERT_EQ(TranslationCatalog::install(*qApp, "ko"), "ko") << "trestle_ko.qm in the build tree";
    WindowFixture::SetUp();
  }
  void TearDown() override
  {
    WindowFixture::TearDown();
    if (qApp)
      for (QTranslator* t : qApp->findChildren<QTranslator*>())
      {
        QCoreApplication::removeTranslator(t);
        delete t;
      }
  }
};

TEST_F(KoreanWindowTest, ClassNamesAreKoreanAndLabelsCarryNoStrayAccelerators)
{
  ASSERT_TRUE(openAndWait(writeSyntheticPly("bridge.ply", 20'000)));
  const QString substructure = QString::fromUtf8("하부구조");
  QStringList brush;
  for (QAction* a : window_->brushTool()->actions())
    brush << a->text();
  EXPECT_TRUE(brush.join('|').contains(substructure)) << brush.join('|').toStdString();

  QStringList status;
  for (QLabel* label : window_->statusBar()->findChildren<QLabel*>())
    status << label->text();
  const QString bar = status.join('|');
  EXPECT_TRUE(bar.contains(QString::fromUtf8("배경"))) << "brush class in the status bar: "
                                                       << bar.toStdString();
  // Korean menu titles end in "(&C)"; a label made from one must not keep "클래스(C)". A key
  // shown after a space ("(B)", "(N)") is meant.
  const QRegularExpression strayAccelerator(QStringLiteral("\\S\\([A-Za-z]\\)"));
  EXPECT_FALSE(bar.contains(strayAccelerator)) << bar.toStdString();
  auto* next = window_->findChild<QPushButton*>("nextUncertainButton");
  ASSERT_NE(next, nullptr);
  EXPECT_FALSE(next->text().contains(strayAccelerator)) << next->text().toStdString();

  QStringList matrixRows;
  if (auto* matrix = window_->findChild<QTableWidget*>())
    for (int r = 0; r < matrix->rowCount(); ++r)
      if (QTableWidgetItem* item = matrix->verticalHeaderItem(r))
        matrixRows << item->text();
  EXPECT_TRUE(matrixRows.join('|').contains(substructure)) << matrixRows.join('|').toStdString();
}

} // namespace
} // namespace trestle
