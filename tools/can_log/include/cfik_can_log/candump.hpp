// The `candump -L` log format (can-utils): one frame a line,
//   (1700000000.123456) vcan0 123#DEADBEEF
// classic frames `ID#DATA` (ID: 3 hex digits standard, 8 extended, at most 1FFFFFFF), an 8-byte
// frame's len8 DLC as a `_D` suffix (D = 9..F), remote frames `ID#R[len[_D]]`, error frames as
// 8-digit ids with CAN_ERR_FLAG (0x20000000) set and 8 data bytes (never remote, never FD), CAN
// FD frames `ID##F` + DATA (F = the flags nibble; 0..8, 12, 16, 20, 24, 32, 48 or 64 bytes). The
// parser refuses what candump never writes (e.g. the RTR/EFF flag bits 30/31 in an 8-digit id).
// A writer (CandumpLogger, a CanTransport decorator that logs every frame its inner transport
// sends or receives) and a line parser.
// Tool code (stdio), never in hal/ or firmware/.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "cfik_hal/can_transport.hpp"

namespace cfik::can_log {

inline constexpr std::uint32_t kCanErrFlag = 0x20000000u;  // Linux CAN_ERR_FLAG
inline constexpr std::uint32_t kCanErrMask = 0x1FFFFFFFu;

/// One parsed log line.
struct LogRecord {
  std::uint64_t timestamp_us = 0;  ///< microseconds since the epoch (the log's own clock)
  std::string iface;
  std::uint32_t id = 0;     ///< data/remote frames: 11/29-bit id; error frames: the class bits
  bool extended = false;
  bool rtr = false;
  bool err = false;         ///< error frame (CAN_ERR_FLAG)
  bool fd = false;          ///< CAN FD frame (`##`); its flags are masked (kernel >= 6.0 adds FDF)
  std::uint8_t len = 0;     ///< 0..8 classic, 0..64 FD
  std::uint8_t data[64] = {};
  std::size_t line = 0;     ///< 1-based line number in the file

  /// The classic frame (fd frames: false, nothing written).
  bool to_can_frame(hal::CanFrame* out) const;
};

enum class ParseResult { frame, blank, malformed };

/// Parses one line (with or without its newline). Blank lines and '#' comments are `blank`.
/// A trailing direction token (` R` / ` T`, newer can-utils) is ignored. On malformed, *why
/// (if given) says what is wrong.
ParseResult parse_candump_line(const std::string& line, LogRecord* out, std::string* why = nullptr);

/// Formats one frame as a candump -L line (newline included) into buf; returns the length
/// (0 if cap is too small; 96 bytes always suffice). No allocation.
std::size_t format_candump_line(const hal::CanFrame& frame, const char* iface, std::uint64_t timestamp_us, char* buf,
                                std::size_t cap) noexcept;

/// The whole log: every frame line in order, and the malformed lines (number: why).
struct Log {
  std::vector<LogRecord> records;
  std::vector<std::string> malformed;
  std::size_t lines = 0;
};
/// Reads a candump -L file. Returns false (and *error) only when the file cannot be read.
bool read_candump_file(const std::string& path, Log* log, std::string* error);
/// Reads a log from text (tests).
Log parse_candump_text(const std::string& text);

/// Wall clock in microseconds since the epoch (the clock SocketCAN timestamps use).
std::uint64_t wall_clock_us() noexcept;

/// A CanTransport decorator that writes every frame the inner transport sends (send() == ok)
/// or receives (data and error frames) to a candump -L log. Received frames keep their
/// receive timestamps; sent frames get the wall clock at send(). Lines go into a buffer sized
/// at construction and reach the file on flush() (call it outside the control cycle) or when
/// the buffer is full. send()/receive() do not allocate; they write to the file only when the
/// buffer is full (then not real-time safe).
class CandumpLogger final : public hal::CanTransport {
 public:
  using ClockFn = std::uint64_t (*)();
  /// `out` must stay open while the logger lives; `clock` defaults to wall_clock_us.
  CandumpLogger(hal::CanTransport& inner, std::FILE* out, const std::string& iface, std::size_t buffer_bytes = 1u << 20,
                ClockFn clock = nullptr);
  ~CandumpLogger() override;

  hal::SendStatus send(const hal::CanFrame& frame) override;
  hal::ReceiveStatus receive(hal::CanFrame* out) override;

  /// Writes the buffered lines to the file. False once any write failed. Real-time safe: no.
  bool flush();
  std::uint64_t lines_logged() const noexcept { return lines_; }
  bool failed() const noexcept { return failed_; }

 private:
  void log(const hal::CanFrame& frame, std::uint64_t timestamp_us) noexcept;

  hal::CanTransport& inner_;
  std::FILE* out_;
  std::string iface_;
  std::vector<char> buf_;
  std::size_t used_ = 0;
  ClockFn clock_;
  std::uint64_t lines_ = 0;
  bool failed_ = false;
};

}  // namespace cfik::can_log
