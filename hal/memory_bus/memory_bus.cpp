#include "cfik_hal/memory_bus/memory_bus.hpp"

#include <limits>

namespace cfik::hal {

void MemoryEndpoint::attach(MemoryBus* bus, std::size_t index, FrameRing ring) noexcept {
  bus_ = bus;
  index_ = index;
  rx_ = ring;
}

SendStatus MemoryEndpoint::send(const CanFrame& frame) {
  if (bus_ == nullptr || failed_ || !valid_for_send(frame)) return count(SendStatus::error);
  if (forced_send_ != SendStatus::ok) return count(forced_send_);
  bus_->broadcast(index_, frame);
  return count(SendStatus::ok);
}

ReceiveStatus MemoryEndpoint::receive(CanFrame* out) {
  if (bus_ == nullptr || failed_ || out == nullptr) return count(ReceiveStatus::error, nullptr);
  if (!rx_.pop(out)) return ReceiveStatus::none;
  return count(ReceiveStatus::frame, out);
}

void MemoryEndpoint::deliver(const CanFrame& frame) noexcept {
  if (!rx_.push(frame)) count_dropped();
}

namespace {

// Checked before anything is allocated: a wrapped product allocated too few frames, and the
// first send wrote past them. The HAL builds without exceptions (the Cortex-M7 image), so a size
// that does not fit makes a bus without endpoints.
bool fits(std::size_t endpoints, std::size_t queue_depth) {
  return queue_depth == 0 || endpoints <= std::numeric_limits<std::size_t>::max() / queue_depth;
}

}  // namespace

MemoryBus::MemoryBus(std::size_t endpoints, std::size_t queue_depth)
    : count_(fits(endpoints, queue_depth) ? endpoints : 0),
      storage_(std::make_unique<CanFrame[]>(count_ * queue_depth)),
      endpoints_(std::make_unique<MemoryEndpoint[]>(count_)) {
  for (std::size_t i = 0; i < count_; ++i) {
    endpoints_[i].attach(this, i, FrameRing(storage_.get() + i * queue_depth, queue_depth));
  }
}

MemoryEndpoint* MemoryBus::endpoint(std::size_t i) noexcept {
  return i < count_ ? &endpoints_[i] : nullptr;
}

void MemoryBus::inject_error_frame(std::uint32_t error_class, std::uint8_t controller_detail) noexcept {
  CanFrame f;
  f.err = true;
  f.id = error_class & 0x1FFFFFFFu;
  f.len = kCanMaxDataLength;
  f.data[1] = controller_detail;
  broadcast(kNoSender, f);
}

void MemoryBus::broadcast(std::size_t from, const CanFrame& frame) noexcept {
  CanFrame stamped = frame;
  stamped.timestamp_us = now_us_;
  if (!stamped.err) ++frames_sent_;
  for (std::size_t i = 0; i < count_; ++i) {
    if (i != from) endpoints_[i].deliver(stamped);
  }
}

}  // namespace cfik::hal
