// KeyQueue: a press between two frames reaches exactly the next frame.
#include <gtest/gtest.h>

#include "app/ui/key_queue.h"

namespace {

TEST(UiKeyQueue, APressQueuedBetweenFramesIsTappedForOneFrame) {
  sk::ui::KeyQueue keys;
  keys.pressed('B', 0);
  EXPECT_FALSE(keys.tapped('B'));
  keys.begin_frame();
  EXPECT_TRUE(keys.tapped('B'));
  ASSERT_EQ(keys.frame_presses().size(), 1u);
  EXPECT_EQ(keys.frame_presses()[0].key, 'B');
  keys.begin_frame();
  EXPECT_FALSE(keys.tapped('B'));
}

}  // namespace
