// cfik::hal::SocketCanTransport: CanTransport over a Linux SocketCAN raw socket (vcan or a
// real controller). Non-blocking; receive filters for the configured ids (CAN_RAW_FILTER);
// controller error frames enabled (CAN_RAW_ERR_FILTER); kernel receive timestamps
// (SO_TIMESTAMP); frames the kernel dropped on a full receive queue counted in rx_dropped
// (SO_RXQ_OVFL, reported with the next frame received). The header is OS-free; only the .cpp
// includes Linux headers.
//
// On a kernel without CAN support open() fails with OpenStatus::no_can_support and the
// transport stays closed: send() and receive() then return error, nothing crashes.
#pragma once

#include <cstddef>
#include <cstdint>

#include "cfik_hal/can_transport.hpp"

namespace cfik::hal {

inline constexpr std::size_t kMaxSocketCanFilters = 64;
inline constexpr std::size_t kMaxInterfaceNameLength = 15;  // Linux IFNAMSIZ - 1

/// Accept standard-id data frames whose (id & mask) == (filter.id & mask).
/// mask 0x7FF matches exactly one id; {0x180, 0x780} matches every TPDO1 (0x181..0x1FF).
struct SocketCanFilter {
  std::uint32_t id = 0;
  std::uint32_t mask = 0x7FF;
};

struct SocketCanConfig {
  const char* interface = nullptr;  ///< e.g. "vcan0"; 1..15 characters
  SocketCanFilter filters[kMaxSocketCanFilters] = {};
  std::size_t filter_count = 0;     ///< 0 = receive every frame
  bool error_frames = true;         ///< receive controller error frames (bus-off, passive, ...)
  bool receive_own = false;         ///< also receive frames this socket sent
};

/// Why open() failed, fixed meanings.
enum class OpenStatus : std::uint8_t {
  ok,
  already_open,       ///< close() first
  invalid_config,     ///< no / too long interface name, too many filters, bad filter id
  no_can_support,     ///< the kernel has no AF_CAN (EAFNOSUPPORT): no CONFIG_CAN or module
  no_such_interface,  ///< the interface does not exist (e.g. vcan0 not created)
  interface_down,     ///< the interface exists but is down (ENETDOWN)
  permission_denied,  ///< EPERM / EACCES
  os_error,           ///< any other failure; last_errno() has the detail
};

/// A one-line explanation a person can act on. Real-time safe: yes.
const char* describe(OpenStatus status) noexcept;

class SocketCanTransport final : public CanTransport {
 public:
  SocketCanTransport() = default;
  /// Closes the socket. Real-time safe: no.
  ~SocketCanTransport() override;

  /// Opens, configures and binds the socket; on failure everything is released and the
  /// transport stays closed. Resets the counters. Real-time safe: no.
  OpenStatus open(const SocketCanConfig& config);

  /// Closes the socket (no-op when closed). Real-time safe: no.
  void close() noexcept;

  /// Whether open() succeeded and close() has not been called since. Real-time safe: yes.
  bool is_open() const noexcept { return fd_ >= 0; }

  /// The errno of the last failed OS call (0 if none). Real-time safe: yes.
  int last_errno() const noexcept { return last_errno_; }

  /// The socket's file descriptor for poll/epoll, -1 when closed. Real-time safe: yes.
  int native_handle() const noexcept { return fd_; }

  /// write(2) of one frame; ENOBUFS / EAGAIN (queue full) -> would_block. Real-time safe: yes.
  SendStatus send(const CanFrame& frame) override;

  /// recvmsg(2) with MSG_DONTWAIT; fills timestamp_us from SO_TIMESTAMP and adds the kernel's
  /// new drops (SO_RXQ_OVFL) to rx_dropped. Error frames come back with err = true and id =
  /// can_error class bits. Real-time safe: yes.
  ReceiveStatus receive(CanFrame* out) override;

 private:
  OpenStatus fail(OpenStatus status, int err) noexcept;

  int fd_ = -1;
  int last_errno_ = 0;
  std::uint32_t kernel_drops_ = 0;  ///< the last SO_RXQ_OVFL count seen
};

}  // namespace cfik::hal
