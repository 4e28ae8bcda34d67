#pragma once
// Hide / show / solo of classes in a CloudView, as actions for the View menu. Hidden classes are
// not drawn and never painted by the brush.
//
// Keys (function keys work on every keyboard layout; F5.. alone belong to the app's jobs; the
// same keys as the main window's View > Show classes menu):
//   Shift+F1 .. Shift+F4        show/hide the schema's 1st..4th class (bridge4: background ..
//                               parapet); Shift+F5 unlabelled points
//   Ctrl+Shift+F1 .. F5         solo that class (hide every other); again: show all
//   Shift+F12                   show all classes

#include <QList>
#include <QObject>
#include <cstdint>

class QAction;

namespace trestle
{
class ClassSchema;
}

namespace trestle::widgets
{

class CloudView;

class ClassVisibilityActions : public QObject
{
  Q_OBJECT

public:
  explicit ClassVisibilityActions(CloudView* view, QObject* parent = nullptr);

  /// Rebuilds the actions for the schema's classes (bridge4 by default); emits actionsChanged.
  void setSchema(const trestle::ClassSchema& schema);
  /// Toggles (checked = shown), then solos, then "show all".
  QList<QAction*> actions() const;

public Q_SLOTS:
  /// Shows `classId` alone; soloing the class already alone shows every class again.
  void solo(std::uint8_t classId);
  void showAll();
  /// Re-reads the view's hidden classes into the check marks.
  void refresh();

Q_SIGNALS:
  void actionsChanged();

private:
  CloudView* view_;
  QList<QAction*> toggles_;
  QList<QAction*> solos_;
  QAction* showAll_ = nullptr;
};

} // namespace trestle::widgets
