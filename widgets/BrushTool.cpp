#include "widgets/BrushTool.h"

#include "core/cloud/ClassSchema.h"
#include "core/cloud/PointCloud.h"
#include "core/labels/BrushSelection.h"
#include "core/labels/BrushStroke.h"
#include "core/labels/LabelHistory.h"
#include "core/labels/SuperpointIndex.h"
#include "widgets/BrushOverlay.h"
#include "widgets/CloudView.h"
#include "translations/ClassNameTranslation.h"

#include <QAction>
#include <QActionGroup>
#include <QKeyEvent>
#include <QPointer>
#include <QMouseEvent>
#include <QWheelEvent>
#include <algorithm>
#include <bitset>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace trestle::widgets
{
namespace
{
constexpr double kMinRadius = 2, kMaxRadius = 400;
constexpr int kMaxLevels = 3; // level actions: raw points and levels 1..3
/// Points of a hovered superpoint drawn in the overlay (a subsample of bigger ones).
constexpr std::size_t kMaxHighlightPoints = 6000;
} // namespace

struct BrushTool::Internals
{
  CloudView* view = nullptr;
  bool gizmoPress = false; ///< the left button went down on the gizmo or a clip handle
  /// The view's render widget; guarded, because the view may be deleted before the tool.
  QPointer<QWidget> surface;
  BrushOverlay* overlay = nullptr;

  LabelHistory* history = nullptr;
  const SuperpointIndex* index = nullptr;
  ClassSchema schema = ClassSchema::bridge4();
  std::unique_ptr<BrushSelection> selection;
  const PointCloud* selectionCloud = nullptr;

  bool enabled = false;
  bool locked = false;
  QString lockReason;
  std::uint8_t classId = 0;
  int level = 1;
  double radius = 30;
  bool seeThrough = false;
  bool lasso = false;
  std::optional<std::uint8_t> onlyFrom;

  // The stroke in progress.
  std::optional<BrushStroke> stroke;
  std::optional<ViewProjection> strokeView;
  std::vector<float> depth; ///< whole window, read at stroke start (or for hover)
  bool depthUsable = false;
  std::uint64_t depthFrame = ~std::uint64_t{ 0 };
  QPointF lastDab;
  WindowPolygon polygon;
  std::vector<std::uint32_t> selected;
  std::vector<std::uint32_t> preview;

  // Hover.
  std::optional<std::uint32_t> hovered;
  std::uint32_t hoveredSize = 0;

  QAction* toggle = nullptr;
  QList<QAction*> classActions;
  QList<QAction*> levelActions;
  QAction* smaller = nullptr;
  QAction* larger = nullptr;
  QAction* seeThroughAction = nullptr;
  QAction* lassoAction = nullptr;
  QList<QAction*> filterActions; ///< "any" first, then per class, then unlabelled
  QAction* undoAction = nullptr;
  QAction* redoAction = nullptr;
  QActionGroup* classGroup = nullptr;
  QActionGroup* levelGroup = nullptr;
  QActionGroup* filterGroup = nullptr;

  int levelsAvailable() const { return index ? std::min(index->levelCount(), kMaxLevels) : 0; }
  double dpr() const { return view->devicePixelRatio(); }

  /// Widget position (logical, top-left origin) to window coordinates (device, bottom-left).
  std::array<double, 2> toWindow(const QPointF& p, const ViewProjection& projection) const
  {
    const double r = dpr();
    return { p.x() * r, projection.height() - p.y() * r };
  }

  BrushDepth brushDepth(const ViewProjection& projection) const
  {
    BrushDepth d;
    d.mode = seeThrough ? DepthMode::SeeThrough : DepthMode::Visible;
    d.splatSize = view->pointSize();
    d.clip = &view->clipRegion();
    if (depthUsable && depth.size() == std::size_t(projection.width()) * projection.height())
      d.depthBuffer = depth.data();
    return d;
  }

  /// Reads the frame's depth once per frame; a frame whose depth holds nothing (a render path
  /// that keeps depth elsewhere) leaves the computed z-buffer to decide visibility.
  /// Drops points of hidden classes (what the view does not draw is never painted; the selection
  /// itself leaves out points outside the clip region).
  void dropHidden(std::vector<std::uint32_t>& points) const
  {
    if (view->cellFilter())
      points.erase(std::remove_if(points.begin(),
                                  points.end(),
                                  [&](std::uint32_t p) { return !view->passesCellFilter(p); }),
                   points.end());
    const std::bitset<256> hidden = view->hiddenClasses();
    if (hidden.none())
      return;
    points.erase(std::remove_if(points.begin(),
                                points.end(),
                                [&](std::uint32_t p)
                                { return hidden[selectionCloud->labels()[p]]; }),
                 points.end());
  }

  void refreshDepth(const ViewProjection& projection)
  {
    if (depthFrame == view->frameCount() && !depth.empty())
      return;
    depth = view->readDepth(0, 0, projection.width(), projection.height());
    depthUsable = std::any_of(depth.begin(), depth.end(), [](float z) { return z < 1.0f; });
    depthFrame = view->frameCount();
  }
};

BrushTool::BrushTool(CloudView* view, QObject* parent)
  : QObject(parent)
  , d_(std::make_unique<Internals>())
{
  qRegisterMetaType<trestle::LabelEdit>();
  d_->view = view;
  d_->surface = view->renderWidget();
  d_->surface->setMouseTracking(true);
  d_->surface->installEventFilter(this);
  d_->overlay = new BrushOverlay(d_->surface);
  d_->overlay->setGeometry(d_->surface->rect());
  d_->overlay->hide();
  // A moving camera leaves the highlighted dots behind: drop them until the next hover.
  connect(view,
          &CloudView::interactionStarted,
          this,
          [this]
          {
            d_->hovered.reset();
            d_->overlay->setHighlight({});
          });

  auto make = [this](const QString& text, const QKeySequence& key, const QString& tip)
  {
    auto* action = new QAction(text, this);
    action->setShortcut(key);
    action->setToolTip(tip + QStringLiteral(" (") + key.toString(QKeySequence::NativeText) +
                       QStringLiteral(")"));
    action->setStatusTip(tip);
    return action;
  };

  d_->toggle = make(tr("&Brush"),
                    QKeySequence(Qt::Key_B),
                    tr("Paint classes onto whole superpoints with the left mouse button"));
  d_->toggle->setCheckable(true);
  d_->toggle->setEnabled(false);
  connect(d_->toggle, &QAction::toggled, this, [this](bool on) { setEnabled(on); });

  d_->classGroup = new QActionGroup(this);
  d_->levelGroup = new QActionGroup(this);
  d_->filterGroup = new QActionGroup(this);
  setSchema(d_->schema);

  const QString levelTexts[] = { tr("Raw &points"),
                                 tr("Superpoint level &1"),
                                 tr("Superpoint level &2"),
                                 tr("Superpoint level &3") };
  for (int l = 0; l <= kMaxLevels; ++l)
  {
    QAction* action =
      make(levelTexts[l],
           QKeySequence(Qt::ALT | (Qt::Key_0 + l)),
           l == 0 ? tr("Paint single points") : tr("Paint whole superpoints of level %1").arg(l));
    action->setCheckable(true);
    action->setData(l);
    d_->levelGroup->addAction(action);
    d_->levelActions << action;
    connect(action, &QAction::triggered, this, [this, l] { setLevel(l); });
  }

  d_->smaller = make(tr("Smaller brush"),
                     QKeySequence(Qt::Key_BracketLeft),
                     tr("Make the brush radius smaller (Ctrl+wheel too)"));
  connect(d_->smaller, &QAction::triggered, this, [this] { setRadius(d_->radius / 1.25); });
  d_->larger = make(tr("Larger brush"),
                    QKeySequence(Qt::Key_BracketRight),
                    tr("Make the brush radius larger (Ctrl+wheel too)"));
  connect(d_->larger, &QAction::triggered, this, [this] { setRadius(d_->radius * 1.25); });

  d_->seeThroughAction =
    make(tr("&See-through brush"),
         QKeySequence(Qt::Key_T),
         tr("Paint every point under the brush, also those hidden behind the front surface"));
  d_->seeThroughAction->setCheckable(true);
  connect(d_->seeThroughAction, &QAction::toggled, this, [this](bool on) { setSeeThrough(on); });

  d_->lassoAction =
    make(tr("&Lasso fill"),
         QKeySequence(Qt::Key_L),
         tr("Draw an outline with the left mouse button and paint everything inside it"));
  d_->lassoAction->setCheckable(true);
  connect(d_->lassoAction, &QAction::toggled, this, [this](bool on) { setLassoMode(on); });

  d_->undoAction = make(tr("&Undo stroke"), QKeySequence::Undo, tr("Undo the last label edit"));
  connect(d_->undoAction, &QAction::triggered, this, &BrushTool::undo);
  d_->redoAction =
    make(tr("&Redo stroke"), QKeySequence::Redo, tr("Redo the last undone label edit"));
  connect(d_->redoAction, &QAction::triggered, this, &BrushTool::redo);

  setLevel(1);
}

BrushTool::~BrushTool()
{
  if (d_->surface)
    d_->surface->removeEventFilter(this);
}

void BrushTool::setSchema(const ClassSchema& schema)
{
  d_->schema = schema;
  for (QAction* a : d_->classActions)
    delete a;
  for (QAction* a : d_->filterActions)
    delete a;
  d_->classActions.clear();
  d_->filterActions.clear();

  auto make = [this](const QString& text, const QKeySequence& key, const QString& tip)
  {
    auto* action = new QAction(text, this);
    action->setShortcut(key);
    action->setToolTip(tip + QStringLiteral(" (") + key.toString(QKeySequence::NativeText) +
                       QStringLiteral(")"));
    action->setStatusTip(tip);
    action->setCheckable(true);
    return action;
  };
  // Keys 1..9 for the schema's classes in order, 0 for unlabelled.
  std::vector<std::pair<std::uint8_t, int>> keyed;
  for (std::size_t k = 0; k < schema.classes().size() && k < 9; ++k)
    keyed.emplace_back(schema.classes()[k].id, Qt::Key_1 + static_cast<int>(k));
  keyed.emplace_back(kUnlabelled, Qt::Key_0);

  QAction* any = make(tr("Repaint &any class"),
                      QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_A),
                      tr("The brush repaints points of every class"));
  any->setChecked(!d_->onlyFrom);
  d_->filterGroup->addAction(any);
  d_->filterActions << any;
  connect(any, &QAction::triggered, this, [this] { setOnlyFrom(std::nullopt); });

  for (const auto& [id, key] : keyed)
  {
    const QString name = translatedClassName(schema.label(id));
    QAction* paint = make(id == kUnlabelled ? tr("&Unlabelled (erase)") : name,
                          QKeySequence(key),
                          tr("Paint the class \"%1\"").arg(name));
    paint->setData(id);
    paint->setChecked(id == d_->classId);
    d_->classGroup->addAction(paint);
    d_->classActions << paint;
    connect(paint, &QAction::triggered, this, [this, id = id] { setClass(id); });

    QAction* only = make(tr("Repaint only \"%1\"").arg(name),
                         QKeySequence(Qt::CTRL | Qt::ALT | key),
                         tr("The brush changes only points that are now \"%1\"").arg(name));
    only->setData(id);
    only->setChecked(d_->onlyFrom && *d_->onlyFrom == id);
    d_->filterGroup->addAction(only);
    d_->filterActions << only;
    connect(only, &QAction::triggered, this, [this, id = id] { setOnlyFrom(id); });
  }
  Q_EMIT actionsChanged();
}

void BrushTool::setTarget(LabelHistory* history, const SuperpointIndex* index)
{
  cancelStroke();
  d_->history = history;
  d_->index = index;
  d_->selection.reset();
  d_->selectionCloud = nullptr;
  d_->hovered.reset();
  d_->overlay->setHighlight({});
  const PointCloud* cloud = d_->view->cloud().get();
  if (history && cloud && !cloud->hasLabels())
    throw std::invalid_argument("the brush needs a cloud with a class column");
  if (index && cloud && index->pointCount() != cloud->size())
    throw std::invalid_argument("the superpoint index does not match the cloud shown");
  if (history && cloud)
  {
    d_->selection = std::make_unique<BrushSelection>(*cloud, index);
    d_->selectionCloud = cloud;
  }
  d_->toggle->setEnabled(history != nullptr);
  if (!history)
    setEnabled(false);
  for (QAction* a : d_->levelActions)
    a->setEnabled(a->data().toInt() <= d_->levelsAvailable());
  setLevel(d_->level);
  Q_EMIT stateChanged();
}

void BrushTool::setLocked(bool locked, const QString& reason)
{
  d_->locked = locked;
  d_->lockReason =
    reason.isEmpty() ? tr("A job is running; the labels cannot change now.") : reason;
  if (locked && d_->stroke)
  {
    cancelStroke();
    Q_EMIT strokeRefused(d_->lockReason);
  }
  Q_EMIT stateChanged();
}

bool BrushTool::isLocked() const
{
  return d_->locked;
}

bool BrushTool::isEnabled() const
{
  return d_->enabled;
}

void BrushTool::setEnabled(bool on)
{
  on = on && d_->history;
  if (!on)
    cancelStroke();
  d_->enabled = on;
  {
    const QSignalBlocker block(d_->toggle);
    d_->toggle->setChecked(on);
  }
  d_->overlay->setVisible(on);
  if (!on)
  {
    d_->hovered.reset();
    d_->overlay->setHighlight({});
    d_->surface->unsetCursor();
  }
  else
    d_->surface->setCursor(Qt::CrossCursor);
  Q_EMIT stateChanged();
}

void BrushTool::setClass(std::uint8_t classId)
{
  d_->classId = classId;
  for (QAction* a : d_->classActions)
    if (a->data().toUInt() == classId)
      a->setChecked(true);
  const auto color = d_->view->classColor(classId);
  d_->overlay->setColor(QColor(color[0], color[1], color[2]));
  Q_EMIT stateChanged();
}

void BrushTool::setLevel(int level)
{
  level = std::clamp(level, 0, d_->levelsAvailable());
  if (level != d_->level)
    cancelStroke();
  d_->level = level;
  // The superpoint colour mode shows the superpoints the brush paints.
  if (level >= 1)
    d_->view->setSuperpointLevel(level);
  for (QAction* a : d_->levelActions)
    if (a->data().toInt() == level)
      a->setChecked(true);
  d_->hovered.reset();
  d_->overlay->setHighlight({});
  Q_EMIT stateChanged();
}

void BrushTool::setRadius(double radius)
{
  d_->radius = std::clamp(radius, kMinRadius, kMaxRadius);
  d_->overlay->setRadius(d_->radius);
  Q_EMIT stateChanged();
}

void BrushTool::setSeeThrough(bool on)
{
  d_->seeThrough = on;
  const QSignalBlocker block(d_->seeThroughAction);
  d_->seeThroughAction->setChecked(on);
  Q_EMIT stateChanged();
}

void BrushTool::setLassoMode(bool on)
{
  cancelStroke();
  d_->lasso = on;
  d_->overlay->setLasso(on);
  const QSignalBlocker block(d_->lassoAction);
  d_->lassoAction->setChecked(on);
  Q_EMIT stateChanged();
}

void BrushTool::setOnlyFrom(std::optional<std::uint8_t> classId)
{
  d_->onlyFrom = classId;
  for (QAction* a : d_->filterActions)
  {
    const bool isAny = a == d_->filterActions.front();
    if ((isAny && !classId) || (!isAny && classId && a->data().toUInt() == *classId))
      a->setChecked(true);
  }
  Q_EMIT stateChanged();
}

BrushStatus BrushTool::status() const
{
  BrushStatus s;
  s.enabled = d_->enabled;
  s.locked = d_->locked;
  s.classId = d_->classId;
  s.level = d_->level;
  s.radius = d_->radius;
  s.seeThrough = d_->seeThrough;
  s.lasso = d_->lasso;
  s.onlyFrom = d_->onlyFrom;
  s.stroking = d_->stroke.has_value();
  s.hoveredSuperpoint = d_->hovered;
  s.hoveredSize = d_->hoveredSize;
  s.strokePoints = d_->stroke ? d_->preview.size() : 0;
  s.frameDepth = d_->depthUsable && !d_->seeThrough;
  return s;
}

QList<QAction*> BrushTool::actions() const
{
  QList<QAction*> all;
  all << d_->toggle << d_->classActions << d_->levelActions << d_->smaller << d_->larger
      << d_->seeThroughAction << d_->lassoAction << d_->filterActions << d_->undoAction
      << d_->redoAction;
  return all;
}

QAction* BrushTool::toggleAction() const
{
  return d_->toggle;
}

QList<QAction*> BrushTool::classActions() const
{
  return d_->classActions;
}

QList<QAction*> BrushTool::levelActions() const
{
  return d_->levelActions;
}

QList<QAction*> BrushTool::filterActions() const
{
  return d_->filterActions;
}

QAction* BrushTool::seeThroughAction() const
{
  return d_->seeThroughAction;
}

QAction* BrushTool::lassoAction() const
{
  return d_->lassoAction;
}

QAction* BrushTool::undoAction() const
{
  return d_->undoAction;
}

QAction* BrushTool::redoAction() const
{
  return d_->redoAction;
}

bool BrushTool::paintAt(const QPointF& position)
{
  // A click is a circle dab in either mode.
  const bool lasso = d_->lasso;
  d_->lasso = false;
  const bool painted = beginStroke(position) && finishStroke();
  d_->lasso = lasso;
  return painted;
}

void BrushTool::undo()
{
  stepHistory(false);
}

void BrushTool::redo()
{
  stepHistory(true);
}

void BrushTool::stepHistory(bool forward)
{
  if (!d_->history)
    return;
  if (d_->locked)
  {
    Q_EMIT strokeRefused(d_->lockReason);
    return;
  }
  cancelStroke();
  if (const LabelEdit* edit = forward ? d_->history->redo() : d_->history->undo())
  {
    d_->view->updateColors(edit->points.data(), edit->points.size());
    if (forward)
      Q_EMIT editRedone(*edit);
    else
      Q_EMIT editUndone(*edit);
    Q_EMIT labelsChanged();
  }
}

void BrushTool::cancelStroke()
{
  if (!d_->stroke)
    return;
  // Show the cloud's own labels again where the preview painted.
  const std::vector<std::uint32_t> painted = std::move(d_->preview);
  d_->preview.clear();
  d_->stroke.reset();
  d_->strokeView.reset();
  d_->polygon.clear();
  d_->overlay->setLassoPath({});
  if (!painted.empty())
    d_->view->updateColors(painted.data(), painted.size());
  Q_EMIT stateChanged();
}

bool BrushTool::beginStroke(const QPointF& position)
{
  if (d_->locked)
  {
    Q_EMIT strokeRefused(d_->lockReason);
    return false;
  }
  if (!d_->history || !d_->selection || d_->view->cloud().get() != d_->selectionCloud)
  {
    Q_EMIT strokeRefused(tr("Nothing to paint: open a cloud first."));
    return false;
  }
  cancelStroke();
  // What you see is what you paint: the whole cloud must be on screen, not the budget subset.
  if (d_->view->isDrawingBudget())
    d_->view->redraw();
  BrushSettings settings;
  settings.classId = d_->classId;
  settings.level = d_->level;
  settings.onlyFrom = d_->onlyFrom;
  try
  {
    d_->stroke.emplace(d_->index, d_->selectionCloud->size(), settings);
  }
  catch (const std::exception& e)
  {
    Q_EMIT strokeRefused(tr("The brush cannot paint: %1").arg(QString::fromUtf8(e.what())));
    return false;
  }
  d_->strokeView.emplace(d_->view->viewProjection());
  if (!d_->seeThrough)
    d_->refreshDepth(*d_->strokeView);
  d_->preview.clear();
  d_->polygon.clear();
  d_->lastDab = position;
  if (d_->lasso)
  {
    d_->polygon.push_back(d_->toWindow(position, *d_->strokeView));
    d_->overlay->setLassoPath({ position });
  }
  else
    dabAt(position);
  return true;
}

void BrushTool::dabAt(const QPointF& position)
{
  const ViewProjection& projection = *d_->strokeView;
  const BrushDepth depth = d_->brushDepth(projection);
  const double radius = d_->radius * d_->dpr();
  // A fast drag leaves gaps between mouse events: fill them with dabs half a radius apart.
  const QPointF delta = position - d_->lastDab;
  const double length = std::hypot(delta.x(), delta.y());
  const int steps = std::max(1, static_cast<int>(std::ceil(length / (0.5 * d_->radius))));
  const std::size_t before = d_->preview.size();
  const std::uint8_t* labels = d_->selectionCloud->labels();
  for (int s = 1; s <= steps; ++s)
  {
    const QPointF at = d_->lastDab + delta * (double(s) / steps);
    const auto w = d_->toWindow(at, projection);
    d_->selection->selectCircle(projection, w[0], w[1], radius, depth, d_->selected);
    d_->dropHidden(d_->selected);
    appendPreview(d_->stroke->add(d_->selected), labels);
  }
  d_->lastDab = position;
  if (d_->preview.size() > before)
    d_->view->previewLabels(d_->preview.data() + before, d_->preview.size() - before, d_->classId);
  Q_EMIT stateChanged();
}

void BrushTool::appendPreview(const std::vector<std::uint32_t>& joined, const std::uint8_t* labels)
{
  // Preview exactly what the commit will change: the filter, hidden classes (whole superpoints
  // may hold some) and unchanged points left out.
  const std::bitset<256> hidden = d_->view->hiddenClasses();
  const ClipRegion& clip = d_->view->clipRegion();
  const bool cellFiltered = d_->view->cellFilter().has_value();
  const float* xyz = d_->selectionCloud->xyz();
  for (std::uint32_t p : joined)
    if (labels[p] != d_->classId && (!d_->onlyFrom || labels[p] == *d_->onlyFrom) &&
        !hidden[labels[p]] && (!cellFiltered || d_->view->passesCellFilter(p)) &&
        clip.contains(xyz[3 * std::size_t(p)], xyz[3 * std::size_t(p) + 1], xyz[3 * std::size_t(p) + 2]))
      d_->preview.push_back(p);
}

bool BrushTool::finishStroke()
{
  if (!d_->stroke)
    return false;
  if (d_->lasso && d_->polygon.size() >= 3)
  {
    const BrushDepth depth = d_->brushDepth(*d_->strokeView);
    d_->selection->selectPolygon(*d_->strokeView, d_->polygon, depth, d_->selected);
    d_->dropHidden(d_->selected);
    const std::size_t before = d_->preview.size();
    appendPreview(d_->stroke->add(d_->selected), d_->selectionCloud->labels());
    if (d_->preview.size() > before)
      d_->view->previewLabels(
        d_->preview.data() + before, d_->preview.size() - before, d_->classId);
  }
  // The preview holds exactly the points the commit changes (same filter), already on screen
  // in the new class: committing needs no new frame.
  const BrushSettings& settings = d_->stroke->settings();
  std::vector<std::uint32_t> points = d_->stroke->points();
  const std::bitset<256> hidden = d_->view->hiddenClasses();
  if (hidden.any())
  {
    const std::uint8_t* labels = d_->selectionCloud->labels();
    points.erase(std::remove_if(points.begin(),
                                points.end(),
                                [&](std::uint32_t p) { return hidden[labels[p]]; }),
                 points.end());
  }
  // Whole superpoints may reach out of the clip: their outside points stay as they are.
  d_->view->clipRegion().keepInside(d_->selectionCloud->xyz(), points);
  if (d_->view->cellFilter())
    points.erase(std::remove_if(points.begin(),
                                points.end(),
                                [&](std::uint32_t p) { return !d_->view->passesCellFilter(p); }),
                 points.end());
  const LabelEdit* edit =
    d_->history->paint(std::move(points), settings.classId, settings.level, settings.onlyFrom);
  d_->stroke.reset();
  d_->strokeView.reset();
  d_->polygon.clear();
  d_->overlay->setLassoPath({});
  d_->preview.clear();
  if (edit)
  {
    Q_EMIT strokeCommitted(*edit);
    Q_EMIT labelsChanged();
  }
  Q_EMIT stateChanged();
  return edit != nullptr;
}

void BrushTool::updateHover(const QPointF& position)
{
  d_->overlay->setCursorPosition(position);
  if (!d_->selection || d_->view->cloud().get() != d_->selectionCloud)
    return;
  const ViewProjection projection = d_->view->viewProjection();
  if (!d_->seeThrough)
    d_->refreshDepth(projection);
  const auto w = d_->toWindow(position, projection);
  const auto picked = d_->selection->superpointUnder(
    projection, w[0], w[1], d_->level, d_->brushDepth(projection), 3.0 * d_->dpr());
  std::optional<std::uint32_t> hovered;
  const float* pickedXyz = picked ? d_->selectionCloud->xyz() + 3 * std::size_t(picked->point) : nullptr;
  if (picked && !d_->view->hiddenClasses()[d_->selectionCloud->labels()[picked->point]] &&
      d_->view->clipRegion().contains(pickedXyz[0], pickedXyz[1], pickedXyz[2]))
    hovered = picked->superpoint;
  if (hovered == d_->hovered)
    return;
  d_->hovered = hovered;
  d_->hoveredSize =
    hovered && d_->index ? d_->index->sizeOf(d_->level, *hovered) : (hovered ? 1 : 0);
  // Highlight: the superpoint's points (a subsample of big ones) as dots in the overlay.
  QVector<QPointF> dots;
  if (hovered && d_->level > 0 && d_->index)
  {
    const PointSpan span = d_->index->pointsOf(d_->level, *hovered);
    const std::size_t step = std::max<std::size_t>(1, span.size() / kMaxHighlightPoints);
    const float* xyz = d_->selectionCloud->xyz();
    const double r = d_->dpr();
    dots.reserve(static_cast<int>(span.size() / step + 1));
    for (std::size_t k = 0; k < span.size(); k += step)
    {
      const std::size_t p = span.first[k];
      const WindowPoint wp = projection.project(xyz[3 * p], xyz[3 * p + 1], xyz[3 * p + 2]);
      if (wp.drawn)
        dots.push_back(QPointF(wp.x / r, (projection.height() - wp.y) / r));
    }
  }
  else if (hovered)
    dots.push_back(position);
  d_->overlay->setHighlight(dots);
  Q_EMIT stateChanged();
}

bool BrushTool::eventFilter(QObject* watched, QEvent* event)
{
  if (watched != d_->surface)
    return false;
  switch (event->type())
  {
    case QEvent::Resize:
      d_->overlay->setGeometry(d_->surface->rect());
      return false;
    case QEvent::Leave:
      d_->overlay->setCursorPosition(std::nullopt);
      return false;
    default:
      break;
  }
  if (!d_->enabled)
    return false;
  switch (event->type())
  {
    case QEvent::MouseButtonPress:
    {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (mouse->button() != Qt::LeftButton)
        return false;
      if (d_->view->takesPress(mouse->pos()))
      {
        d_->gizmoPress = true; // the orientation gizmo and the clip handles take their own drags
        return false;
      }
      d_->surface->setFocus(Qt::MouseFocusReason);
      beginStroke(mouse->localPos());
      return true; // a refused stroke does not turn into a camera rotation either
    }
    case QEvent::MouseMove:
    {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (d_->stroke)
      {
        d_->overlay->setCursorPosition(mouse->localPos());
        if (d_->lasso)
        {
          d_->polygon.push_back(d_->toWindow(mouse->localPos(), *d_->strokeView));
          d_->overlay->appendLassoPoint(mouse->localPos());
        }
        else
          dabAt(mouse->localPos());
        return true;
      }
      if (mouse->buttons() == Qt::NoButton)
        updateHover(mouse->localPos());
      else
        d_->overlay->setCursorPosition(mouse->localPos());
      return false;
    }
    case QEvent::MouseButtonRelease:
    {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (mouse->button() != Qt::LeftButton)
        return false;
      if (std::exchange(d_->gizmoPress, false))
        return false;
      if (d_->stroke)
        finishStroke();
      return true;
    }
    case QEvent::MouseButtonDblClick:
      return static_cast<QMouseEvent*>(event)->button() == Qt::LeftButton;
    case QEvent::Wheel:
    {
      auto* wheel = static_cast<QWheelEvent*>(event);
      if (!(wheel->modifiers() & Qt::ControlModifier))
        return false;
      const double steps = wheel->angleDelta().y() / 120.0;
      setRadius(d_->radius * std::pow(1.15, steps));
      return true;
    }
    case QEvent::ShortcutOverride:
    {
      // During a stroke Escape is ours, even if a window action has it as its shortcut.
      auto* key = static_cast<QKeyEvent*>(event);
      if (key->key() == Qt::Key_Escape && d_->stroke)
      {
        key->accept();
        return true;
      }
      return false;
    }
    case QEvent::KeyPress:
    {
      auto* key = static_cast<QKeyEvent*>(event);
      if (key->key() == Qt::Key_Escape && d_->stroke)
      {
        cancelStroke();
        return true;
      }
      return false;
    }
    default:
      return false;
  }
}

} // namespace trestle::widgets
