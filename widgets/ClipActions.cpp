#include "widgets/ClipActions.h"

#include "core/labels/ClipRegion.h"
#include "widgets/CloudView.h"

#include <QAction>
#include <algorithm>
#include <functional>

namespace trestle::widgets
{

ClipActions::ClipActions(CloudView* view, QObject* parent)
  : QObject(parent)
  , view_(view)
{
  auto make = [this](const char* name, const QString& text, const QKeySequence& key,
                     const QString& tip)
  {
    auto* action = new QAction(text, this);
    action->setObjectName(QString::fromLatin1(name));
    action->setShortcut(key);
    action->setShortcutContext(Qt::WindowShortcut);
    action->setToolTip(tip + QStringLiteral(" (") + key.toString(QKeySequence::NativeText) +
                       QStringLiteral(")"));
    action->setStatusTip(tip);
    return action;
  };
  box_ = make("actionClipBox",
              tr("Clip &box"),
              QKeySequence(Qt::Key_C),
              tr("Show and paint only the points inside a box (the middle of the cloud at first)"));
  box_->setCheckable(true);
  connect(box_, &QAction::triggered, this, [this](bool on) { startClip(on, &ClipRegion::boxIn); });
  slab_ = make("actionClipSlab",
               tr("Clip &slab"),
               QKeySequence(Qt::SHIFT | Qt::Key_C),
               tr("Show and paint only the points between two horizontal planes (the lower half "
                  "of the cloud at first: what lies under a deck)"));
  slab_->setCheckable(true);
  connect(slab_, &QAction::triggered, this, [this](bool on) { startClip(on, &ClipRegion::slabIn); });
  invert_ = make("actionClipInvert",
                 tr("&Invert clip"),
                 QKeySequence(Qt::ALT | Qt::Key_C),
                 tr("Keep the points outside the box or slab instead"));
  invert_->setCheckable(true);
  connect(invert_,
          &QAction::triggered,
          this,
          [this](bool on)
          {
            ClipRegion r = view_->clipRegion();
            r.invert = on;
            view_->setClipRegion(r);
          });
  dim_ = make("actionClipDim",
              tr("&Paint only inside the clip (show the rest dimmed)"),
              QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_C),
              tr("Draw the points outside the clip dimmed, as context; the brush still paints "
                 "only inside"));
  dim_->setCheckable(true);
  connect(dim_,
          &QAction::triggered,
          this,
          [this](bool on)
          {
            ClipRegion r = view_->clipRegion();
            r.dimOutside = on;
            view_->setClipRegion(r);
          });

  struct Nudge
  {
    const char* name;
    QString text;
    QKeySequence key;
    std::function<void()> run;
  };
  const Nudge nudges[] = {
    { "actionClipTopUp", tr("Upper face up"), QKeySequence(Qt::ALT | Qt::Key_PageUp),
      [this] { nudgeFace(true, 1); } },
    { "actionClipTopDown", tr("Upper face down"), QKeySequence(Qt::ALT | Qt::Key_PageDown),
      [this] { nudgeFace(true, -1); } },
    { "actionClipBottomUp", tr("Lower face up"),
      QKeySequence(Qt::ALT | Qt::SHIFT | Qt::Key_PageUp), [this] { nudgeFace(false, 1); } },
    { "actionClipBottomDown", tr("Lower face down"),
      QKeySequence(Qt::ALT | Qt::SHIFT | Qt::Key_PageDown), [this] { nudgeFace(false, -1); } },
    { "actionClipLeft", tr("Move along -x"), QKeySequence(Qt::ALT | Qt::Key_Left),
      [this] { nudgeMove(0, -1); } },
    { "actionClipRight", tr("Move along +x"), QKeySequence(Qt::ALT | Qt::Key_Right),
      [this] { nudgeMove(0, 1); } },
    { "actionClipBack", tr("Move along +y"), QKeySequence(Qt::ALT | Qt::Key_Up),
      [this] { nudgeMove(1, 1); } },
    { "actionClipForward", tr("Move along -y"), QKeySequence(Qt::ALT | Qt::Key_Down),
      [this] { nudgeMove(1, -1); } },
    { "actionClipGrow", tr("Grow"), QKeySequence(Qt::ALT | Qt::Key_Home),
      [this] { nudgeGrow(1); } },
    { "actionClipShrink", tr("Shrink"), QKeySequence(Qt::ALT | Qt::Key_End),
      [this] { nudgeGrow(-1); } },
  };
  for (const Nudge& n : nudges)
  {
    QAction* a = make(n.name, n.text, n.key, tr("%1 (the clip box or slab)").arg(n.text));
    connect(a, &QAction::triggered, this, n.run);
    nudges_ << a;
  }
  connect(view_, &CloudView::clipRegionChanged, this, &ClipActions::refresh);
  refresh();
}

QList<QAction*> ClipActions::actions() const
{
  QList<QAction*> all{ box_, slab_, invert_, dim_ };
  return all << nudges_;
}

void ClipActions::refresh()
{
  const ClipRegion& r = view_->clipRegion();
  box_->setEnabled(view_->hasCloud());
  slab_->setEnabled(view_->hasCloud());
  box_->setChecked(r.shape == ClipRegion::Shape::Box);
  slab_->setChecked(r.shape == ClipRegion::Shape::Slab);
  invert_->setChecked(r.invert);
  dim_->setChecked(r.dimOutside);
  invert_->setEnabled(r.active());
  dim_->setEnabled(r.active());
  for (QAction* a : nudges_)
    a->setEnabled(r.active());
}

void ClipActions::startClip(bool on, ClipRegion (*make)(const double[6], double))
{
  ClipRegion r;
  if (on)
  {
    const auto b = view_->localBounds();
    r = make(b.data(), 0.5);
    r.invert = view_->clipRegion().invert;
    r.dimOutside = view_->clipRegion().dimOutside;
  }
  view_->setClipRegion(r);
}

void ClipActions::nudgeFace(bool upper, double sign)
{
  const auto b = view_->localBounds();
  ClipRegion r = view_->clipRegion();
  r.moveFace(upper, sign * kNudge * std::max(b[5] - b[4], 0.05));
  view_->setClipRegion(r);
}

void ClipActions::nudgeMove(int axis, double sign)
{
  const auto b = view_->localBounds();
  double d[3] = { 0, 0, 0 };
  d[axis] = sign * kNudge * std::max(b[2 * axis + 1] - b[2 * axis], 0.05);
  ClipRegion r = view_->clipRegion();
  r.translate(d[0], d[1], d[2]);
  view_->setClipRegion(r);
}

void ClipActions::nudgeGrow(double sign)
{
  const auto b = view_->localBounds();
  const double extent = std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4], 0.05 });
  ClipRegion r = view_->clipRegion();
  r.grow(sign * kNudge * extent);
  view_->setClipRegion(r);
}

} // namespace trestle::widgets
