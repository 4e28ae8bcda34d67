#pragma once
// The annotator's toolbars over a CloudView and its BrushTool:
//
// ClassPalette: one button per schema class (colour swatch, key, name, live point count) and one
// for unlabelled. Click paints with that class (and turns the brush on), Shift+click hides or
// shows the class, Ctrl+click shows it alone (again: every class). The keys stay the brush's and
// ClassVisibilityActions' (1..9 / 0, Shift+F1.., Ctrl+Shift+F1..); the tooltips name them.
//
// BrushBar: the brush on/off, its level (raw points, superpoint levels 1..3), its mode (circle,
// lasso, see-through, repaint-only filter) and radius as visible controls, each on the brush's
// own action or kept in step with BrushTool::stateChanged, so keys and buttons always agree.
//
// Counts: recount() once per cloud (one pass over the labels), then applyEdit moves the points of
// each edit between classes (O(points in the edit)). GUI thread only.

#include "core/labels/LabelEdit.h"

#include <QToolBar>
#include <QToolButton>
#include <array>
#include <cstdint>
#include <vector>

class QButtonGroup;
class QComboBox;
class QSpinBox;
class QBoxLayout;

namespace trestle
{
class ClassSchema;
}

namespace trestle::widgets
{

class BrushTool;
class ClassVisibilityActions;
class CloudView;

/// A tool button that remembers the keyboard modifiers of the click that triggered it.
class PaletteButton : public QToolButton
{
  Q_OBJECT

public:
  using QToolButton::QToolButton;
  Qt::KeyboardModifiers clickModifiers() const { return modifiers_; }

protected:
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

private:
  Qt::KeyboardModifiers modifiers_;
};

class ClassPalette : public QToolBar
{
  Q_OBJECT

public:
  ClassPalette(CloudView* view,
               BrushTool* brush,
               ClassVisibilityActions* visibility,
               QWidget* parent = nullptr);

  /// Rebuilds the buttons (bridge4 at first).
  void setSchema(const trestle::ClassSchema& schema);
  /// Counts the labels of the cloud shown (zero without one).
  void recount();
  /// Moves the points of `edit` between the counts: forward after it was applied or redone,
  /// backward after it was undone.
  void applyEdit(const trestle::LabelEdit& edit, bool forward);

  std::uint64_t count(std::uint8_t classId) const { return counts_[classId]; }
  /// The button of a class id (kUnlabelled for unlabelled); null when the schema lacks it.
  PaletteButton* button(std::uint8_t classId) const;

public Q_SLOTS:
  /// Re-reads the brush's class and the view's hidden classes into the buttons.
  void refresh();

private:
  void activate(std::uint8_t classId, Qt::KeyboardModifiers modifiers);
  void updateTexts();
  void updateDirection(Qt::Orientation orientation);

  CloudView* view_;
  BrushTool* brush_;
  ClassVisibilityActions* visibility_;
  QWidget* body_ = nullptr;
  QBoxLayout* layout_ = nullptr;
  QButtonGroup* group_ = nullptr;
  std::vector<std::pair<std::uint8_t, PaletteButton*>> buttons_;
  std::vector<QString> names_; ///< translated, one per button
  std::vector<QString> keys_;  ///< the paint key, one per button
  std::array<std::uint64_t, 256> counts_{};
};

class BrushBar : public QToolBar
{
  Q_OBJECT

public:
  BrushBar(BrushTool* brush, QWidget* parent = nullptr);

  QSpinBox* radiusBox() const { return radius_; }
  QComboBox* filterBox() const { return filter_; }
  /// The circle button (the brush's lasso action unchecked).
  QAction* circleAction() const { return circle_; }

public Q_SLOTS:
  void refresh();
  /// Refills the repaint-only choices after BrushTool::setSchema.
  void rebuildFilters();

private:
  BrushTool* brush_;
  QAction* circle_ = nullptr;
  QSpinBox* radius_ = nullptr;
  QComboBox* filter_ = nullptr;
};

} // namespace trestle::widgets
