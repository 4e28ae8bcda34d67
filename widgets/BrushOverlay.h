#pragma once
// The brush's cursor, drawn over the 3D view in screen space: the circle at the brush radius in
// the class colour, the lasso outline while one is drawn, and the hovered superpoint as dots.
// A transparent child of the render widget that lets every mouse event through; repainting it
// composes the last 3D frame again instead of drawing the cloud.

#include <QColor>
#include <QPointF>
#include <QVector>
#include <QWidget>
#include <optional>

namespace trestle::widgets
{

class BrushOverlay : public QWidget
{
  Q_OBJECT

public:
  explicit BrushOverlay(QWidget* parent);

  /// Widget coordinates; nullopt hides the circle (the cursor left the view).
  void setCursorPosition(std::optional<QPointF> position);
  void setRadius(double radius);
  void setColor(const QColor& color);
  /// Lasso mode shows a small cross instead of the circle.
  void setLasso(bool lasso);
  void setLassoPath(QVector<QPointF> path);
  void appendLassoPoint(const QPointF& point);
  /// Points of the hovered superpoint, widget coordinates (empty: none).
  void setHighlight(QVector<QPointF> dots);

  std::optional<QPointF> cursorPosition() const { return cursor_; }
  double radius() const { return radius_; }

protected:
  void paintEvent(QPaintEvent* event) override;

private:
  std::optional<QPointF> cursor_;
  double radius_ = 30;
  QColor color_{ 255, 255, 255 };
  bool lasso_ = false;
  QVector<QPointF> path_;
  QVector<QPointF> highlight_;
};

} // namespace trestle::widgets
