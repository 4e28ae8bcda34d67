#pragma once
// Clipping of a CloudView as actions for the View menu: a clip box or a slab (two horizontal
// planes), invert, and "paint only inside" (the outside drawn dimmed as context instead of
// hidden). Points outside the clip are never painted (BrushTool asks the view's region).
//
// Keys (window-wide once the app adds the actions to its menus):
//   C                       clip box on/off (the middle half of the cloud)
//   Shift+C                 slab on/off (the lower half of the cloud's height)
//   Alt+C                   invert: keep what lies outside the box or slab
//   Ctrl+Alt+C              paint only inside the clip, showing the outside dimmed
//   Alt+PgUp / Alt+PgDown   move the upper face (box top, slab's upper plane) up / down
//   Alt+Shift+PgUp / PgDown move the lower face up / down
//   Alt+arrows              move the whole box along x (left, right) and y (up, down)
//   Alt+Home / Alt+End      grow / shrink the box or slab on every side
// A nudge is 2 % of the cloud's extent along that axis. In the view, the region has handles to
// drag (CloudView): one per face of a box, one per plane of a slab, and one in the middle.

#include "core/labels/ClipRegion.h"

#include <QList>
#include <QObject>

class QAction;

namespace trestle::widgets
{

class CloudView;

class ClipActions : public QObject
{
  Q_OBJECT

public:
  explicit ClipActions(CloudView* view, QObject* parent = nullptr);

  /// Toggles (box, slab, invert, paint-only-inside), then the nudges.
  QList<QAction*> actions() const;
  QAction* boxAction() const { return box_; }
  QAction* slabAction() const { return slab_; }
  QAction* invertAction() const { return invert_; }
  QAction* dimAction() const { return dim_; }

  /// Fraction of the cloud's extent one nudge moves.
  static constexpr double kNudge = 0.02;

public Q_SLOTS:
  /// Re-reads the view's region into the check marks and enables the nudges when it is active.
  void refresh();

private:
  /// Turns the clip off, or on as `make(bounds, 0.5)` of the cloud, keeping invert and dimming.
  void startClip(bool on, ClipRegion (*make)(const double[6], double));
  void nudgeFace(bool upper, double sign);
  void nudgeMove(int axis, double sign);
  void nudgeGrow(double sign);

  CloudView* view_;
  QAction* box_ = nullptr;
  QAction* slab_ = nullptr;
  QAction* invert_ = nullptr;
  QAction* dim_ = nullptr;
  QList<QAction*> nudges_;
};

} // namespace trestle::widgets
