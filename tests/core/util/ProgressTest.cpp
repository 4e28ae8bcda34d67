#include "core/util/Error.h"
#include "core/util/Progress.h"

#include <gtest/gtest.h>

using namespace trestle;

namespace
{
struct Recorder : CancellableProgress
{
  double last = -1;
  std::string stage;
  void update(double f) override { last = f; }
  void setStage(const std::string& s) override { stage = s; }
};
} // namespace

TEST(Progress, SpanMapsOntoItsShareOfTheParent)
{
  Recorder r;
  ProgressSpan second(&r, 0.5, 1.0);
  second.update(0.5);
  EXPECT_DOUBLE_EQ(r.last, 0.75);
  second.update(2.0); // clamped
  EXPECT_DOUBLE_EQ(r.last, 1.0);
  second.setStage("write");
  EXPECT_EQ(r.stage, "write");
}

TEST(Progress, CancelReachesThroughSpansAsAnException)
{
  Recorder r;
  ProgressSpan inner(&r, 0, 0.1);
  EXPECT_NO_THROW(reportProgress(&inner, 0.5));
  r.requestCancel();
  EXPECT_TRUE(inner.isCancelRequested());
  EXPECT_THROW(reportProgress(&inner, 0.6), Cancelled);
  EXPECT_THROW(throwIfCancelled(&r), Cancelled);
  EXPECT_NO_THROW(throwIfCancelled(nullptr));
}
