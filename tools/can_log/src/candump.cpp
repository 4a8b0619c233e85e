// candump -L lines: writer, parser and the logging transport decorator.
#include "cfik_can_log/candump.hpp"

#include <cctype>
#include <chrono>
#include <cstring>
#include <fstream>
#include <sstream>

namespace cfik::can_log {

namespace {

constexpr char kHex[] = "0123456789ABCDEF";

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

bool fail(std::string* why, const std::string& what) {
  if (why) *why = what;
  return false;
}

// "(SEC.USEC)" -> microseconds; candump prints 6 fractional digits, accept 0..9.
bool parse_timestamp(const std::string& tok, std::uint64_t* us, std::string* why) {
  if (tok.size() < 3 || tok.front() != '(' || tok.back() != ')') return fail(why, "timestamp not in parentheses");
  const std::string s = tok.substr(1, tok.size() - 2);
  const auto dot = s.find('.');
  const std::string sec = s.substr(0, dot), frac = dot == std::string::npos ? "" : s.substr(dot + 1);
  if (sec.empty() || sec.size() > 12 || frac.size() > 9) return fail(why, "bad timestamp '" + s + "'");
  std::uint64_t v = 0;
  for (char c : sec) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return fail(why, "bad timestamp '" + s + "'");
    v = v * 10 + static_cast<std::uint64_t>(c - '0');
  }
  std::uint64_t f = 0;
  for (std::size_t i = 0; i < 6; ++i) {
    char c = i < frac.size() ? frac[i] : '0';
    if (!std::isdigit(static_cast<unsigned char>(c))) return fail(why, "bad timestamp '" + s + "'");
    f = f * 10 + static_cast<std::uint64_t>(c - '0');
  }
  for (std::size_t i = 6; i < frac.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(frac[i]))) return fail(why, "bad timestamp '" + s + "'");
  }
  *us = v * 1000000u + f;
  return true;
}

// Hex bytes, '.' separators allowed (can-utils' parse_canframe skips them).
bool parse_bytes(const std::string& s, std::size_t max, std::uint8_t* data, std::uint8_t* len, std::string* why) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < s.size();) {
    if (s[i] == '.') {
      ++i;
      continue;
    }
    if (i + 1 >= s.size()) return fail(why, "odd number of hex digits in '" + s + "'");
    const int hi = hex_value(s[i]), lo = hex_value(s[i + 1]);
    if (hi < 0 || lo < 0) return fail(why, "not hex: '" + s + "'");
    if (n >= max) return fail(why, "more than " + std::to_string(max) + " data bytes");
    data[n++] = static_cast<std::uint8_t>(hi * 16 + lo);
    i += 2;
  }
  *len = static_cast<std::uint8_t>(n);
  return true;
}

// The CAN FD data lengths (DLC 0..15).
bool valid_fd_length(std::uint8_t len) {
  return len <= 8 || len == 12 || len == 16 || len == 20 || len == 24 || len == 32 || len == 48 || len == 64;
}

// "_D" at the end of a classic frame: its len8 DLC (9..F), printed by candump only when the
// frame has 8 data bytes. Strips it from *rest.
bool strip_len8_dlc(std::string* rest, std::string* why) {
  const auto underscore = rest->find('_');
  if (underscore == std::string::npos) return true;
  if (underscore + 2 != rest->size() || hex_value((*rest)[underscore + 1]) < 9) {
    return fail(why, "bad len8 dlc suffix '" + rest->substr(underscore) + "' (candump writes _9.._F)");
  }
  rest->erase(underscore);
  return true;
}

// What candump (can-utils lib.c, snprintf_canframe) writes: a 3-digit standard id, or 8 digits
// that are an extended id (CAN_EFF_MASK) or an error frame's class with CAN_ERR_FLAG, never the
// RTR or EFF flag bits; `R[len[_D]]` for remote frames (never error frames); `#F` + data for FD
// (never error frames; the FD lengths only); `_D` only after 8 data bytes; error frames with
// their 8 data bytes.
bool parse_frame(const std::string& s, LogRecord* r, std::string* why) {
  const auto hash = s.find('#');
  if (hash == std::string::npos) return fail(why, "no '#' in frame '" + s + "'");
  const std::string id = s.substr(0, hash);
  if (id.size() != 3 && id.size() != 8) return fail(why, "id must have 3 or 8 hex digits: '" + id + "'");
  std::uint32_t v = 0;
  for (char c : id) {
    const int h = hex_value(c);
    if (h < 0) return fail(why, "id not hex: '" + id + "'");
    v = v * 16 + static_cast<std::uint32_t>(h);
  }
  if (id.size() == 3) {
    if (v > 0x7FF) return fail(why, "standard id above 0x7FF: '" + id + "'");
    r->id = v;
  } else if (v > (kCanErrMask | kCanErrFlag)) {
    return fail(why, "8-digit id with bit 30 or 31 set: '" + id + "' (candump writes at most 3FFFFFFF)");
  } else if ((v & kCanErrFlag) != 0u) {
    r->err = true;
    r->id = v & kCanErrMask;
  } else {
    r->extended = true;
    r->id = v & kCanErrMask;
  }
  std::string rest = s.substr(hash + 1);
  if (!rest.empty() && rest[0] == '#') {  // CAN FD: "##F" + data; the flags are masked
    if (r->err) return fail(why, "error frame marked CAN FD");
    if (rest.size() < 2 || hex_value(rest[1]) < 0) return fail(why, "CAN FD frame without a flags nibble");
    r->fd = true;
    if (!parse_bytes(rest.substr(2), 64, r->data, &r->len, why)) return false;
    if (!valid_fd_length(r->len)) return fail(why, "CAN FD frame of " + std::to_string(r->len) + " bytes (not an FD length)");
    return true;
  }
  if (!rest.empty() && (rest[0] == 'R' || rest[0] == 'r')) {
    if (r->err) return fail(why, "error frame marked remote ('R')");
    r->rtr = true;
    r->len = 0;
    std::string len = rest.substr(1);
    if (!strip_len8_dlc(&len, why)) return false;
    if (!len.empty()) {
      const int l = hex_value(len[0]);
      if (l < 0 || l > 8 || len.size() > 1) return fail(why, "bad remote frame length '" + rest + "'");
      r->len = static_cast<std::uint8_t>(l);
    }
    if (len.size() != rest.size() - 1 && r->len != 8) return fail(why, "len8 dlc suffix on a remote frame of length " +
                                                                          std::to_string(r->len) + " (only 8 has one)");
    return true;
  }
  const std::string::size_type before = rest.size();
  if (!strip_len8_dlc(&rest, why)) return false;
  if (!parse_bytes(rest, 8, r->data, &r->len, why)) return false;
  if (rest.size() != before && r->len != 8) {
    return fail(why, "len8 dlc suffix on a frame of " + std::to_string(r->len) + " data bytes (only 8 have one)");
  }
  if (r->err && r->len != 8) return fail(why, "error frame with " + std::to_string(r->len) + " data bytes (candump writes 8)");
  return true;
}

}  // namespace

bool LogRecord::to_can_frame(hal::CanFrame* out) const {
  if (fd || len > hal::kCanMaxDataLength) return false;
  hal::CanFrame f;
  f.id = id;
  f.len = len;
  f.rtr = rtr;
  f.err = err;
  f.extended = extended;
  std::memcpy(f.data, data, len);
  f.timestamp_us = timestamp_us;
  *out = f;
  return true;
}

ParseResult parse_candump_line(const std::string& line_in, LogRecord* out, std::string* why) {
  std::string line = line_in;
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
  std::size_t first = line.find_first_not_of(" \t");
  if (first == std::string::npos || line[first] == '#') return ParseResult::blank;
  std::istringstream ss(line);
  std::string ts, iface, frame, dir, extra;
  ss >> ts >> iface >> frame;
  if (frame.empty()) {
    if (why) *why = "expected '(TIME) IFACE FRAME'";
    return ParseResult::malformed;
  }
  if (ss >> dir) {
    if ((dir != "R" && dir != "T") || (ss >> extra)) {
      if (why) *why = "unexpected text after the frame: '" + dir + "'";
      return ParseResult::malformed;
    }
  }
  LogRecord r;
  if (!parse_timestamp(ts, &r.timestamp_us, why)) return ParseResult::malformed;
  if (iface.size() > 15) {
    if (why) *why = "interface name longer than 15 characters";
    return ParseResult::malformed;
  }
  r.iface = iface;
  if (!parse_frame(frame, &r, why)) return ParseResult::malformed;
  *out = r;
  return ParseResult::frame;
}

std::size_t format_candump_line(const hal::CanFrame& f, const char* iface, std::uint64_t ts, char* buf,
                                std::size_t cap) noexcept {
  if (cap < 96 || iface == nullptr) return 0;
  std::size_t n = 0;
  auto put = [&](char c) { buf[n++] = c; };
  auto put_dec = [&](std::uint64_t v, int min_digits) {
    char tmp[24];
    int k = 0;
    do {
      tmp[k++] = static_cast<char>('0' + v % 10);
      v /= 10;
    } while (v != 0 || k < min_digits);
    while (k > 0) put(tmp[--k]);
  };
  auto put_hex = [&](std::uint32_t v, int digits) {
    for (int d = digits - 1; d >= 0; --d) put(kHex[(v >> (4 * d)) & 0xFu]);
  };
  put('(');
  put_dec(ts / 1000000u, 1);
  put('.');
  put_dec(ts % 1000000u, 6);
  put(')');
  put(' ');
  for (std::size_t i = 0; iface[i] != '\0' && i < 15; ++i) put(iface[i]);
  put(' ');
  const std::uint8_t len = f.len > hal::kCanMaxDataLength ? hal::kCanMaxDataLength : f.len;
  if (f.err) {
    put_hex((f.id & kCanErrMask) | kCanErrFlag, 8);
    put('#');
    for (std::uint8_t i = 0; i < hal::kCanMaxDataLength; ++i) put_hex(i < len ? f.data[i] : 0u, 2);
  } else {
    if (f.extended) put_hex(f.id & kCanErrMask, 8);
    else put_hex(f.id & hal::kCanStandardIdMask, 3);
    put('#');
    if (f.rtr) {
      put('R');
      if (len != 0) put(kHex[len]);
    } else {
      for (std::uint8_t i = 0; i < len; ++i) put_hex(f.data[i], 2);
    }
  }
  put('\n');
  return n;
}

bool read_candump_file(const std::string& path, Log* log, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (error) *error = "cannot open " + path;
    return false;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) {
    if (error) *error = "cannot read " + path;
    return false;
  }
  *log = parse_candump_text(ss.str());
  return true;
}

Log parse_candump_text(const std::string& text) {
  Log log;
  std::istringstream in(text);
  std::string line, why;
  while (std::getline(in, line)) {
    ++log.lines;
    LogRecord r;
    switch (parse_candump_line(line, &r, &why)) {
      case ParseResult::frame:
        r.line = log.lines;
        log.records.push_back(std::move(r));
        break;
      case ParseResult::blank:
        break;
      case ParseResult::malformed:
        log.malformed.push_back("line " + std::to_string(log.lines) + ": " + why);
        break;
    }
  }
  return log;
}

std::uint64_t wall_clock_us() noexcept {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

CandumpLogger::CandumpLogger(hal::CanTransport& inner, std::FILE* out, const std::string& iface, std::size_t buffer_bytes,
                             ClockFn clock)
    : inner_(inner), out_(out), iface_(iface.substr(0, 15)), buf_(buffer_bytes < 4096 ? 4096 : buffer_bytes),
      clock_(clock ? clock : &wall_clock_us) {}

CandumpLogger::~CandumpLogger() { (void)flush(); }

hal::SendStatus CandumpLogger::send(const hal::CanFrame& frame) {
  const hal::SendStatus s = inner_.send(frame);
  if (s == hal::SendStatus::ok) log(frame, clock_());
  return count(s);
}

hal::ReceiveStatus CandumpLogger::receive(hal::CanFrame* out) {
  const hal::ReceiveStatus s = inner_.receive(out);
  if (s == hal::ReceiveStatus::frame && out != nullptr) log(*out, out->timestamp_us != 0 ? out->timestamp_us : clock_());
  return count(s, out);
}

void CandumpLogger::log(const hal::CanFrame& frame, std::uint64_t ts) noexcept {
  if (buf_.size() - used_ < 128) (void)flush();
  if (buf_.size() - used_ < 128) return;  // the file failed: drop, never block the cycle further
  used_ += format_candump_line(frame, iface_.c_str(), ts, buf_.data() + used_, buf_.size() - used_);
  ++lines_;
}

bool CandumpLogger::flush() {
  if (used_ != 0 && out_ != nullptr && !failed_) {
    if (std::fwrite(buf_.data(), 1, used_, out_) != used_ || std::fflush(out_) != 0) failed_ = true;
  }
  if (!failed_) used_ = 0;
  return !failed_;
}

}  // namespace cfik::can_log
