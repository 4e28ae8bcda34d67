#include "widgets/BrushOverlay.h"

#include <QPainter>
#include <QPainterPath>

namespace trestle::widgets
{

BrushOverlay::BrushOverlay(QWidget* parent)
  : QWidget(parent)
{
  setAttribute(Qt::WA_TransparentForMouseEvents);
  setAttribute(Qt::WA_NoSystemBackground);
  setAttribute(Qt::WA_TranslucentBackground);
  setFocusPolicy(Qt::NoFocus);
}

void BrushOverlay::setCursorPosition(std::optional<QPointF> position)
{
  if (position == cursor_)
    return;
  cursor_ = position;
  update();
}

void BrushOverlay::setRadius(double radius)
{
  radius_ = radius;
  update();
}

void BrushOverlay::setColor(const QColor& color)
{
  color_ = color;
  update();
}

void BrushOverlay::setLasso(bool lasso)
{
  lasso_ = lasso;
  update();
}

void BrushOverlay::setLassoPath(QVector<QPointF> path)
{
  path_ = std::move(path);
  update();
}

void BrushOverlay::appendLassoPoint(const QPointF& point)
{
  path_.push_back(point);
  update();
}

void BrushOverlay::setHighlight(QVector<QPointF> dots)
{
  if (dots.isEmpty() && highlight_.isEmpty())
    return;
  highlight_ = std::move(dots);
  update();
}

void BrushOverlay::paintEvent(QPaintEvent*)
{
  QPainter painter(this);
  if (!highlight_.isEmpty())
  {
    painter.setPen(QPen(QColor(255, 255, 255, 170), 2.0));
    painter.drawPoints(highlight_.constData(), highlight_.size());
  }
  painter.setRenderHint(QPainter::Antialiasing);
  if (path_.size() > 1)
  {
    QPainterPath outline;
    outline.addPolygon(QPolygonF(path_));
    outline.closeSubpath();
    painter.fillPath(outline, QColor(color_.red(), color_.green(), color_.blue(), 50));
    painter.setPen(QPen(color_, 1.5));
    painter.drawPath(outline);
  }
  if (!cursor_)
    return;
  // A dark halo under the coloured ring keeps it readable on light and dark points alike.
  if (lasso_)
  {
    painter.setPen(QPen(color_, 1.5));
    painter.drawLine(*cursor_ - QPointF(6, 0), *cursor_ + QPointF(6, 0));
    painter.drawLine(*cursor_ - QPointF(0, 6), *cursor_ + QPointF(0, 6));
    return;
  }
  painter.setPen(QPen(QColor(0, 0, 0, 160), 3.0));
  painter.drawEllipse(*cursor_, radius_, radius_);
  painter.setPen(QPen(color_, 1.5));
  painter.drawEllipse(*cursor_, radius_, radius_);
}

} // namespace trestle::widgets
