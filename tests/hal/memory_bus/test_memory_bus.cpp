// MemoryBus: broadcast to the other endpoints, bus-clock timestamps, fixed-capacity queues
// that drop (and count) on overflow, fault injection, and no heap after construction.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "alloc_counter.hpp"
#include "cfik_hal/memory_bus/frame_ring.hpp"
#include "cfik_hal/memory_bus/memory_bus.hpp"

namespace cfik::hal {
namespace {

CanFrame data_frame(std::uint32_t id, std::uint8_t first_byte, std::uint8_t len = 2) {
  std::uint8_t d[8] = {first_byte, 0xA5, 3, 4, 5, 6, 7, 8};
  return make_can_frame(id, d, len);
}

TEST(FrameRing, FifoWrapFullEmpty) {
  CanFrame slots[3];
  FrameRing ring(slots, 3);
  CanFrame out;
  EXPECT_TRUE(ring.empty());
  EXPECT_FALSE(ring.pop(&out));
  for (int round = 0; round < 5; ++round) {  // wraps around the storage several times
    for (std::uint8_t i = 0; i < 3; ++i) ASSERT_TRUE(ring.push(data_frame(0x100, i)));
    EXPECT_TRUE(ring.full());
    EXPECT_FALSE(ring.push(data_frame(0x100, 9)));
    for (std::uint8_t i = 0; i < 2; ++i) {
      ASSERT_TRUE(ring.pop(&out));
      EXPECT_EQ(out.data[0], i);
    }
    ASSERT_TRUE(ring.pop(&out));
    EXPECT_EQ(out.data[0], 2);
    EXPECT_TRUE(ring.empty());
  }
  FrameRing none(nullptr, 0);
  EXPECT_FALSE(none.push(data_frame(1, 1)));
  EXPECT_FALSE(none.pop(&out));
}

// 2 x (SIZE_MAX / 2 + 1) wrapped to 0 frames, and the first send overflowed the heap buffer.
TEST(MemoryBus, QueueSizeThatDoesNotFitIsRefused) {
  const std::size_t half = std::numeric_limits<std::size_t>::max() / 2 + 1;
  MemoryBus wrapped(2, half);
  EXPECT_EQ(wrapped.endpoint_count(), 0u);
  EXPECT_EQ(wrapped.endpoint(0), nullptr);
  MemoryBus empty(3, 0);  // no queue at all is a valid (always dropping) bus
  EXPECT_EQ(empty.endpoint_count(), 3u);
}

TEST(MemoryBus, EveryOtherEndpointSeesTheFrameWithTheBusTime) {
  MemoryBus bus(3, 8);
  ASSERT_EQ(bus.endpoint_count(), 3u);
  EXPECT_EQ(bus.endpoint(3), nullptr);
  bus.set_time_us(1234567);
  const CanFrame sent = data_frame(0x181, 0x42, 6);
  ASSERT_EQ(bus.endpoint(0)->send(sent), SendStatus::ok);
  EXPECT_EQ(bus.endpoint(0)->pending(), 0u) << "no own-message reception";
  for (std::size_t i : {1u, 2u}) {
    CanFrame got;
    ASSERT_EQ(bus.endpoint(i)->receive(&got), ReceiveStatus::frame);
    EXPECT_EQ(got.id, 0x181u);
    EXPECT_EQ(got.len, 6);
    EXPECT_EQ(std::memcmp(got.data, sent.data, 6), 0);
    EXPECT_EQ(got.timestamp_us, 1234567u);
    EXPECT_EQ(bus.endpoint(i)->receive(&got), ReceiveStatus::none);
    EXPECT_EQ(bus.endpoint(i)->stats().rx_frames, 1u);
  }
  EXPECT_EQ(bus.endpoint(0)->stats().tx_frames, 1u);
  EXPECT_EQ(bus.frames_sent(), 1u);
}

TEST(MemoryBus, OrderIsKeptAcrossSenders) {
  MemoryBus bus(3, 16);
  for (std::uint8_t k = 0; k < 6; ++k) {
    bus.set_time_us(k);
    ASSERT_EQ(bus.endpoint(k % 2)->send(data_frame(0x200u + (k % 2), k)), SendStatus::ok);
  }
  CanFrame got;
  for (std::uint8_t k = 0; k < 6; ++k) {
    ASSERT_EQ(bus.endpoint(2)->receive(&got), ReceiveStatus::frame);
    EXPECT_EQ(got.data[0], k);
    EXPECT_EQ(got.timestamp_us, k);
  }
}

TEST(MemoryBus, FullQueueDropsForThatReceiverOnly) {
  MemoryBus bus(3, 4);
  for (std::uint8_t k = 0; k < 4; ++k) ASSERT_EQ(bus.endpoint(0)->send(data_frame(0x10, k)), SendStatus::ok);
  CanFrame got;
  ASSERT_EQ(bus.endpoint(2)->receive(&got), ReceiveStatus::frame);  // endpoint 2 makes room
  for (std::uint8_t k = 4; k < 6; ++k) ASSERT_EQ(bus.endpoint(0)->send(data_frame(0x10, k)), SendStatus::ok);
  EXPECT_EQ(bus.endpoint(1)->stats().rx_dropped, 2u);
  EXPECT_EQ(bus.endpoint(2)->stats().rx_dropped, 1u);
  for (std::uint8_t k = 0; k < 4; ++k) {  // the oldest frames are kept
    ASSERT_EQ(bus.endpoint(1)->receive(&got), ReceiveStatus::frame);
    EXPECT_EQ(got.data[0], k);
  }
  EXPECT_EQ(bus.endpoint(1)->receive(&got), ReceiveStatus::none);
}

TEST(MemoryBus, InvalidFramesAreRejected) {
  MemoryBus bus(2, 4);
  CanFrame f = data_frame(0x800, 1);  // beyond 11 bits
  EXPECT_EQ(bus.endpoint(0)->send(f), SendStatus::error);
  f.extended = true;
  EXPECT_EQ(bus.endpoint(0)->send(f), SendStatus::ok) << "fine as a 29-bit id";
  f = data_frame(0x100, 1);
  f.len = 9;
  EXPECT_EQ(bus.endpoint(0)->send(f), SendStatus::error);
  f.len = 2;
  f.err = true;
  EXPECT_EQ(bus.endpoint(0)->send(f), SendStatus::error) << "error frames come from controllers";
  EXPECT_EQ(bus.endpoint(0)->stats().tx_errors, 3u);
  EXPECT_EQ(bus.endpoint(1)->pending(), 1u);
  EXPECT_EQ(bus.endpoint(0)->receive(nullptr), ReceiveStatus::error);
}

TEST(MemoryBus, FaultInjection) {
  MemoryBus bus(2, 4);
  MemoryEndpoint& a = *bus.endpoint(0);
  MemoryEndpoint& b = *bus.endpoint(1);
  a.force_send_status(SendStatus::would_block);
  EXPECT_EQ(a.send(data_frame(0x1, 1)), SendStatus::would_block);
  EXPECT_EQ(b.pending(), 0u);
  EXPECT_EQ(a.stats().tx_would_block, 1u);
  a.force_send_status(SendStatus::ok);
  a.set_failed(true);
  EXPECT_EQ(a.send(data_frame(0x1, 1)), SendStatus::error);
  CanFrame got;
  EXPECT_EQ(a.receive(&got), ReceiveStatus::error);
  EXPECT_EQ(a.stats().rx_errors, 1u);
  a.set_failed(false);
  EXPECT_EQ(a.send(data_frame(0x1, 1)), SendStatus::ok);
  EXPECT_EQ(b.pending(), 1u);
}

TEST(MemoryBus, ErrorFramesReachEveryEndpoint) {
  MemoryBus bus(2, 4);
  bus.set_time_us(99);
  bus.inject_error_frame(can_error::kBusOff | can_error::kController, can_error::kCtrlTxPassive);
  for (std::size_t i = 0; i < 2; ++i) {
    CanFrame got;
    ASSERT_EQ(bus.endpoint(i)->receive(&got), ReceiveStatus::frame);
    EXPECT_TRUE(got.err);
    EXPECT_EQ(got.id, can_error::kBusOff | can_error::kController);
    EXPECT_EQ(got.data[1], can_error::kCtrlTxPassive);
    EXPECT_EQ(got.timestamp_us, 99u);
    EXPECT_EQ(bus.endpoint(i)->stats().rx_error_frames, 1u);
    EXPECT_EQ(bus.endpoint(i)->stats().rx_frames, 0u);
  }
  EXPECT_EQ(bus.frames_sent(), 0u);
}

TEST(MemoryBus, NoHeapAfterConstruction) {
  MemoryBus bus(4, 8);
  CanTransport& t0 = *bus.endpoint(0);
  const std::size_t n = test::allocations_during([&] {
    CanFrame got;
    for (int k = 0; k < 10000; ++k) {
      bus.set_time_us(static_cast<std::uint64_t>(k));
      (void)t0.send(data_frame(0x180u + static_cast<std::uint32_t>(k % 4), static_cast<std::uint8_t>(k)));
      for (std::size_t i = 1; i < 4; ++i) {
        while (bus.endpoint(i)->receive(&got) == ReceiveStatus::frame) {
        }
      }
      if (k % 100 == 0) bus.inject_error_frame(can_error::kBusError);
    }
  });
  EXPECT_EQ(n, 0u);
  EXPECT_TRUE(test::counter_sees_allocations()) << "the count above proves nothing";
}

}  // namespace
}  // namespace cfik::hal
