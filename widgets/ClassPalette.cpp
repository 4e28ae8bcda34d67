#include "widgets/ClassPalette.h"

#include "core/cloud/ClassSchema.h"
#include "core/cloud/PointCloud.h"
#include "translations/ClassNameTranslation.h"
#include "widgets/BrushTool.h"
#include "widgets/ClassVisibilityActions.h"
#include "widgets/CloudView.h"

#include <QAction>
#include <QBoxLayout>
#include <QButtonGroup>
#include <QComboBox>
#include <QKeyEvent>
#include <QLabel>
#include <QLocale>
#include <QMouseEvent>
#include <QPainter>
#include <QSpinBox>
#include <cmath>

namespace trestle::widgets
{
namespace
{
QIcon swatch(const std::array<std::uint8_t, 3>& color, bool hidden)
{
  QPixmap pixmap(18, 18);
  pixmap.fill(Qt::transparent);
  QPainter painter(&pixmap);
  painter.setRenderHint(QPainter::Antialiasing);
  const QColor c(color[0], color[1], color[2]);
  painter.setPen(QPen(QColor(0, 0, 0, 150), 1));
  painter.setBrush(hidden ? QBrush(c, Qt::BDiagPattern) : QBrush(c));
  painter.drawRoundedRect(QRectF(1.5, 1.5, 15, 15), 3, 3);
  if (hidden)
  {
    painter.setPen(QPen(QColor(200, 40, 40), 2));
    painter.drawLine(QPointF(3, 15), QPointF(15, 3));
  }
  return QIcon(pixmap);
}

/// The shortcut of an action as the user types it ("1", "Ctrl+Alt+A").
QString keyOf(const QAction* action)
{
  return action ? action->shortcut().toString(QKeySequence::NativeText) : QString();
}
} // namespace

void PaletteButton::mousePressEvent(QMouseEvent* event)
{
  modifiers_ = event->modifiers();
  QToolButton::mousePressEvent(event);
}

void PaletteButton::mouseReleaseEvent(QMouseEvent* event)
{
  modifiers_ = event->modifiers();
  QToolButton::mouseReleaseEvent(event);
}

void PaletteButton::keyPressEvent(QKeyEvent* event)
{
  modifiers_ = event->modifiers();
  QToolButton::keyPressEvent(event);
}

ClassPalette::ClassPalette(CloudView* view,
                           BrushTool* brush,
                           ClassVisibilityActions* visibility,
                           QWidget* parent)
  : QToolBar(tr("Classes"), parent)
  , view_(view)
  , brush_(brush)
  , visibility_(visibility)
{
  setObjectName("classPalette");
  setToolTip(tr("Click a class to paint with it; Shift+click hides it, Ctrl+click shows it alone"));
  body_ = new QWidget(this);
  layout_ = new QBoxLayout(QBoxLayout::TopToBottom, body_);
  layout_->setContentsMargins(2, 2, 2, 2);
  layout_->setSpacing(2);
  addWidget(body_);
  group_ = new QButtonGroup(this);
  group_->setExclusive(true);
  connect(this, &QToolBar::orientationChanged, this, &ClassPalette::updateDirection);
  connect(brush_, &BrushTool::stateChanged, this, &ClassPalette::refresh);
  connect(brush_, &BrushTool::actionsChanged, this, [this] { setSchema(view_->schema()); });
  connect(view_, &CloudView::hiddenClassesChanged, this, &ClassPalette::refresh);
  setSchema(view_->schema());
}

void ClassPalette::updateDirection(Qt::Orientation orientation)
{
  layout_->setDirection(orientation == Qt::Vertical ? QBoxLayout::TopToBottom
                                                    : QBoxLayout::LeftToRight);
}

void ClassPalette::setSchema(const ClassSchema& schema)
{
  for (auto& [id, button] : buttons_)
    delete button;
  buttons_.clear();
  names_.clear();
  keys_.clear();
  std::vector<std::uint8_t> ids;
  for (const ClassInfo& c : schema.classes())
    ids.push_back(c.id);
  ids.push_back(kUnlabelled);
  const QList<QAction*> paints = brush_->classActions();
  for (std::uint8_t id : ids)
  {
    QAction* paint = nullptr;
    for (QAction* a : paints)
      if (a->data().toUInt() == id)
        paint = a;
    auto* button = new PaletteButton(body_);
    button->setObjectName(QStringLiteral("paletteClass%1").arg(id));
    button->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    button->setCheckable(true);
    button->setAutoRaise(true);
    button->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    const QString name =
      id == kUnlabelled ? tr("unlabelled") : translatedClassName(schema.label(id));
    button->setToolTip(
      tr("Paint \"%1\" (%2). Shift+click: hide or show it; Ctrl+click: show it alone "
         "(again: every class).")
        .arg(name, keyOf(paint)));
    group_->addButton(button);
    layout_->addWidget(button);
    connect(button, &QToolButton::clicked, this, [this, id, button]
            { activate(id, button->clickModifiers()); });
    buttons_.emplace_back(id, button);
    names_.push_back(name);
    keys_.push_back(keyOf(paint));
  }
  recount();
  refresh();
}

PaletteButton* ClassPalette::button(std::uint8_t classId) const
{
  for (const auto& [id, button] : buttons_)
    if (id == classId)
      return button;
  return nullptr;
}

void ClassPalette::activate(std::uint8_t classId, Qt::KeyboardModifiers modifiers)
{
  if (modifiers & Qt::ControlModifier)
    visibility_->solo(classId);
  else if (modifiers & Qt::ShiftModifier)
  {
    std::bitset<256> hidden = view_->hiddenClasses();
    hidden.flip(classId);
    view_->setHiddenClasses(hidden);
  }
  else
  {
    brush_->setClass(classId);
    if (brush_->toggleAction()->isEnabled())
      brush_->setEnabled(true);
  }
  refresh();
}

void ClassPalette::recount()
{
  counts_.fill(0);
  const auto& cloud = view_->cloud();
  if (cloud && cloud->hasLabels())
  {
    const std::uint8_t* labels = cloud->labels();
    for (std::size_t i = 0, n = cloud->size(); i < n; ++i)
      ++counts_[labels[i]];
  }
  else if (cloud)
    counts_[kUnlabelled] = cloud->size();
  updateTexts();
}

void ClassPalette::applyEdit(const LabelEdit& edit, bool forward)
{
  const std::size_t n = std::min(edit.points.size(), edit.previous.size());
  for (std::size_t k = 0; k < n; ++k)
  {
    const std::uint8_t from = forward ? edit.previous[k] : edit.newClass;
    const std::uint8_t to = forward ? edit.newClass : edit.previous[k];
    --counts_[from];
    ++counts_[to];
  }
  updateTexts();
}

void ClassPalette::updateTexts()
{
  const QLocale locale;
  for (std::size_t k = 0; k < buttons_.size(); ++k)
  {
    const auto& [id, button] = buttons_[k];
    button->setText(tr("%1  (%2)\n%3 points")
                      .arg(names_[k], keys_[k], locale.toString(qulonglong(counts_[id]))));
  }
}

void ClassPalette::refresh()
{
  const std::uint8_t current = brush_->status().classId;
  const std::bitset<256> hidden = view_->hiddenClasses();
  for (const auto& [id, button] : buttons_)
  {
    const QSignalBlocker block(button);
    button->setChecked(id == current);
    button->setIcon(swatch(view_->classColor(id), hidden[id]));
    QFont font = button->font();
    font.setStrikeOut(hidden[id]);
    button->setFont(font);
    button->setEnabled(view_->hasCloud());
  }
}

BrushBar::BrushBar(BrushTool* brush, QWidget* parent)
  : QToolBar(tr("Brush"), parent)
  , brush_(brush)
{
  setObjectName("brushBar");
  setToolButtonStyle(Qt::ToolButtonTextOnly);
  QAction* toggle = brush_->toggleAction();
  toggle->setIconText(tr("Brush"));
  addAction(toggle);
  addSeparator();
  addWidget(new QLabel(tr(" Level "), this));
  const QString levelTexts[] = { tr("Raw"), tr("1"), tr("2"), tr("3") };
  const QList<QAction*> levels = brush_->levelActions();
  for (int l = 0; l < levels.size() && l < 4; ++l)
  {
    levels[l]->setIconText(levelTexts[l]);
    addAction(levels[l]);
  }
  addSeparator();
  addWidget(new QLabel(tr(" Mode "), this));
  circle_ = new QAction(tr("Circle"), this);
  circle_->setObjectName("actionBrushCircle");
  circle_->setCheckable(true);
  circle_->setToolTip(
    tr("Paint with the circle (%1 toggles the lasso)").arg(keyOf(brush_->lassoAction())));
  connect(circle_, &QAction::triggered, this, [this] { brush_->setLassoMode(false); refresh(); });
  addAction(circle_);
  brush_->lassoAction()->setIconText(tr("Lasso"));
  addAction(brush_->lassoAction());
  brush_->seeThroughAction()->setIconText(tr("See-through"));
  addAction(brush_->seeThroughAction());
  filter_ = new QComboBox(this);
  filter_->setObjectName("brushFilter");
  filter_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  addWidget(filter_);
  connect(filter_,
          QOverload<int>::of(&QComboBox::activated),
          this,
          [this](int row)
          {
            const QList<QAction*> filters = brush_->filterActions();
            if (row >= 0 && row < filters.size())
              filters[row]->trigger();
          });
  addSeparator();
  addWidget(new QLabel(tr(" Radius "), this));
  radius_ = new QSpinBox(this);
  radius_->setObjectName("brushRadius");
  radius_->setRange(2, 400);
  radius_->setSuffix(tr(" px"));
  radius_->setToolTip(tr("Brush radius in pixels ([ and ], or Ctrl+wheel over the view)"));
  connect(radius_,
          QOverload<int>::of(&QSpinBox::valueChanged),
          this,
          [this](int value)
          {
            if (std::lround(brush_->status().radius) != value)
              brush_->setRadius(value);
          });
  addWidget(radius_);
  connect(brush_, &BrushTool::stateChanged, this, &BrushBar::refresh);
  connect(brush_, &BrushTool::actionsChanged, this, &BrushBar::rebuildFilters);
  rebuildFilters();
}

void BrushBar::rebuildFilters()
{
  const QSignalBlocker block(filter_);
  filter_->clear();
  for (QAction* a : brush_->filterActions())
  {
    QString text = a->text().remove('&');
    filter_->addItem(text);
    filter_->setItemData(filter_->count() - 1, a->toolTip(), Qt::ToolTipRole);
  }
  filter_->setToolTip(tr("Which points the brush may repaint (Ctrl+Alt+A any, Ctrl+Alt+1.. only "
                         "that class)"));
  refresh();
}

void BrushBar::refresh()
{
  const BrushStatus s = brush_->status();
  {
    const QSignalBlocker block(circle_);
    circle_->setChecked(!s.lasso);
  }
  {
    const QSignalBlocker block(radius_);
    radius_->setValue(static_cast<int>(std::lround(s.radius)));
  }
  const QList<QAction*> filters = brush_->filterActions();
  for (int row = 0; row < filters.size(); ++row)
    if (filters[row]->isChecked() && filter_->currentIndex() != row)
    {
      const QSignalBlocker block(filter_);
      filter_->setCurrentIndex(row);
    }
}

} // namespace trestle::widgets
