#pragma once
// What the window shows while no cloud is open: open a file, the recent files (with the small
// picture of their view taken when they were last opened), and the demo bridge. It lies over
// the cloud view and hides as soon as a cloud is shown.

#include <QWidget>

class QListWidget;
class QPushButton;

namespace trestle::gui
{

class RecentFiles;

class StartScreen : public QWidget
{
  Q_OBJECT

public:
  StartScreen(RecentFiles* recent, QWidget* parent);

  /// The shipped demo bridge, or empty when this installation has none.
  static QString demoFile();

  QListWidget* recentList() const { return list_; }
  QPushButton* demoButton() const { return demo_; }
  QPushButton* openButton() const { return open_; }

public Q_SLOTS:
  void refresh();

Q_SIGNALS:
  void openRequested(const QString& file);
  void openDialogRequested();

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;
  void paintEvent(QPaintEvent* event) override;

private:
  RecentFiles* recent_;
  QListWidget* list_ = nullptr;
  QPushButton* open_ = nullptr;
  QPushButton* demo_ = nullptr;
};

} // namespace trestle::gui
