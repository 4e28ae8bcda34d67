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

Q_SIGNALS:
  void openRequested(const QString& file);

private:
  void rebuildMenu();
  QMenu* menu_;
};

} // namespace trestle::gui
