#pragma once
// Saving and opening .trestle projects (core/project ProjectFile) for one AnnotationDocument, and
// the live journal: once a document has a project file, every applied, undone or redone edit is
// written to it as it happens (one SQLite transaction, fsynced), so a kill -9 loses nothing the
// user committed.
//
// Save As writes a complete new project beside the target and renames it into place only when
// it is complete; a failure (read-only folder, full disk) leaves the previous file as it was.

#include "AnnotationDocument.h"
#include "core/project/ProjectFile.h"

#include <QFuture>
#include <QObject>
#include <QString>
#include <memory>
#include <optional>

namespace trestle
{
class Progress;
}

namespace trestle::gui
{

/// Everything read from a project on a worker thread, ready to install on the GUI thread.
struct LoadedProject
{
  QString projectPath;
  QString cloudPath;
  std::shared_ptr<PointCloud> cloud;
  std::shared_ptr<Partition> partition;
  std::shared_ptr<SuperpointIndex> index;
  std::vector<std::uint8_t> baseLabels;
  std::vector<LabelEdit> edits;
  std::size_t applied = 0;
  std::optional<PredictionData> prediction;
  /// The view's clip region in ClipRegion's text form ("" when the project has none).
  std::string clipState;
  /// Set when the cloud was read from another file than the project names (relocation).
  std::optional<CloudReference> relocatedCloud;
};

class ProjectController : public QObject
{
  Q_OBJECT

public:
  static constexpr const char* kSuffix = "trestle";

  explicit ProjectController(AnnotationDocument* document, QObject* parent = nullptr);
  ~ProjectController() override;

  bool hasProject() const { return project_ != nullptr; }
  /// The live project file; empty when the document has none.
  QString projectPath() const;
  /// Partition or prediction changed since the project last stored them (edits never wait).
  bool isModified() const { return modified_; }

  /// Writes the document as a new project at `path` (replacing it atomically) and journals to it
  /// from then on. Throws Error / FileError with a message for the user; the previous file and
  /// the previous live project are untouched then.
  void saveAs(const QString& path);
  /// Stores what changed since the last save in the live project. Throws like saveAs.
  void save();
  /// Forgets the live project (a new cloud was opened).
  void close();

  /// What a project says about its cloud, read without loading anything big; throws FileError
  /// for a file that is not a project, is corrupted or comes from a newer Trestle.
  static CloudReference peekCloud(const QString& projectPath);
  /// Reads a project and its cloud (from `cloudOverride` when given); runs on a worker thread.
  static LoadedProject read(const QString& projectPath,
                            const QString& cloudOverride,
                            Progress* progress);
  /// Installs a read project into the document and makes it the live journal (GUI thread).
  void install(LoadedProject loaded);

  /// The view's clip region (ClipRegion's text form), kept with the project: written at once to
  /// the live project and with every Save As; install() takes the project's.
  void setClipState(const std::string& text);
  const std::string& clipState() const { return clipState_; }

  /// Milliseconds the latest journal write took, and the longest so far (-1 before any).
  double lastJournalMilliseconds() const { return lastJournalMs_; }
  double maxJournalMilliseconds() const { return maxJournalMs_; }

Q_SIGNALS:
  /// An edit is on disk (id, milliseconds the write took).
  void journaled(quint64 id, double milliseconds);
  /// A journal write failed; the edit stays in memory, the user must save elsewhere.
  void journalFailed(const QString& message);
  void projectChanged();
  void modifiedChanged(bool modified);

private:
  void onEdit(LabelHistory::Event event, const LabelEdit& edit);
  void writeDocumentBlobs(ProjectFile& project) const;
  void setModified(bool modified);

  void referenceLoadedCloud();

  AnnotationDocument* document_;
  std::unique_ptr<ProjectFile> project_;
  /// The loaded cloud's file reference (size, checksum), computed in the background as soon as
  /// the cloud is shown, so the first Save As does not read the whole file on the GUI thread.
  QFuture<CloudReference> cloudReference_;
  QString referencedSource_;
  bool modified_ = false;
  std::string clipState_;
  double lastJournalMs_ = -1;
  double maxJournalMs_ = -1;
};

} // namespace trestle::gui
