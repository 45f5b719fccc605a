// The bounded blocking queue between the simulation and the render thread
// (app/video/FrameQueue.h). Sources: its contract (FIFO, capacity, close semantics) and
// counting: N items pushed are N items popped, in order.
#include "app/video/FrameQueue.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace rotorsim {
namespace {

using namespace std::chrono_literals;

TEST(FrameQueue, FirstInFirstOutUpToCapacity) {
  FrameQueue<int> q(3);
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(q.push(int(k)));
  EXPECT_EQ(q.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(q.pop().value(), k);
  const FrameQueueCounters c = q.counters();
  EXPECT_EQ(c.pushed, 3);
  EXPECT_EQ(c.popped, 3);
  EXPECT_EQ(c.producerWaits, 0);  // never full when pushed
  EXPECT_EQ(c.consumerWaits, 0);  // never empty when popped
}

TEST(FrameQueue, CloseHandsOutWhatIsQueuedThenEnds) {
  FrameQueue<int> q(4);
  q.push(7);
  q.push(8);
  q.close();
  EXPECT_FALSE(q.push(9));  // refused after close
  EXPECT_EQ(q.pop().value(), 7);
  EXPECT_EQ(q.pop().value(), 8);
  EXPECT_FALSE(q.pop().has_value());
}

TEST(FrameQueue, CloseWakesAWaitingConsumer) {
  FrameQueue<int> q(1);
  std::optional<int> got = 0;
  std::thread consumer([&] { got = q.pop(); });
  while (q.counters().consumerWaits == 0) std::this_thread::yield();  // it is waiting now
  q.close();
  consumer.join();
  EXPECT_FALSE(got.has_value());
}

TEST(FrameQueue, CloseWakesAWaitingProducer) {
  FrameQueue<int> q(1);
  q.push(1);
  bool taken = true;
  std::thread producer([&] { taken = q.push(2); });  // full: waits
  while (q.counters().producerWaits == 0) std::this_thread::yield();
  q.close();
  producer.join();
  EXPECT_FALSE(taken);
  EXPECT_EQ(q.pop().value(), 1);  // what was in stays
}

TEST(FrameQueue, FastProducerSlowConsumerLosesNothing) {
  // Capacity 2, 200 items, a consumer that takes 0.2 ms per item: the producer must wait
  // (it is far faster) and every item must still arrive once, in order.
  constexpr int kItems = 200;
  FrameQueue<int> q(2);
  std::vector<int> received;
  std::thread consumer([&] {
    while (std::optional<int> v = q.pop()) {
      received.push_back(*v);
      std::this_thread::sleep_for(200us);
    }
  });
  for (int k = 0; k < kItems; ++k) ASSERT_TRUE(q.push(int(k)));
  q.close();
  consumer.join();
  ASSERT_EQ(received.size(), std::size_t(kItems));
  for (int k = 0; k < kItems; ++k) EXPECT_EQ(received[k], k);
  EXPECT_GT(q.counters().producerWaits, 0);
  EXPECT_LE(q.size(), q.capacity());
}

}  // namespace
}  // namespace rotorsim
