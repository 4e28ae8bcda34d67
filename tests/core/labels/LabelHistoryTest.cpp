#include "core/labels/LabelHistory.h"

#include <gtest/gtest.h>
#include <numeric>

using namespace trestle;

namespace
{
std::vector<std::uint8_t> labelsOf(std::initializer_list<int> v)
{
  return std::vector<std::uint8_t>(v.begin(), v.end());
}
} // namespace

TEST(LabelHistory, PaintChangesOnlyPointsOfAnotherClassAndRecordsThem)
{
  auto labels = labelsOf({ 0, 0, 1, 2, 255 });
  LabelHistory h(labels.data(), labels.size());
  const LabelEdit* e = h.paint({ 4, 2, 1, 1, 3 }, 1, 1);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->points, (std::vector<std::uint32_t>{ 1, 3, 4 })); // 2 was already 1
  EXPECT_EQ(e->previous, labelsOf({ 0, 2, 255 }));
  EXPECT_EQ(labels, labelsOf({ 0, 1, 1, 1, 1 }));
  EXPECT_EQ(e->level, 1);
  EXPECT_EQ(e->id, 1u);
}

TEST(LabelHistory, PaintThatChangesNothingMakesNoHistoryEntry)
{
  auto labels = labelsOf({ 3, 3 });
  LabelHistory h(labels.data(), labels.size());
  EXPECT_EQ(h.paint({ 0, 1 }, 3, 0), nullptr);
  EXPECT_FALSE(h.canUndo());
}

TEST(LabelHistory, OnlyFromFilterRepaintsOneClass)
{
  auto labels = labelsOf({ 0, 1, 2, 1 });
  LabelHistory h(labels.data(), labels.size());
  h.paint({ 0, 1, 2, 3 }, 3, 0, std::uint8_t{ 1 });
  EXPECT_EQ(labels, labelsOf({ 0, 3, 2, 3 }));
}

TEST(LabelHistory, UndoRedoRestoreExactlyAndNewPaintDropsRedo)
{
  std::vector<std::uint8_t> labels(1000);
  for (std::size_t i = 0; i < labels.size(); ++i)
    labels[i] = static_cast<std::uint8_t>(i % 4);
  const auto original = labels;
  LabelHistory h(labels.data(), labels.size());
  std::vector<std::uint32_t> all(1000);
  std::iota(all.begin(), all.end(), 0u);
  h.paint(all, 2, 3);
  std::vector<std::uint32_t> some{ 5, 6, 7 };
  h.paint(some, 0, 0);
  const auto afterTwo = labels;
  ASSERT_TRUE(h.undo());
  ASSERT_TRUE(h.undo());
  EXPECT_EQ(labels, original);
  EXPECT_EQ(h.undo(), nullptr);
  ASSERT_TRUE(h.redo());
  ASSERT_TRUE(h.redo());
  EXPECT_EQ(labels, afterTwo);
  EXPECT_EQ(h.redo(), nullptr);
  h.undo();
  h.paint({ 9 }, 1, 0);
  EXPECT_FALSE(h.canRedo());
  EXPECT_EQ(h.edits().size(), 2u);
  EXPECT_EQ(h.edits().back().id, 3u); // ids never reused
}

TEST(LabelHistory, ObserverHearsEveryEvent)
{
  auto labels = labelsOf({ 0, 0 });
  LabelHistory h(labels.data(), labels.size());
  std::vector<LabelHistory::Event> events;
  h.setObserver([&](LabelHistory::Event ev, const LabelEdit&) { events.push_back(ev); });
  h.paint({ 0 }, 1, 0);
  h.undo();
  h.redo();
  EXPECT_EQ(events,
    (std::vector<LabelHistory::Event>{ LabelHistory::Event::Applied, LabelHistory::Event::Undone,
      LabelHistory::Event::Redone }));
}

TEST(LabelHistory, OutOfRangePointIsRefusedAndChangesNothing)
{
  auto labels = labelsOf({ 0, 0 });
  LabelHistory h(labels.data(), labels.size());
  EXPECT_THROW(h.paint({ 0, 7 }, 1, 0), std::out_of_range);
  EXPECT_EQ(labels, labelsOf({ 0, 0 }));
  EXPECT_FALSE(h.canUndo());
}
