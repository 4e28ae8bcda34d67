#include "StrokeScript.h"

#include "AnnotationDocument.h"
#include "MainWindow.h"
#include "ProjectController.h"
#include "core/cloud/PointCloud.h"
#include "core/labels/SuperpointIndex.h"

#include <QTimer>
#include <cstdio>

namespace trestle::gui
{

StrokeScript::StrokeScript(MainWindow* window, int strokes, int intervalMs)
  : QObject(window)
  , window_(window)
  , remaining_(strokes)
  , timer_(new QTimer(this))
{
  timer_->setInterval(intervalMs);
  connect(timer_, &QTimer::timeout, this, &StrokeScript::paintNext);
  connect(window_,
          &MainWindow::jobFinished,
          this,
          [this](const QString&, bool succeeded)
          {
            if (succeeded && window_->projectController()->hasProject() && !timer_->isActive() &&
                remaining_ > 0)
            {
              std::printf("ready\n");
              std::fflush(stdout);
              timer_->start();
            }
          });
}

void StrokeScript::paintNext()
{
  AnnotationDocument* document = window_->document();
  if (remaining_ <= 0 || !document->hasCloud())
  {
    timer_->stop();
    std::printf("done\n");
    std::fflush(stdout);
    return;
  }
  const auto& index = document->index();
  const int level = index ? 1 : 0;
  const std::uint32_t count =
    index ? index->superpointCount(1) : static_cast<std::uint32_t>(document->cloud()->size());
  const std::uint32_t target = static_cast<std::uint32_t>((done_ * 7919ull) % count);
  // A class the target does not have yet, so every stroke changes something.
  const std::uint32_t probe = index ? *index->pointsOf(1, target).begin() : target;
  const std::uint8_t newClass =
    static_cast<std::uint8_t>((document->cloud()->labels()[probe] + 1 + done_ % 3) % 4);
  const LabelEdit* edit = document->paintSuperpoints(level, { target }, newClass);
  ++done_;
  --remaining_;
  if (edit)
  {
    std::printf("committed %llu %zu %.3f\n",
                static_cast<unsigned long long>(edit->id),
                edit->points.size(),
                window_->projectController()->lastJournalMilliseconds());
    std::fflush(stdout);
  }
}

} // namespace trestle::gui
