// cfik::hal::FrameRing: a fixed-capacity FIFO of CAN frames over storage it does not own.
// The capacity is fixed when the ring is bound to its storage; push and pop never allocate.
#pragma once

#include <cstddef>

#include "cfik_hal/can_frame.hpp"

namespace cfik::hal {

class FrameRing {
 public:
  FrameRing() = default;
  /// Binds the ring to slots[0..capacity); the caller keeps the storage alive. Real-time safe: yes.
  FrameRing(CanFrame* slots, std::size_t capacity) noexcept : slots_(slots), capacity_(capacity) {}

  /// Appends a copy of f; false (and no change) when full. Real-time safe: yes.
  bool push(const CanFrame& f) noexcept {
    if (size_ == capacity_) return false;
    slots_[(head_ + size_) % capacity_] = f;
    ++size_;
    return true;
  }

  /// Removes the oldest frame into *out; false when empty. Real-time safe: yes.
  bool pop(CanFrame* out) noexcept {
    if (size_ == 0) return false;
    *out = slots_[head_];
    head_ = (head_ + 1) % capacity_;
    --size_;
    return true;
  }

  /// Empties the ring and reads its fill. Real-time safe: yes (all five).
  void clear() noexcept { head_ = size_ = 0; }
  std::size_t size() const noexcept { return size_; }
  std::size_t capacity() const noexcept { return capacity_; }
  bool empty() const noexcept { return size_ == 0; }
  bool full() const noexcept { return size_ == capacity_; }

 private:
  CanFrame* slots_ = nullptr;
  std::size_t capacity_ = 0;
  std::size_t head_ = 0;
  std::size_t size_ = 0;
};

}  // namespace cfik::hal
