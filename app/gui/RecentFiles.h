#pragma once
// The File > Open Recent list, kept in QSettings (most recent first, missing files dropped).

#include <QObject>
#include <QStringList>

class QMenu;

namespace trestle::gui
{

class RecentFiles : public QObject
{
  Q_OBJECT

public:
  static constexpr int kMaximum = 10;

  /// Fills `menu` now and whenever the list changes.
  RecentFiles(QMenu* menu, QObject* parent = nullptr);

  QStringList files() const;
  void add(const QString& file);
  void clear();

  /// Where the small picture of a recent file's view is kept (it may not exist).
  static QString thumbnailPath(const QString& file);

Q_SIGNALS:
  void openRequested(const QString& file);
  /// The list changed (add, clear).
  void changed();

private:
  void rebuildMenu();
  QMenu* menu_;
};

} // namespace trestle::gui
