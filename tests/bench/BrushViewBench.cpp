// trestle-bench brush, end to end: a BrushTool on a CloudView (1280 x 800, level 1, radius
// 40 px), the camera framing a 30 m stretch of the deck. Each figure starts at a synthesized Qt
// mouse event sent to the render widget and ends when the mapper issues its draw call (CPU side:
// selection, growing to superpoints, label bytes, upload, VTK's render traversal). The software
// rasterizer's time to finish that frame is reported apart (brush.view.frame_software_gl): on a
// GPU it overlaps the next event; under Xvfb (llvmpipe) it dominates and says nothing of the
// brush. The same stroke is timed again with a clip box across the deck
// (brush.view.clip.*, and its median as a ratio of the unclipped one).

#include "BrushViewBench.h"

#include "BenchUtil.h"
#include "core/labels/ClipRegion.h"
#include "core/labels/LabelHistory.h"
#include "widgets/BrushTool.h"
#include "widgets/CloudView.h"

#include <QApplication>
#include <QMouseEvent>
#include <QWindow>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

namespace trestle::bench
{
namespace
{
using Clock = std::chrono::steady_clock;

double ms(Clock::duration d)
{
  return std::chrono::duration<double, std::milli>(d).count();
}

double percentile(std::vector<double> v, double fraction)
{
  if (v.empty())
    return 0;
  std::sort(v.begin(), v.end());
  const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(fraction * v.size()));
  return v[k];
}
} // namespace

int runBrushViewBench(const BenchContext& context,
                      std::shared_ptr<PointCloud> cloud,
                      const Partition& partition,
                      const SuperpointIndex& index,
                      const std::vector<std::uint32_t>& tiles100,
                      const BrushViewOptions& options)
{
  (void)context;
  if (!std::getenv("DISPLAY"))
  {
    std::printf("brush.view: skipped (no X display; run under xvfb-run)\n");
    return 0;
  }
  static int argc = 1;
  static char name[] = "trestle-bench";
  static char* argv[] = { name, nullptr };
  std::unique_ptr<QApplication> app;
  if (!qApp)
  {
    widgets::CloudView::installSurfaceFormat();
    app = std::make_unique<QApplication>(argc, argv);
  }
  int failures = 0;
  {
    widgets::CloudView view;
    view.resize(options.width, options.height);
    view.setRestDelay(std::chrono::hours(1));
    view.setEyeDomeLighting(options.eyeDome);
    view.show();
    const auto shown = Clock::now();
    while (!(view.windowHandle() && view.windowHandle()->isExposed()) &&
           Clock::now() - shown < std::chrono::seconds(10))
      QApplication::processEvents(QEventLoop::AllEvents, 50);
    view.setCloud(cloud);
    view.setPartition(&partition, &index);
    view.finishDrawing();

    // Frame a 30 m stretch of the deck in the middle, seen obliquely.
    const float* xyz = cloud->xyz();
    const double midX =
      0.5 * (cloud->bounds().max[0] + cloud->bounds().min[0]) - cloud->origin()[0];
    std::vector<std::uint32_t> stretch;
    for (std::uint32_t i = 0; i < cloud->size(); i += 97)
      if (std::abs(xyz[3 * std::size_t(i)] - midX) < 15 && xyz[3 * std::size_t(i) + 2] > 4)
        stretch.push_back(i);
    view.setStandardView(widgets::StandardView::Iso);
    view.flyTo(stretch.data(), stretch.size());
    view.finishDrawing();

    LabelHistory history(cloud->labels(), cloud->size());
    widgets::BrushTool tool(&view);
    tool.setTarget(&history, &index);
    tool.setEnabled(true);
    tool.setLevel(1);
    tool.setClass(3);
    tool.setRadius(options.radius);

    QWidget* target = view.renderWidget();
    auto send = [&](QEvent::Type type, QPointF at, Qt::MouseButtons buttons)
    {
      QMouseEvent event(
        type, at, target->mapToGlobal(at.toPoint()), Qt::LeftButton, buttons, Qt::NoModifier);
      QApplication::sendEvent(target, &event);
    };
    const double cx = target->width() / 2.0, cy = target->height() / 2.0;

    // Hover (no button): the superpoint under the cursor, drawn in the overlay, no 3D frame.
    std::vector<double> hoverMs;
    int hoverHits = 0;
    for (int k = 0; k < 9; ++k)
    {
      const auto t0 = Clock::now();
      send(QEvent::MouseMove, QPointF(cx - 100 + 25 * k, cy), Qt::NoButton);
      hoverMs.push_back(ms(Clock::now() - t0));
      hoverHits += tool.status().hoveredSuperpoint.has_value() ? 1 : 0;
    }
    if (hoverHits == 0)
      ++failures; // the deck fills the middle of the window

    // One stroke: press (reads the depth buffer once), then dabs along a line. Run twice in the
    // same window: without clipping, then (after undoing it) with a clip box that cuts through
    // the brushed deck, so the clip's cost is measured against the same strokes.
    std::vector<double> frameMs;
    std::vector<double> uploadBytes;
    std::size_t fewestDrawn = cloud->size();
    struct StrokeFigures
    {
      std::vector<double> eventToDraw;
      double pressMs = 0, releaseMs = 0;
      std::size_t points = 0;
    };
    auto timedEvent = [&](QEvent::Type type, QPointF at, Qt::MouseButtons buttons)
    {
      const std::uint64_t frames = view.frameCount();
      const auto t0 = Clock::now();
      send(type, at, buttons);
      if (view.frameCount() == frames)
        return -1.0;
      const double latency = ms(view.lastDrawIssued() - t0);
      fewestDrawn = std::min(fewestDrawn, view.lastDrawnPointCount());
      uploadBytes.push_back(double(view.lastColorUploadBytes()));
      const auto issued = view.lastDrawIssued();
      view.finishDrawing();
      frameMs.push_back(ms(Clock::now() - issued));
      return latency;
    };
    const QPointF start(cx - 150, cy);
    auto stroke = [&]
    {
      StrokeFigures f;
      const std::size_t before = history.appliedCount();
      f.pressMs = timedEvent(QEvent::MouseButtonPress, start, Qt::LeftButton);
      for (int k = 1; k <= options.dabs; ++k)
      {
        const double latency = timedEvent(
          QEvent::MouseMove, start + QPointF(300.0 * k / options.dabs, 0), Qt::LeftButton);
        if (latency >= 0)
          f.eventToDraw.push_back(latency);
      }
      const auto releaseStart = Clock::now();
      send(QEvent::MouseButtonRelease, start + QPointF(300, 0), Qt::NoButton);
      f.releaseMs = ms(Clock::now() - releaseStart);
      view.finishDrawing();
      f.points = history.appliedCount() > before
                   ? history.edits()[history.appliedCount() - 1].points.size()
                   : 0;
      return f;
    };
    const StrokeFigures plain = stroke();
    const double pressMs = plain.pressMs, releaseMs = plain.releaseMs;
    const std::vector<double>& eventToDraw = plain.eventToDraw;
    const std::size_t strokePoints = plain.points;
    if (strokePoints == 0 || eventToDraw.empty() || fewestDrawn != cloud->size())
      ++failures; // every brush frame draws the whole cloud, not the budget

    // The clip: the framed stretch, its top at the middle of the deck's height band, so the
    // stroke paints the points below and the box's faces cross the brushed superpoints.
    if (history.canUndo())
      tool.undo();
    view.finishDrawing();
    ClipRegion clipBox;
    {
      const auto b = view.localBounds();
      clipBox.shape = ClipRegion::Shape::Box;
      clipBox.boxMin = { midX - 15, b[2], b[4] };
      clipBox.boxMax = { midX + 15, b[3], b[4] + 0.75 * (b[5] - b[4]) };
    }
    view.setClipRegion(clipBox);
    view.finishDrawing();
    const StrokeFigures clipped = stroke();
    if (clipped.points == 0 || clipped.eventToDraw.empty())
      ++failures;
    else
    {
      const LabelEdit& edit = history.edits()[history.appliedCount() - 1];
      for (std::uint32_t p : edit.points)
        if (!clipBox.contains(xyz[3 * std::size_t(p)], xyz[3 * std::size_t(p) + 1],
                              xyz[3 * std::size_t(p) + 2]))
        {
          ++failures; // the clip did not protect the points outside it
          break;
        }
    }
    if (history.canUndo())
      tool.undo();
    view.setClipRegion(ClipRegion());
    view.finishDrawing();

    // Undo of a 100-superpoint level-1 stroke, through the tool (labels, colours, draw).
    const std::vector<std::uint32_t> points = index.expand(1, tiles100);
    std::vector<double> undoMs, redoMs;
    for (int r = 0; r < options.undos; ++r)
    {
      if (!history.paint(points, 1, 1))
      {
        ++failures;
        break;
      }
      view.updateColors(points.data(), points.size());
      view.finishDrawing();
      std::uint64_t frames = view.frameCount();
      auto t0 = Clock::now();
      tool.undo();
      if (view.frameCount() == frames)
        ++failures;
      undoMs.push_back(ms(view.lastDrawIssued() - t0));
      view.finishDrawing();
      frames = view.frameCount();
      t0 = Clock::now();
      tool.redo();
      redoMs.push_back(ms(view.lastDrawIssued() - t0));
      view.finishDrawing();
      tool.undo();
      view.finishDrawing();
    }
    for (std::uint32_t p : points)
      if (cloud->labels()[p] == 1)
      {
        ++failures; // undo left a painted point behind
        break;
      }

    std::printf("# brush.view: %s, window %dx%d, %zu points, eye-dome lighting %s\n",
                qPrintable(view.graphicsDescription()),
                options.width,
                options.height,
                cloud->size(),
                options.eyeDome ? "on" : "off");
    report("brush.view.hover_event", median(hoverMs), "ms");
    report("brush.view.hover_hits", hoverHits, "of 9");
    report("brush.view.stroke_press_to_draw", pressMs, "ms");
    report("brush.view.dab_event_to_draw.median", median(eventToDraw), "ms");
    report("brush.view.dab_event_to_draw.p95", percentile(eventToDraw, 0.95), "ms");
    report("brush.view.dab_event_to_draw.max", percentile(eventToDraw, 1.0), "ms");
    report("brush.view.dabs", double(eventToDraw.size()), "events");
    report("brush.view.dab_frame_points", double(fewestDrawn), "points");
    report("brush.view.dab_upload.median", median(uploadBytes) / 1024.0, "KiB");
    report("brush.view.stroke_release_commit", releaseMs, "ms");
    report("brush.view.clip.dab_event_to_draw.median", median(clipped.eventToDraw), "ms");
    report("brush.view.clip.dab_event_to_draw.p95", percentile(clipped.eventToDraw, 0.95), "ms");
    report("brush.view.clip.dabs", double(clipped.eventToDraw.size()), "events");
    report("brush.view.clip.stroke_points", double(clipped.points), "points");
    report("brush.view.clip.dab_median_ratio",
           median(eventToDraw) > 0 ? median(clipped.eventToDraw) / median(eventToDraw) : 0.0,
           "x unclipped");
    report("brush.view.stroke_points", double(strokePoints), "points");
    report("brush.view.undo_100_level1_event_to_draw.median", median(undoMs), "ms");
    report("brush.view.undo_100_level1_event_to_draw.p95", percentile(undoMs, 0.95), "ms");
    report("brush.view.redo_100_level1_event_to_draw.median", median(redoMs), "ms");
    report("brush.view.undo_100_level1.points", double(points.size()), "points");
    report("brush.view.frame_software_gl.median", median(frameMs), "ms");
    report("brush.view.peak_rss", double(peakRssBytes()) / (1 << 20), "MiB");
  }
  return failures;
}

} // namespace trestle::bench
