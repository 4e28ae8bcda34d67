#pragma once
// Trestle's main window: the cloud view, File and View menus, loading with progress and
// Cancel, recent files, drag and drop, and the status bar. Assembly only; the work happens in
// widgets/ (CloudView, CloudLoader) and core/.

#include "widgets/CloudLoader.h"

#include <QMainWindow>

#include <memory>

class QAction;
class QActionGroup;
class QLabel;
class QProgressDialog;

namespace trestle::widgets
{
class CloudView;
enum class ColorMode;
} // namespace trestle::widgets

namespace trestle::gui
{

class RecentFiles;

class MainWindow : public QMainWindow
{
  Q_OBJECT

public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  widgets::CloudView* cloudView() const { return view_; }
  widgets::CloudLoader* loader() const { return loader_; }
  RecentFiles* recentFiles() const { return recent_; }
  /// The file (or source name) of the cloud shown; empty when none is.
  const QString& currentSource() const { return source_; }

public Q_SLOTS:
  /// Loads a file in the background; the cloud replaces the shown one only when it is complete.
  void openFile(const QString& file);
  /// Same path as openFile for a cloud built by `job` (in-memory clouds, tests).
  void openJob(const QString& source, widgets::CloudLoader::Job job);
  void showOpenDialog();
  void showKeyboardShortcuts();

Q_SIGNALS:
  /// A load ended: with the cloud shown, an error dialog, or a cancel.
  void loadFinished();

protected:
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;
  void closeEvent(QCloseEvent* event) override;

private:
  void createFileMenu();
  void createViewMenu();
  void createHelpMenu();
  QAction* addViewAction(QMenu* menu, const QString& text, const QKeySequence& key,
    const QString& tip);
  void beginLoad(const QString& source);
  void onProgress(int permille, const QString& stage);
  void onLoaded(const QString& source, std::shared_ptr<trestle::PointCloud> cloud);
  void onFailed(const QString& source, const QString& message);
  void onCancelled(const QString& source);
  void endLoad();
  void updateColorActions();
  void updateStatus();
  void choosePointBudget();

  widgets::CloudView* view_ = nullptr;
  widgets::CloudLoader* loader_ = nullptr;
  RecentFiles* recent_ = nullptr;
  QProgressDialog* progress_ = nullptr;
  QActionGroup* colorGroup_ = nullptr;
  QAction* eyeDomeAction_ = nullptr;
  QLabel* fileLabel_ = nullptr;
  QLabel* countLabel_ = nullptr;
  QLabel* modeLabel_ = nullptr;
  QString source_;
  qint64 loadStartedMs_ = 0;
};

} // namespace trestle::gui
