#pragma once
// The superpoint brush of one CloudView: turns mouse strokes on the view into LabelHistory edits
// that paint a class onto whole superpoints of a chosen level (or raw points), shows them at once,
// and undoes/redoes them. One BrushTool per CloudView; it installs an event filter on the view's
// render widget and draws its cursor (the brush circle, the lasso outline, the hovered
// superpoint) in a transparent overlay, so moving the cursor never redraws the cloud.
//
// The app owns the cloud, partition, SuperpointIndex and LabelHistory; it hands them over with
// setTarget and keeps them alive until setTarget(nullptr, nullptr) or the tool's destruction, and
// calls setTarget again whenever the view shows another cloud or the partition is replaced
// (strokes on a cloud the target was not set for are refused).
// The cloud shown by the view must have a class column (PointCloud::ensureLabels) and the
// history must edit exactly that column.
//
// Points the view does not draw are never painted, see-through or not: hidden classes
// (CloudView::setHiddenClasses), points outside the clip region (CloudView::setClipRegion) and
// points outside the confusion-matrix cell shown (CloudView::setCellFilter).
//
// Interaction (brush on): left-drag paints (circle mode) or draws an outline that is filled on
// release (lasso mode); Escape during a stroke drops it; Ctrl+wheel changes the radius. Other
// buttons, plain wheel and everything while the brush is off go to the camera as before.
//
// Keys of actions() (window-wide shortcuts once the app adds them to its window or menus):
//   B                  brush on/off
//   1 2 3 4            paint the schema's 1st..4th class (bridge4: background, substructure,
//                      superstructure, parapet); 0 paints "unlabelled" (erases)
//   Alt+0 .. Alt+3     level: raw points, superpoint level 1, 2, 3
//   [  ]               radius smaller / larger (Ctrl+wheel too)
//   T                  see-through (paint hidden points behind the front surface too)
//   L                  lasso / polygon fill instead of the circle
//   Ctrl+Alt+A         repaint any class (no filter)
//   Ctrl+Alt+1..4, +0  repaint only points currently of that class / of unlabelled
//   Ctrl+Z, Ctrl+Shift+Z  undo / redo (QKeySequence::Undo / Redo)
// GUI thread only.

#include "core/labels/LabelEdit.h"

#include <QList>
#include <QMetaType>
#include <QObject>
#include <QPointF>
#include <QString>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

class QAction;

namespace trestle
{
class LabelHistory;
class SuperpointIndex;
class ClassSchema;
} // namespace trestle

namespace trestle::widgets
{

class CloudView;

/// What the status bar shows about the brush.
struct BrushStatus
{
  bool enabled = false;
  bool locked = false;
  std::uint8_t classId = 0;
  int level = 1;      ///< 0 = raw points
  double radius = 30; ///< logical (widget) pixels
  bool seeThrough = false;
  bool lasso = false;
  std::optional<std::uint8_t> onlyFrom;
  bool stroking = false;
  /// The superpoint under the cursor at the current level (a raw point at level 0).
  std::optional<std::uint32_t> hoveredSuperpoint;
  std::uint32_t hoveredSize = 0; ///< its raw points
  std::size_t strokePoints = 0;  ///< raw points the stroke in progress paints so far
  /// Visibility came from the frame's depth buffer (true) or from a z-buffer computed over the
  /// points near the brush (false: no usable depth was read) at the last stroke or hover.
  bool frameDepth = false;
};

class BrushTool : public QObject
{
  Q_OBJECT

public:
  explicit BrushTool(CloudView* view, QObject* parent = nullptr);
  ~BrushTool() override;

  /// What strokes edit. Null history: the brush cannot paint (its action is disabled). A null
  /// index allows raw points (level 0) only. Drops a stroke in progress.
  void setTarget(trestle::LabelHistory* history, const trestle::SuperpointIndex* index);
  /// Class names and keys for the class actions (bridge4 by default). Rebuilds the class and
  /// filter actions (the old ones are deleted): call it before adding actions() to menus, or
  /// add them again on actionsChanged.
  void setSchema(const trestle::ClassSchema& schema);

  /// While locked (a job is running) a stroke is refused with strokeRefused(reason) and a stroke
  /// in progress is dropped with the same signal. Undo/redo are refused too.
  void setLocked(bool locked, const QString& reason = QString());
  bool isLocked() const;

  bool isEnabled() const;
  void setEnabled(bool on);
  void setClass(std::uint8_t classId);
  /// 0 = raw points; clamped to the levels the index has.
  void setLevel(int level);
  /// Logical pixels, clamped to [2, 400].
  void setRadius(double radius);
  void setSeeThrough(bool on);
  void setLassoMode(bool on);
  /// Repaint only points of this class; nullopt = any.
  void setOnlyFrom(std::optional<std::uint8_t> classId);
  BrushStatus status() const;

  /// Every action of the brush (see the key list above), with text, shortcut and tooltip; owned
  /// by the tool. Group order: toggle, classes, levels, radius, see-through, lasso, filters,
  /// undo, redo.
  QList<QAction*> actions() const;
  QAction* toggleAction() const;
  /// Parts of actions() for toolbars: the class actions (schema order, unlabelled last), the
  /// level actions (raw, 1, 2, 3), the filters ("any" first, then per class, then unlabelled).
  QList<QAction*> classActions() const;
  QList<QAction*> levelActions() const;
  QList<QAction*> filterActions() const;
  QAction* seeThroughAction() const;
  QAction* lassoAction() const;
  QAction* undoAction() const;
  QAction* redoAction() const;

  /// Paints one circle dab at a widget position (logical pixels, origin top-left) as a whole
  /// stroke: what a click does. For scripts and tests; false when refused or nothing changed.
  bool paintAt(const QPointF& position);

public Q_SLOTS:
  /// Through LabelHistory; recolour only the points of the edit.
  void undo();
  void redo();
  /// Drops the stroke in progress (Escape).
  void cancelStroke();

Q_SIGNALS:
  /// A stroke was committed to the history (after its labels changed).
  void strokeCommitted(const trestle::LabelEdit& edit);
  /// Labels changed: a committed stroke, an undo or a redo.
  void labelsChanged();
  /// Undo/redo went through; the edit is the one undone / redone.
  void editUndone(const trestle::LabelEdit& edit);
  void editRedone(const trestle::LabelEdit& edit);
  /// A stroke (or undo/redo) was refused: locked tool, no target, level not available.
  void strokeRefused(const QString& reason);
  /// Class, level, radius, modes, hover or stroke size changed (status()).
  void stateChanged();
  /// setSchema replaced the class and filter actions.
  void actionsChanged();

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  /// Undo (forward = false) or redo through the history, recolouring the edit's points.
  void stepHistory(bool forward);
  bool beginStroke(const QPointF& position);
  void dabAt(const QPointF& position);
  void appendPreview(const std::vector<std::uint32_t>& joined, const std::uint8_t* labels);
  bool finishStroke();
  void updateHover(const QPointF& position);

  struct Internals;
  std::unique_ptr<Internals> d_;
};

} // namespace trestle::widgets

Q_DECLARE_METATYPE(trestle::LabelEdit)
