// cfik::hal::MemoryBus: an in-process CAN bus for unit tests. N endpoints share it; a frame
// sent by one endpoint is delivered to every other endpoint's receive queue (like a real bus
// with own-message reception off), stamped with the bus clock. Each queue is a fixed-capacity
// ring: when full, the frame is dropped for that receiver only and counted as rx_dropped.
// All storage is allocated by the constructor; no heap after construction. Single-threaded:
// the endpoints are meant to be driven in lockstep by one test or simulation loop.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>

#include "cfik_hal/can_transport.hpp"
#include "cfik_hal/memory_bus/frame_ring.hpp"

namespace cfik::hal {

class MemoryBus;

/// One node's view of a MemoryBus; obtained from MemoryBus::endpoint().
class MemoryEndpoint final : public CanTransport {
 public:
  MemoryEndpoint() = default;

  /// Delivers the frame to every other endpoint. Real-time safe: yes.
  SendStatus send(const CanFrame& frame) override;

  /// Pops the oldest frame delivered to this endpoint. Real-time safe: yes.
  ReceiveStatus receive(CanFrame* out) override;

  /// Fault injection: make send() return `status` without sending (ok = normal behaviour).
  /// Real-time safe: yes.
  void force_send_status(SendStatus status) noexcept { forced_send_ = status; }

  /// Fault injection: a failed endpoint returns error from send() and receive().
  /// Real-time safe: yes.
  void set_failed(bool failed) noexcept { failed_ = failed; }

  /// Frames waiting in this endpoint's receive queue. Real-time safe: yes.
  std::size_t pending() const noexcept { return rx_.size(); }

  /// This endpoint's index on its bus. Real-time safe: yes.
  std::size_t index() const noexcept { return index_; }

 private:
  friend class MemoryBus;
  void attach(MemoryBus* bus, std::size_t index, FrameRing ring) noexcept;
  void deliver(const CanFrame& frame) noexcept;

  MemoryBus* bus_ = nullptr;
  std::size_t index_ = 0;
  FrameRing rx_{};
  SendStatus forced_send_ = SendStatus::ok;
  bool failed_ = false;
};

class MemoryBus {
 public:
  /// A bus with `endpoints` endpoints, each with a receive queue of `queue_depth` frames.
  /// When endpoints * queue_depth does not fit size_t the bus has no endpoints
  /// (endpoint_count() 0, endpoint() nullptr): a test fixture, never on the real-time path.
  /// Real-time safe: no.
  MemoryBus(std::size_t endpoints, std::size_t queue_depth);
  MemoryBus(const MemoryBus&) = delete;
  MemoryBus& operator=(const MemoryBus&) = delete;

  /// Endpoint i, or nullptr when i >= endpoint_count(). Real-time safe: yes.
  MemoryEndpoint* endpoint(std::size_t i) noexcept;
  /// Real-time safe: yes.
  std::size_t endpoint_count() const noexcept { return count_; }

  /// The bus clock (us) stamped on delivered frames; the test advances it. Real-time safe: yes.
  void set_time_us(std::uint64_t t_us) noexcept { now_us_ = t_us; }
  /// The bus clock (us). Real-time safe: yes.
  std::uint64_t time_us() const noexcept { return now_us_; }

  /// Delivers a controller error frame (id = can_error class bits, data[1] = controller
  /// detail) to every endpoint, as a CAN controller reports bus-off or error passive.
  /// Real-time safe: yes.
  void inject_error_frame(std::uint32_t error_class, std::uint8_t controller_detail = 0) noexcept;

  /// Data frames successfully sent on this bus since construction. Real-time safe: yes.
  std::uint64_t frames_sent() const noexcept { return frames_sent_; }

 private:
  friend class MemoryEndpoint;
  static constexpr std::size_t kNoSender = static_cast<std::size_t>(-1);
  void broadcast(std::size_t from, const CanFrame& frame) noexcept;

  std::size_t count_ = 0;
  std::unique_ptr<CanFrame[]> storage_;
  std::unique_ptr<MemoryEndpoint[]> endpoints_;
  std::uint64_t now_us_ = 0;
  std::uint64_t frames_sent_ = 0;
};

}  // namespace cfik::hal
