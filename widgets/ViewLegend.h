#pragma once
// The legend over the 3D view: what the colours of the current mode mean. Class and prediction
// modes list the schema's classes with their swatches (hidden ones marked), the error mode its
// two colours, ramp modes (elevation, intensity, confidence, height, features) a colour bar with
// the values at its ends. RGB and superpoint colours need no key: the legend hides. A
// transparent child of the render widget that lets the mouse through; it repaints only when the
// mode, the schema or the hidden classes change.

#include "widgets/ColorMode.h"

#include <QColor>
#include <QString>
#include <QVector>
#include <QWidget>
#include <array>
#include <cstdint>

namespace trestle
{
class ClassSchema;
}

namespace trestle::widgets
{

class PointColorizer;

class ViewLegend : public QWidget
{
  Q_OBJECT

public:
  explicit ViewLegend(QWidget* parent);

  /// Shows the key of `mode` as the colorizer colours it; `originZ` turns local elevations into
  /// the world heights the legend prints.
  void show(const PointColorizer& colorizer,
            ColorMode mode,
            const trestle::ClassSchema& schema,
            double originZ);
  void clear();

  /// The title and the entries' texts, in order (for tests).
  QString title() const { return title_; }
  QStringList entryTexts() const;

protected:
  void paintEvent(QPaintEvent* event) override;

private:
  struct Entry
  {
    QColor color;
    QString text;
    bool hidden = false;
  };
  void fit();

  QString title_;
  QVector<Entry> entries_;
  QVector<QColor> ramp_; ///< a colour bar, low to high (empty: none)
  QString rampLow_, rampHigh_;
};

} // namespace trestle::widgets
