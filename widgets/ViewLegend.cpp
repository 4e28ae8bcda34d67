#include "widgets/ViewLegend.h"

#include "core/cloud/ClassSchema.h"
#include "core/cloud/PointCloud.h"
#include "translations/ClassNameTranslation.h"
#include "widgets/PointColorizer.h"

#include <QLocale>
#include <QPainter>

namespace trestle::widgets
{
namespace
{
constexpr int kPad = 8, kSwatch = 12, kRampWidth = 160, kRampHeight = 12;

QColor qcolor(const std::array<std::uint8_t, 3>& c)
{
  return QColor(c[0], c[1], c[2]);
}
} // namespace

ViewLegend::ViewLegend(QWidget* parent)
  : QWidget(parent)
{
  setObjectName("viewLegend");
  setAttribute(Qt::WA_TransparentForMouseEvents);
  setAttribute(Qt::WA_NoSystemBackground);
  QWidget::hide();
}

void ViewLegend::show(const PointColorizer& colorizer,
                      ColorMode mode,
                      const ClassSchema& schema,
                      double originZ)
{
  entries_.clear();
  ramp_.clear();
  rampLow_.clear();
  rampHigh_.clear();
  const QLocale locale;
  auto makeRamp = [&](double lo, double hi, int decimals, const QString& unit)
  {
    for (int i = 0; i < kRampWidth; ++i)
      ramp_ << qcolor(PointColorizer::rampColor(mode, i / double(kRampWidth - 1)));
    rampLow_ = locale.toString(lo, 'f', decimals) + unit;
    rampHigh_ = locale.toString(hi, 'f', decimals) + unit;
  };
  switch (mode)
  {
    case ColorMode::Class:
    case ColorMode::Prediction:
    {
      title_ = mode == ColorMode::Class ? tr("Class") : tr("Prediction");
      const auto& hidden = colorizer.hiddenClasses();
      for (const ClassInfo& c : schema.classes())
        entries_ << Entry{ qcolor(colorizer.classColor(c.id)),
                           QStringLiteral("%1  %2").arg(c.id).arg(translatedClassName(c.name)),
                           hidden[c.id] };
      entries_ << Entry{ qcolor(colorizer.classColor(kUnlabelled)),
                         tr("unlabelled"),
                         hidden[kUnlabelled] };
      break;
    }
    case ColorMode::Error:
      title_ = tr("Error");
      entries_ << Entry{ QColor(237, 41, 31), tr("prediction differs from the label"), false };
      entries_ << Entry{ QColor(115, 120, 128), tr("agrees, or unlabelled"), false };
      break;
    case ColorMode::Confidence:
      title_ = tr("Confidence");
      makeRamp(0, 1, 1, QString());
      rampLow_ = tr("%1 unsure").arg(rampLow_);
      rampHigh_ = tr("%1 sure").arg(rampHigh_);
      break;
    case ColorMode::Elevation:
    {
      title_ = tr("Elevation");
      const auto [lo, hi] = colorizer.elevationRange();
      makeRamp(lo + originZ, hi + originZ, 1, tr(" m"));
      break;
    }
    case ColorMode::Intensity:
    {
      title_ = tr("Intensity");
      const auto [lo, hi] = colorizer.intensityRange();
      makeRamp(lo, hi, 0, QString());
      break;
    }
    case ColorMode::HeightAboveGround:
    {
      title_ = tr("Height above ground");
      const auto [lo, hi] = colorizer.heightRange();
      makeRamp(lo, hi, 1, tr(" m"));
      break;
    }
    case ColorMode::Linearity:
    case ColorMode::Planarity:
    case ColorMode::Scattering:
    case ColorMode::Verticality:
    {
      const QString names[] = { tr("Linearity"), tr("Planarity"), tr("Scattering"),
                                tr("Verticality") };
      title_ = names[static_cast<int>(mode) - static_cast<int>(ColorMode::Linearity)];
      makeRamp(0, 1, 1, QString());
      break;
    }
    case ColorMode::Rgb:
    case ColorMode::Superpoints:
      clear();
      return;
  }
  fit();
  if (isEnabled())
    QWidget::show();
  update();
}

void ViewLegend::clear()
{
  title_.clear();
  entries_.clear();
  ramp_.clear();
  QWidget::hide();
}

QStringList ViewLegend::entryTexts() const
{
  QStringList texts;
  for (const Entry& e : entries_)
    texts << e.text + (e.hidden ? tr(" (hidden)") : QString());
  if (!ramp_.isEmpty())
    texts << rampLow_ << rampHigh_;
  return texts;
}

void ViewLegend::fit()
{
  const QFontMetrics metrics(font());
  QFont bold = font();
  bold.setBold(true);
  const QFontMetrics boldMetrics(bold);
  const int line = std::max(metrics.height(), kSwatch) + 3;
  int width = boldMetrics.horizontalAdvance(title_);
  int height = kPad + boldMetrics.height() + 4;
  for (const QString& text : entryTexts().mid(0, entries_.size()))
    width = std::max(width, kSwatch + 6 + metrics.horizontalAdvance(text));
  height += line * entries_.size();
  if (!ramp_.isEmpty())
  {
    width = std::max({ width,
                       kRampWidth,
                       metrics.horizontalAdvance(rampLow_) + metrics.horizontalAdvance(rampHigh_) +
                         12 });
    height += kRampHeight + 4 + metrics.height();
  }
  resize(width + 2 * kPad, height + kPad);
  // Bottom left of the view, clear of the axes marker on the right.
  if (parentWidget())
    move(10, std::max(10, parentWidget()->height() - this->height() - 10));
}

void ViewLegend::paintEvent(QPaintEvent*)
{
  if (parentWidget() && y() != std::max(10, parentWidget()->height() - height() - 10))
    move(10, std::max(10, parentWidget()->height() - height() - 10));
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setPen(Qt::NoPen);
  painter.setBrush(QColor(20, 22, 28, 200));
  painter.drawRoundedRect(rect().adjusted(0, 0, -1, -1), 6, 6);
  QFont bold = font();
  bold.setBold(true);
  const QFontMetrics metrics(font());
  const QFontMetrics boldMetrics(bold);
  int y = kPad;
  painter.setPen(QColor(240, 240, 240));
  painter.setFont(bold);
  painter.drawText(kPad, y + boldMetrics.ascent(), title_);
  y += boldMetrics.height() + 4;
  painter.setFont(font());
  const int line = std::max(metrics.height(), kSwatch) + 3;
  for (const Entry& e : entries_)
  {
    painter.setPen(QColor(0, 0, 0, 160));
    painter.setBrush(e.hidden ? Qt::NoBrush : QBrush(e.color));
    if (e.hidden)
      painter.setPen(e.color);
    painter.drawRect(kPad, y + (line - kSwatch) / 2, kSwatch, kSwatch);
    painter.setPen(e.hidden ? QColor(140, 140, 140) : QColor(235, 235, 235));
    QString text = e.text;
    if (e.hidden)
      text += tr(" (hidden)");
    painter.drawText(kPad + kSwatch + 6, y + (line + metrics.ascent() - metrics.descent()) / 2, text);
    y += line;
  }
  if (!ramp_.isEmpty())
  {
    const int width = this->width() - 2 * kPad;
    for (int i = 0; i < width; ++i)
    {
      painter.setPen(ramp_[std::min<int>(ramp_.size() - 1, i * ramp_.size() / width)]);
      painter.drawLine(kPad + i, y, kPad + i, y + kRampHeight);
    }
    y += kRampHeight + 4;
    painter.setPen(QColor(235, 235, 235));
    painter.drawText(kPad, y + metrics.ascent(), rampLow_);
    painter.drawText(this->width() - kPad - metrics.horizontalAdvance(rampHigh_),
                     y + metrics.ascent(),
                     rampHigh_);
  }
}

} // namespace trestle::widgets
