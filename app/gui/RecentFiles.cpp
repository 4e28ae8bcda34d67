#include "RecentFiles.h"

#include <QAction>
#include <QDir>
#include <QFileInfo>
#include <QMenu>
#include <QCryptographicHash>
#include <QSettings>

namespace trestle::gui
{
namespace
{
const char* const kKey = "recentFiles";
}

RecentFiles::RecentFiles(QMenu* menu, QObject* parent)
  : QObject(parent)
  , menu_(menu)
{
  rebuildMenu();
}

QStringList RecentFiles::files() const
{
  QStringList kept;
  for (const QString& file : QSettings().value(kKey).toStringList())
    if (QFileInfo::exists(file))
      kept << file;
  return kept;
}

void RecentFiles::add(const QString& file)
{
  const QString absolute = QFileInfo(file).absoluteFilePath();
  QStringList list = files();
  list.removeAll(absolute);
  list.prepend(absolute);
  while (list.size() > kMaximum)
    list.removeLast();
  QSettings().setValue(kKey, list);
  rebuildMenu();
  Q_EMIT changed();
}

void RecentFiles::clear()
{
  QSettings().remove(kKey);
  rebuildMenu();
  Q_EMIT changed();
}

QString RecentFiles::thumbnailPath(const QString& file)
{
  // Beside the settings, named by a hash of the absolute path.
  const QString folder = QFileInfo(QSettings().fileName()).absolutePath() + "/thumbnails";
  const QByteArray key =
    QCryptographicHash::hash(QFileInfo(file).absoluteFilePath().toUtf8(), QCryptographicHash::Sha1)
      .toHex();
  return folder + "/" + QString::fromLatin1(key) + ".png";
}

void RecentFiles::rebuildMenu()
{
  menu_->clear();
  const QStringList list = files();
  int number = 1;
  for (const QString& file : list)
  {
    // &1 .. &9 give keyboard accelerators inside the menu.
    const QString text = number < 10
      ? tr("&%1 %2").arg(number).arg(QDir::toNativeSeparators(file))
      : QDir::toNativeSeparators(file);
    QAction* action = menu_->addAction(text);
    connect(action, &QAction::triggered, this, [this, file] { Q_EMIT openRequested(file); });
    ++number;
  }
  if (list.isEmpty())
    menu_->addAction(tr("(none)"))->setEnabled(false);
  else
  {
    menu_->addSeparator();
    connect(menu_->addAction(tr("Clear list")), &QAction::triggered, this, &RecentFiles::clear);
  }
}

} // namespace trestle::gui
