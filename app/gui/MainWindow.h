#pragma once
// Trestle's main window: assembly only. The cloud view and the brush (widgets/), the annotation
// document, jobs, project and review logic (AnnotationDocument, JobRunner, ProjectController,
// ReviewPanel, ExportActions in app/gui), and the menus, shortcuts, status bar and settings that
// tie them together.

#include "ExportActions.h"
#include "JobRunner.h"
#include "core/project/ProjectFile.h"
#include "widgets/CloudLoader.h"

#include <QMainWindow>
#include <memory>
#include <optional>

class QAction;
class QActionGroup;
class QLabel;
class QProgressDialog;

namespace trestle
{
struct Partition;
class SuperpointIndex;
} // namespace trestle

namespace trestle::widgets
{
class BrushBar;
class BrushTool;
class ClassPalette;
class ClassVisibilityActions;
class ClipActions;
class CloudView;
enum class ColorMode;
} // namespace trestle::widgets

namespace trestle::gui
{

class AnnotationDocument;
class JobProgressWidget;
class JobRunner;
class ProjectController;
class RecentFiles;
class ReviewPanel;
class StartScreen;

class MainWindow : public QMainWindow
{
  Q_OBJECT

public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  widgets::CloudView* cloudView() const { return view_; }
  widgets::CloudLoader* loader() const { return loader_; }
  RecentFiles* recentFiles() const { return recent_; }
  AnnotationDocument* document() const { return document_; }
  JobRunner* jobs() const { return jobs_; }
  ProjectController* projectController() const { return project_; }
  ReviewPanel* reviewPanel() const { return review_; }
  widgets::BrushTool* brushTool() const { return brush_; }
  JobProgressWidget* jobProgress() const { return jobProgress_; }
  StartScreen* startScreen() const { return start_; }
  widgets::ClassPalette* classPalette() const { return palette_; }
  widgets::BrushBar* brushBar() const { return brushBar_; }
  widgets::ClipActions* clipActions() const { return clip_; }
  /// The file (or source name) of the cloud shown; empty when none is.
  const QString& currentSource() const { return source_; }
  /// An action of the menus by object name ("actionPartition", "actionSaveProject" ...).
  QAction* action(const QString& objectName) const;

public Q_SLOTS:
  /// Loads a cloud in the background (a .trestle file opens as a project).
  void openFile(const QString& file);
  /// Same path as openFile for a cloud built by `job` (in-memory clouds, tests).
  void openJob(const QString& source, widgets::CloudLoader::Job job);
  void showOpenDialog();
  void showKeyboardShortcuts();

  /// Opens a project; when its cloud is missing or changed on disk, asks (relocate, open anyway,
  /// cancel) unless `cloudOverride` names the cloud to use. Runs in the background.
  void openProject(const QString& file, const QString& cloudOverride = QString());
  void showOpenProjectDialog();
  /// Saves to the live project, or asks for a file when there is none. False when not saved.
  bool saveProject();
  bool saveProjectAs(const QString& file);
  bool showSaveProjectAsDialog();

  bool runPartition();
  bool runPredict();
  bool runTrain();
  /// Starts an export to `file` in the background; false when it cannot start.
  bool exportTo(ExportKind kind, const QString& file);
  /// Flies to the least confident unreviewed superpoint (N), or forward again along the walk.
  void nextUncertain();
  /// One step back along the walk of uncertain superpoints (Shift+N).
  void previousUncertain();

Q_SIGNALS:
  /// A load ended: with the cloud shown, an error dialog, or a cancel.
  void loadFinished();
  /// A project was read and is shown (its journal is live).
  void projectOpened();
  /// A job (partition, predict, train, export, project open) ended, well or not.
  void jobFinished(const QString& title, bool succeeded);

protected:
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;
  void closeEvent(QCloseEvent* event) override;

private:
  void createFileMenu();
  void createEditMenu();
  void createViewMenu();
  void createClassVisibilityMenu(QMenu* menu);
  void createAnnotateMenu();
  void createJobsMenu();
  void createReviewMenu();
  void createHelpMenu();
  void onProjectCloudChecked(const QString& file,
                             const CloudReference& reference,
                             CloudStatus status);
  void loadProject(const QString& file, const QString& cloudOverride);
  void createBrush();
  /// The class palette and brush toolbars, the clip and overlay actions (MainWindowTools.cpp).
  void createToolBars();
  void createClipMenu(QMenu* menu);
  void createOverlayActions(QMenu* menu);
  void connectTools();
  void applyProjectClip(const std::string& text);
  /// Keeps a small picture of the view for the start screen's recent files.
  void saveThumbnail();
  void retargetBrush();
  void updateBrushStatus();
  QAction* addAction(QMenu* menu,
                     const QString& name,
                     const QString& text,
                     const QKeySequence& key,
                     const QString& tip);
  void beginLoad(const QString& source);
  void onProgress(int permille, const QString& stage);
  void onLoaded(const QString& source, std::shared_ptr<trestle::PointCloud> cloud);
  void onFailed(const QString& source, const QString& message);
  void onCancelled(const QString& source);
  void endLoad();
  void showDocumentCloud();
  bool startJob(const QString& title, const std::function<JobRunner::Work()>& make);
  void onJobStarted(const QString& title);
  void onJobEnded();
  void showError(const QString& objectName,
                 const QString& title,
                 const QString& text,
                 const QString& details);
  void askExport(ExportKind kind);
  void updateColorActions();
  void updateActions();
  void updateStatus();
  void updateTitle();
  void choosePointBudget();
  QString lastFolder() const;
  void rememberFolder(const QString& file);

  widgets::CloudView* view_ = nullptr;
  widgets::CloudLoader* loader_ = nullptr;
  AnnotationDocument* document_ = nullptr;
  JobRunner* jobs_ = nullptr;
  ProjectController* project_ = nullptr;
  ReviewPanel* review_ = nullptr;
  widgets::BrushTool* brush_ = nullptr;
  widgets::ClassVisibilityActions* visibility_ = nullptr;
  widgets::ClassPalette* palette_ = nullptr;
  widgets::BrushBar* brushBar_ = nullptr;
  widgets::ClipActions* clip_ = nullptr;
  StartScreen* start_ = nullptr;
  RecentFiles* recent_ = nullptr;
  QProgressDialog* progress_ = nullptr;
  JobProgressWidget* jobProgress_ = nullptr;
  QActionGroup* colorGroup_ = nullptr;
  QAction* eyeDomeAction_ = nullptr;
  QAction* undoAction_ = nullptr;
  QAction* redoAction_ = nullptr;
  QLabel* fileLabel_ = nullptr;
  QLabel* countLabel_ = nullptr;
  QLabel* brushLabel_ = nullptr;
  QLabel* hoverLabel_ = nullptr;
  QLabel* modeLabel_ = nullptr;
  /// What the view was given (it holds raw pointers): kept alive until it gets the next.
  std::shared_ptr<const Partition> shownPartition_;
  std::shared_ptr<const SuperpointIndex> shownIndex_;
  QString source_;
  qint64 loadStartedMs_ = 0;
  bool jobSucceeded_ = false;
};

} // namespace trestle::gui
