// cfik::hal::CanTransport: a small non-blocking CAN frame interface. Backends: the in-process
// memory bus (unit tests) and Linux SocketCAN (vcan, hardware). Whoever uses a transport
// (the CANopen master, the drive simulator) does not know which one it has. OS-free.
#pragma once

#include <cstddef>
#include <cstdint>

#include "cfik_hal/can_frame.hpp"
#include "cfik_hal/interface_delete.hpp"

namespace cfik::hal {

/// Outcome of send(), fixed meanings:
/// - ok:          the frame is queued for the bus.
/// - would_block: the transmit queue is full; nothing was queued, try again later.
/// - error:       the frame was rejected (invalid frame, transport closed or failed).
enum class SendStatus : std::uint8_t { ok, would_block, error };

/// Outcome of receive(), fixed meanings:
/// - frame: *out holds the next received frame (data or error frame).
/// - none:  nothing is waiting; *out is untouched.
/// - error: the transport is closed or failed; *out is untouched.
enum class ReceiveStatus : std::uint8_t { frame, none, error };

/// Counters since construction (or open). Only ever incremented.
struct CanStats {
  std::uint64_t tx_frames = 0;        ///< send() == ok
  std::uint64_t tx_would_block = 0;   ///< send() == would_block
  std::uint64_t tx_errors = 0;        ///< send() == error
  std::uint64_t rx_frames = 0;        ///< data/remote frames returned by receive()
  std::uint64_t rx_error_frames = 0;  ///< error frames returned by receive()
  std::uint64_t rx_errors = 0;        ///< receive() == error
  std::uint64_t rx_dropped = 0;       ///< frames lost before receive() (queue overflow)
};

class CanTransport {
 public:
  CanTransport() = default;
  CanTransport(const CanTransport&) = delete;
  CanTransport& operator=(const CanTransport&) = delete;
  virtual ~CanTransport() = default;
  /// Deletion through the interface: the global heap on hosted builds, a trap on heap-free ones
  /// (cfik_hal/interface_delete.hpp says why). Real-time safe: no.
  static void operator delete(void* p, std::size_t size) noexcept { detail::interface_delete(p, size); }

  /// Queues one frame; never blocks. Frames failing valid_for_send() are rejected with error.
  /// Real-time safe: yes.
  virtual SendStatus send(const CanFrame& frame) = 0;

  /// Takes the oldest received frame, if any; never blocks. Received frames carry
  /// timestamp_us. Real-time safe: yes.
  virtual ReceiveStatus receive(CanFrame* out) = 0;

  /// Counters for diagnostics. Real-time safe: yes.
  const CanStats& stats() const noexcept { return stats_; }

 protected:
  /// Backends count through these so every transport counts the same way.
  SendStatus count(SendStatus s) noexcept {
    if (s == SendStatus::ok) ++stats_.tx_frames;
    else if (s == SendStatus::would_block) ++stats_.tx_would_block;
    else ++stats_.tx_errors;
    return s;
  }
  ReceiveStatus count(ReceiveStatus s, const CanFrame* received) noexcept {
    if (s == ReceiveStatus::frame) {
      if (received != nullptr && received->err) ++stats_.rx_error_frames;
      else ++stats_.rx_frames;
    } else if (s == ReceiveStatus::error) {
      ++stats_.rx_errors;
    }
    return s;
  }
  void count_dropped(std::uint64_t n = 1) noexcept { stats_.rx_dropped += n; }
  void reset_stats() noexcept { stats_ = CanStats{}; }

 private:
  CanStats stats_{};
};

}  // namespace cfik::hal
