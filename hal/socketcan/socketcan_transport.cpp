#include "cfik_hal/socketcan/socketcan_transport.hpp"

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <sys/uio.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "frame_conversion.hpp"

namespace cfik::hal {

// The OS-free error classes in can_frame.hpp are Linux's values, so error frames pass through.
static_assert(can_error::kTxTimeout == CAN_ERR_TX_TIMEOUT, "error class mismatch");
static_assert(can_error::kLostArbitration == CAN_ERR_LOSTARB, "error class mismatch");
static_assert(can_error::kController == CAN_ERR_CRTL, "error class mismatch");
static_assert(can_error::kProtocol == CAN_ERR_PROT, "error class mismatch");
static_assert(can_error::kTransceiver == CAN_ERR_TRX, "error class mismatch");
static_assert(can_error::kNoAck == CAN_ERR_ACK, "error class mismatch");
static_assert(can_error::kBusOff == CAN_ERR_BUSOFF, "error class mismatch");
static_assert(can_error::kBusError == CAN_ERR_BUSERROR, "error class mismatch");
static_assert(can_error::kRestarted == CAN_ERR_RESTARTED, "error class mismatch");
static_assert(can_error::kCtrlRxPassive == CAN_ERR_CRTL_RX_PASSIVE, "controller detail mismatch");
static_assert(can_error::kCtrlTxPassive == CAN_ERR_CRTL_TX_PASSIVE, "controller detail mismatch");
static_assert(can_error::kCtrlRxWarning == CAN_ERR_CRTL_RX_WARNING, "controller detail mismatch");
static_assert(can_error::kCtrlTxWarning == CAN_ERR_CRTL_TX_WARNING, "controller detail mismatch");
static_assert(kMaxInterfaceNameLength + 1 == IFNAMSIZ, "interface name length mismatch");

const char* describe(OpenStatus status) noexcept {
  switch (status) {
    case OpenStatus::ok:
      return "ok";
    case OpenStatus::already_open:
      return "the SocketCAN transport is already open; close it first";
    case OpenStatus::invalid_config:
      return "invalid SocketCAN config: interface name missing or longer than 15 characters, "
             "more than 64 filters, or a filter id above 0x7FF";
    case OpenStatus::no_can_support:
      return "this kernel has no SocketCAN support (AF_CAN: address family not supported; "
             "needs CONFIG_CAN, e.g. 'modprobe can-raw vcan'); run CAN tests in a VM with vcan";
    case OpenStatus::no_such_interface:
      return "no such CAN interface (for a virtual bus: 'ip link add dev vcan0 type vcan && "
             "ip link set up vcan0')";
    case OpenStatus::interface_down:
      return "the CAN interface is down ('ip link set up <interface>')";
    case OpenStatus::permission_denied:
      return "permission denied opening the CAN socket";
    case OpenStatus::os_error:
      return "SocketCAN system call failed (see last_errno())";
  }
  return "unknown OpenStatus";
}

SocketCanTransport::~SocketCanTransport() { close(); }

OpenStatus SocketCanTransport::fail(OpenStatus status, int err) noexcept {
  last_errno_ = err;
  close();
  return status;
}

OpenStatus SocketCanTransport::open(const SocketCanConfig& config) {
  if (is_open()) return OpenStatus::already_open;
  reset_stats();
  last_errno_ = 0;

  const std::size_t name_len =
      config.interface == nullptr ? 0 : ::strnlen(config.interface, kMaxInterfaceNameLength + 1);
  if (name_len == 0 || name_len > kMaxInterfaceNameLength ||
      config.filter_count > kMaxSocketCanFilters) {
    return OpenStatus::invalid_config;
  }
  can_filter filters[kMaxSocketCanFilters] = {};
  for (std::size_t i = 0; i < config.filter_count; ++i) {
    const SocketCanFilter& f = config.filters[i];
    if (f.id > CAN_SFF_MASK) return OpenStatus::invalid_config;
    filters[i].can_id = f.id & f.mask & CAN_SFF_MASK;
    // EFF and RTR in the mask but not in the id: standard data frames only.
    filters[i].can_mask = (f.mask & CAN_SFF_MASK) | CAN_EFF_FLAG | CAN_RTR_FLAG;
  }

  fd_ = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd_ < 0) {
    const int err = errno;
    if (err == EAFNOSUPPORT || err == EPROTONOSUPPORT) return fail(OpenStatus::no_can_support, err);
    if (err == EPERM || err == EACCES) return fail(OpenStatus::permission_denied, err);
    return fail(OpenStatus::os_error, err);
  }

  if (config.filter_count > 0 &&
      ::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, filters,
                   static_cast<socklen_t>(config.filter_count * sizeof(can_filter))) != 0) {
    return fail(OpenStatus::os_error, errno);
  }
  const can_err_mask_t err_mask = config.error_frames ? CAN_ERR_MASK : 0u;
  if (::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof err_mask) != 0) {
    return fail(OpenStatus::os_error, errno);
  }
  const int own = config.receive_own ? 1 : 0;
  if (::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_RECV_OWN_MSGS, &own, sizeof own) != 0) {
    return fail(OpenStatus::os_error, errno);
  }
  const int on = 1;
  if (::setsockopt(fd_, SOL_SOCKET, SO_TIMESTAMP, &on, sizeof on) != 0) {
    return fail(OpenStatus::os_error, errno);
  }
  // Each received frame then carries the socket's count of frames dropped because its receive
  // queue was full: the transport's rx_dropped.
  if (::setsockopt(fd_, SOL_SOCKET, SO_RXQ_OVFL, &on, sizeof on) != 0) {
    return fail(OpenStatus::os_error, errno);
  }
  kernel_drops_ = 0;

  ifreq ifr{};
  std::memcpy(ifr.ifr_name, config.interface, name_len);
  if (::ioctl(fd_, SIOCGIFINDEX, &ifr) != 0) {
    const int err = errno;
    return fail(err == ENODEV ? OpenStatus::no_such_interface : OpenStatus::os_error, err);
  }
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifr.ifr_ifindex;
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    const int err = errno;
    if (err == ENODEV) return fail(OpenStatus::no_such_interface, err);
    if (err == ENETDOWN) return fail(OpenStatus::interface_down, err);
    return fail(OpenStatus::os_error, err);
  }
  return OpenStatus::ok;
}

void SocketCanTransport::close() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

SendStatus SocketCanTransport::send(const CanFrame& frame) {
  if (!is_open() || !valid_for_send(frame)) return count(SendStatus::error);
  const can_frame cf = socketcan_detail::to_linux(frame);
  const ssize_t n = ::write(fd_, &cf, sizeof cf);
  if (n == static_cast<ssize_t>(sizeof cf)) return count(SendStatus::ok);
  if (n < 0) {
    last_errno_ = errno;
    if (last_errno_ == EAGAIN || last_errno_ == EWOULDBLOCK || last_errno_ == ENOBUFS) {
      return count(SendStatus::would_block);
    }
  }
  return count(SendStatus::error);
}

ReceiveStatus SocketCanTransport::receive(CanFrame* out) {
  if (!is_open() || out == nullptr) return count(ReceiveStatus::error, nullptr);
  can_frame cf{};
  iovec iov{};
  iov.iov_base = &cf;
  iov.iov_len = sizeof cf;
  alignas(cmsghdr) unsigned char control[CMSG_SPACE(sizeof(timeval)) + CMSG_SPACE(sizeof(std::uint32_t))] = {};
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof control;

  const ssize_t n = ::recvmsg(fd_, &msg, MSG_DONTWAIT);
  if (n < 0) {
    const int err = errno;
    if (err == EAGAIN || err == EWOULDBLOCK || err == EINTR) return ReceiveStatus::none;
    last_errno_ = err;
    return count(ReceiveStatus::error, nullptr);
  }
  if (n != static_cast<ssize_t>(sizeof cf)) return count(ReceiveStatus::error, nullptr);

  CanFrame f = socketcan_detail::from_linux(cf);
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
    if (c->cmsg_level != SOL_SOCKET) continue;
    if (c->cmsg_type == SCM_TIMESTAMP && c->cmsg_len >= CMSG_LEN(sizeof(timeval))) {
      timeval tv{};
      std::memcpy(&tv, CMSG_DATA(c), sizeof tv);
      f.timestamp_us = socketcan_detail::timestamp_us(tv);
    } else if (c->cmsg_type == SO_RXQ_OVFL && c->cmsg_len >= CMSG_LEN(sizeof(std::uint32_t))) {
      // The count when this frame was queued: drops after the last queued frame show up with
      // the next frame that gets through.
      std::uint32_t drops = 0;
      std::memcpy(&drops, CMSG_DATA(c), sizeof drops);
      count_dropped(socketcan_detail::drops_since(kernel_drops_, drops));
      kernel_drops_ = drops;
    }
  }
  *out = f;
  return count(ReceiveStatus::frame, out);
}

}  // namespace cfik::hal
