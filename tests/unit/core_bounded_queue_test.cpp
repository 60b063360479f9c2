// core/bounded_queue: first in first out between two threads; close() lets the consumer
// drain what is queued, abort() drops it; a full queue blocks the producer and an empty one
// the consumer, and the time each spent blocked is summed.
#include <gtest/gtest.h>

#include <chrono>
#include <optional>
#include <thread>

#include "core/bounded_queue.hpp"

namespace mg {
namespace {

TEST(BoundedQueue, CloseDrainsWhatIsQueuedInOrderThenRefuses) {
  BoundedQueue<int> q(3);
  EXPECT_TRUE(q.push(1));
  EXPECT_TRUE(q.push(2));
  q.close();
  EXPECT_FALSE(q.push(3));
  EXPECT_EQ(q.pop(), std::optional<int>(1));
  EXPECT_EQ(q.pop(), std::optional<int>(2));
  EXPECT_EQ(q.pop(), std::nullopt);
}

TEST(BoundedQueue, AbortDropsWhatIsQueued) {
  BoundedQueue<int> q(3);
  EXPECT_TRUE(q.push(1));
  q.abort();
  EXPECT_EQ(q.pop(), std::nullopt);
  EXPECT_FALSE(q.push(2));
}

TEST(BoundedQueue, AFullQueueBlocksTheProducerAndTheWaitIsCounted) {
  BoundedQueue<int> q(1);
  ASSERT_TRUE(q.push(1));
  std::thread consumer([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    EXPECT_EQ(q.pop(), std::optional<int>(1));
    EXPECT_EQ(q.pop(), std::optional<int>(2));
  });
  EXPECT_TRUE(q.push(2));  // waits for the consumer's first pop
  consumer.join();
  EXPECT_GE(q.push_wait_s(), 0.15);
  EXPECT_LT(q.pop_wait_s(), q.push_wait_s());
}

TEST(BoundedQueue, AbortWakesAProducerBlockedOnAFullQueue) {
  BoundedQueue<int> q(1);
  ASSERT_TRUE(q.push(1));
  std::thread aborter([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    q.abort();
  });
  EXPECT_FALSE(q.push(2));
  aborter.join();
}

}  // namespace
}  // namespace mg
