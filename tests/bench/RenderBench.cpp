// trestle-bench render: is drawing cost bounded by the point budget? Frame time of interactive
// (budget) frames with a large and a small cloud loaded, same budget and window; the full-cloud
// still frame; and the CPU time from a camera event (a mouse move through VTK's interactor) to the
// draw call. Needs an X display (Xvfb in CI: software GL, so the frame times are llvmpipe's);
// without one it prints a skipped line and succeeds.

#include "BenchCommand.h"
#include "BenchUtil.h"

#include "tests/gui/SyntheticBridge.h"
#include "widgets/CloudView.h"

#include <QApplication>
#include <QMouseEvent>
#include <QWindow>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <numeric>
#include <random>

namespace trestle::bench
{
namespace
{
using Clock = std::chrono::steady_clock;

double ms(Clock::duration d)
{
  return std::chrono::duration<double, std::milli>(d).count();
}

struct FrameFigures
{
  double interactiveMs = 0;
  double eventToDrawMs = 0;
  double stillMs = 0;
  std::size_t drawnInteractive = 0;
};

struct RecolorFigures
{
  double cpuMs = 0;
  double uploadMiB = 0;
};

class RenderBench final : public BenchCommand
{
public:
  void setup(CLI::App& app) override
  {
    app.add_option("--width", width_, "Window width in pixels");
    app.add_option("--height", height_, "Window height in pixels");
    app.add_option("--budget", budget_, "Point budget (default: the smaller cloud's size)");
    app.add_flag("--no-edl", noEyeDome_, "Draw without eye-dome lighting");
    app.add_option("--point-size", pointSize_, "Point size in pixels (the GUI's default is 2)");
  }

  int run(const BenchContext& context) override
  {
    if (!std::getenv("DISPLAY"))
    {
      std::printf("render: skipped (no X display; run under xvfb-run)\n");
      return 0;
    }
    const std::size_t small = context.quick ? 200'000 : 1'000'000;
    const std::size_t large = context.quick ? 2'000'000 : 20'000'000;
    const std::size_t budget = budget_ ? budget_ : small;
    const int frames = std::max(context.repeats, 5);

    static int argc = 1;
    static char name[] = "trestle-bench";
    static char* argv[] = { name, nullptr };
    std::unique_ptr<QApplication> app;
    if (!qApp)
    {
      widgets::CloudView::installSurfaceFormat();
      app = std::make_unique<QApplication>(argc, argv);
    }
    widgets::CloudView view;
    view.resize(width_, height_);
    view.show();
    const auto shown = Clock::now();
    while (!(view.windowHandle() && view.windowHandle()->isExposed()) &&
      Clock::now() - shown < std::chrono::seconds(10))
      QApplication::processEvents(QEventLoop::AllEvents, 50);
    if (!view.windowHandle() || !view.windowHandle()->isExposed())
    {
      std::fprintf(stderr, "render: the window was never exposed\n");
      return 1;
    }
    view.setPointBudget(budget);
    view.setEyeDomeLighting(!noEyeDome_);
    view.setPointSize(pointSize_);
    // Nothing may draw the whole cloud behind the benchmark's back between frames.
    view.setRestDelay(std::chrono::hours(1));

    // Warm-up: llvmpipe compiles each shader and state combination on first use.
    measure(view, small / 4, 2, 1);
    const FrameFigures smallFigures = measure(view, small, frames, 1);
    const FrameFigures largeFigures = measure(view, large, frames, context.quick ? 3 : 2);
    std::printf("# render: %s, window %dx%d, budget %zu points, point size %g, "
                "eye-dome lighting %s\n",
      qPrintable(view.graphicsDescription()), width_, height_, budget, pointSize_,
      noEyeDome_ ? "off" : "on");
    const std::string s = label(small);
    const std::string l = label(large);
    report("render_budget_points", static_cast<double>(budget), "points");
    report("render_xvfb_interactive_frame_" + s, smallFigures.interactiveMs, "ms");
    report("render_xvfb_interactive_frame_" + l, largeFigures.interactiveMs, "ms");
    report("render_interactive_ratio_" + l + "_vs_" + s,
      largeFigures.interactiveMs / smallFigures.interactiveMs, "x");
    report("render_xvfb_still_frame_" + s, smallFigures.stillMs, "ms");
    report("render_xvfb_still_frame_" + l, largeFigures.stillMs, "ms");
    report("render_event_to_draw_cpu_" + s, smallFigures.eventToDrawMs, "ms");
    report("render_event_to_draw_cpu_" + l, largeFigures.eventToDrawMs, "ms");
    report("render_recolor_100k_scattered_cpu_" + l, scattered_.cpuMs, "ms");
    report("render_recolor_100k_scattered_upload_" + l, scattered_.uploadMiB, "MiB");
    report("render_recolor_100k_in_runs_cpu_" + l, runs_.cpuMs, "ms");
    report("render_recolor_100k_in_runs_upload_" + l, runs_.uploadMiB, "MiB");
    report("render_peak_rss_" + l, static_cast<double>(peakRssBytes()) / (1 << 20), "MiB");
    const bool bounded = largeFigures.drawnInteractive == budget;
    if (!bounded)
      std::fprintf(stderr, "render: an interactive frame drew %zu points, not the budget %zu\n",
        largeFigures.drawnInteractive, budget);
    return bounded ? 0 : 1;
  }

private:
  static std::string label(std::size_t n)
  {
    char text[32];
    if (n % 1'000'000 == 0)
      std::snprintf(text, sizeof text, "%zuM", n / 1'000'000);
    else
      std::snprintf(text, sizeof text, "%.1fM", static_cast<double>(n) / 1e6);
    return text;
  }

  FrameFigures measure(widgets::CloudView& view, std::size_t points, int frames, int stillFrames)
  {
    view.clearCloud();
    view.setCloud(std::make_shared<PointCloud>(testing::makeSyntheticBridge(points, 11)));
    view.finishDrawing(); // setCloud drew the first (uploading) frame

    // Rotate with the left button held, as a user does: each mouse move goes through Qt, VTK's
    // interactor and the trackball style to a render of the budget.
    QWidget* target = view.renderWidget();
    const QPoint start(target->width() / 2, target->height() / 2);
    auto send = [&](QEvent::Type type, QPoint at, Qt::MouseButtons buttons) {
      QMouseEvent event(type, at, target->mapToGlobal(at), Qt::LeftButton, buttons, Qt::NoModifier);
      QApplication::sendEvent(target, &event);
    };
    send(QEvent::MouseButtonPress, start, Qt::LeftButton);
    std::vector<double> frameMs;
    std::vector<double> eventMs;
    FrameFigures figures;
    for (int f = 0; f < frames + 1; ++f)
    {
      const QPoint at = start + QPoint(6 * (f + 1), 2 * (f + 1));
      const auto t0 = Clock::now();
      send(QEvent::MouseMove, at, Qt::LeftButton);
      const auto issued = view.lastDrawIssued();
      view.finishDrawing();
      const auto t1 = Clock::now();
      if (f == 0)
        continue; // the first budget frame uploads the budget's index buffer
      frameMs.push_back(ms(t1 - t0));
      eventMs.push_back(ms(issued - t0));
      figures.drawnInteractive = view.lastDrawnPointCount();
    }
    send(QEvent::MouseButtonRelease, start, Qt::NoButton);
    figures.interactiveMs = median(frameMs);
    figures.eventToDrawMs = median(eventMs);

    std::vector<double> stillMs;
    for (int f = 0; f < stillFrames; ++f)
      stillMs.push_back(1000.0 * timeSeconds([&] { view.renderFrame(false); }));
    figures.stillMs = median(stillMs);

    // What a brush stroke costs before its frame: recolour 100 k points whose labels changed
    // and issue the budget frame with the changed colour blocks uploaded. Scattered points
    // (worst case: every upload block dirty) and ten runs of 10 k neighbours in file order
    // (a superpoint of a scan is mostly a few runs).
    std::vector<std::uint32_t> scattered(100'000);
    std::mt19937 random(5);
    for (auto& i : scattered)
      i = static_cast<std::uint32_t>(random() % points);
    std::sort(scattered.begin(), scattered.end());
    std::vector<std::uint32_t> runs;
    for (int r = 0; r < 10; ++r)
    {
      const std::size_t first = (points / 10) * r + 777;
      for (std::size_t i = first; i < first + 10'000 && i < points; ++i)
        runs.push_back(static_cast<std::uint32_t>(i));
    }
    auto recolor = [&](const std::vector<std::uint32_t>& touched, RecolorFigures& out) {
      view.finishDrawing();
      const auto t0 = Clock::now();
      view.updateColors(touched.data(), touched.size());
      out.cpuMs = ms(view.lastDrawIssued() - t0);
      out.uploadMiB = static_cast<double>(view.lastColorUploadBytes()) / (1 << 20);
      view.finishDrawing();
    };
    recolor(scattered, scattered_);
    recolor(runs, runs_);
    return figures;
  }

  int width_ = 1280;
  int height_ = 800;
  std::size_t budget_ = 0;
  bool noEyeDome_ = false;
  double pointSize_ = 2.0;
  RecolorFigures scattered_;
  RecolorFigures runs_;
};

} // namespace

TRESTLE_REGISTER_BENCH(RenderBench, "render", 30,
  "Frame time with a large vs a small cloud under the same point budget (needs a display)");

} // namespace trestle::bench
