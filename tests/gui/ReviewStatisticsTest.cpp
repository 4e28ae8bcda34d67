// ReviewStatistics kept edit by edit must equal a full recount after any mix of paints, undos and
// redos, and its IoU must be Eq. 5's; UncertaintyQueue hands out superpoints least confident
// first, each once.

#include "ReviewStatistics.h"

#include "UncertaintyQueue.h"
#include "core/cloud/ClassSchema.h"
#include "core/eval/ConfusionMatrix.h"
#include "core/labels/LabelHistory.h"

#include <gtest/gtest.h>
#include <random>

namespace trestle::gui
{
namespace
{

void expectSame(const ReviewStatistics& a, const ReviewStatistics& b)
{
  ASSERT_EQ(a.classCount(), b.classCount());
  for (std::size_t t = 0; t <= a.classCount(); ++t)
  {
    for (std::size_t p = 0; p <= a.classCount(); ++p)
      EXPECT_EQ(a.count(t, p), b.count(t, p)) << t << "," << p;
    EXPECT_EQ(a.changed(t), b.changed(t)) << t;
  }
}

TEST(ReviewStatistics, IncrementalCountsEqualARecountAfterRandomEdits)
{
  const ClassSchema& schema = ClassSchema::bridge4();
  constexpr std::size_t n = 5000;
  std::mt19937 random(7);
  std::vector<std::uint8_t> labels(n), prediction(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    labels[i] = random() % 10 == 0 ? kUnlabelled : static_cast<std::uint8_t>(random() % 4);
    prediction[i] = random() % 50 == 0 ? 9 : static_cast<std::uint8_t>(random() % 4);
  }
  const std::vector<std::uint8_t> base = labels;
  ReviewStatistics live(schema);
  live.reset(labels.data(), prediction.data(), base.data(), n);
  LabelHistory history(labels.data(), n);
  history.setObserver([&](LabelHistory::Event event, const LabelEdit& edit)
                      { live.apply(event, edit, prediction.data(), base.data()); });
  for (int step = 0; step < 300; ++step)
  {
    const int action = static_cast<int>(random() % 5);
    if (action == 0)
      history.undo();
    else if (action == 1)
      history.redo();
    else
    {
      std::vector<std::uint32_t> points(1 + random() % 200);
      for (auto& p : points)
        p = static_cast<std::uint32_t>(random() % n);
      const std::uint8_t cls =
        random() % 6 == 0 ? kUnlabelled : static_cast<std::uint8_t>(random() % 4);
      history.paint(points, cls, 0);
    }
  }
  ReviewStatistics recount(schema);
  recount.reset(labels.data(), prediction.data(), base.data(), n);
  expectSame(live, recount);
  EXPECT_GT(live.changedTotal(), 0u);

  // IoU as core/eval defines it.
  ConfusionMatrix matrix(schema);
  matrix.add(labels.data(), prediction.data(), n);
  for (std::size_t c = 0; c < 4; ++c)
  {
    std::uint64_t tp = matrix.count(c, c), fp = 0, fn = matrix.invalidPredictions(c);
    for (std::size_t k = 0; k < 4; ++k)
      if (k != c)
      {
        fp += matrix.count(k, c);
        fn += matrix.count(c, k);
      }
    ASSERT_TRUE(live.iou(c).has_value());
    EXPECT_NEAR(*live.iou(c), static_cast<double>(tp) / (tp + fp + fn), 1e-12);
  }
}

TEST(ReviewStatistics, WithoutPredictionOnlyChangesAreCounted)
{
  std::vector<std::uint8_t> labels{ 0, 1, 2, 3, 255 };
  const std::vector<std::uint8_t> base = labels;
  ReviewStatistics stats(ClassSchema::bridge4());
  stats.reset(labels.data(), nullptr, base.data(), labels.size());
  LabelHistory history(labels.data(), labels.size());
  history.setObserver([&](LabelHistory::Event e, const LabelEdit& edit)
                      { stats.apply(e, edit, nullptr, base.data()); });
  history.paint({ 0, 1, 4 }, 2, 0);
  EXPECT_FALSE(stats.hasPrediction());
  EXPECT_FALSE(stats.iou(0).has_value());
  EXPECT_EQ(stats.changed(2), 3u) << "points 0, 1 and 4 are now class 2, none was before";
  EXPECT_EQ(stats.changedTotal(), 3u);
  history.undo();
  EXPECT_EQ(stats.changedTotal(), 0u);
}

TEST(UncertaintyQueue, LeastConfidentFirstEachOnceSkippingReviewed)
{
  UncertaintyQueue queue;
  queue.reset({ 0.9f, 0.2f, 0.5f, 0.2f, 0.7f });
  queue.markReviewed(3);
  EXPECT_EQ(queue.next(), std::optional<std::uint32_t>(1));
  EXPECT_EQ(queue.next(), std::optional<std::uint32_t>(2)) << "3 (0.2) was reviewed already";
  EXPECT_EQ(queue.next(), std::optional<std::uint32_t>(4));
  EXPECT_EQ(queue.next(), std::optional<std::uint32_t>(0));
  EXPECT_EQ(queue.next(), std::nullopt);
  EXPECT_EQ(queue.reviewedCount(), 5u);
}

TEST(UncertaintyQueue, UpcomingListsWhatNextWouldGiveWithoutTakingIt)
{
  UncertaintyQueue queue;
  queue.reset({ 0.9f, 0.2f, 0.5f, 0.1f, 0.7f });
  queue.markReviewed(1);
  EXPECT_EQ(queue.upcoming(3), (std::vector<std::uint32_t>{ 3, 2, 4 }));
  EXPECT_EQ(queue.reviewedCount(), 1u);
  EXPECT_EQ(queue.next(), std::optional<std::uint32_t>(3));
  EXPECT_EQ(queue.upcoming(10), (std::vector<std::uint32_t>{ 2, 4, 0 }));
}

} // namespace
} // namespace trestle::gui
