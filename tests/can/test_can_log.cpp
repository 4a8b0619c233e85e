// candump -L logging and cfik_can_replay's decoder and check, on logs built here (label unit):
// the writer against candump's own format, the parser on candump lines (FD flags masked, error
// frames, remote frames, len8 DLCs), malformed lines (also those candump never writes) and
// garbage frames, the check passing on a good CSP bring-up and failing on each broken rule.
#include <gtest/gtest.h>

#include <cstdio>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cfik_bus_config/bus_config.hpp"
#include "cfik_can_log/candump.hpp"
#include "cfik_can_log/replay.hpp"
#include "cfik_hal/canopen/units.hpp"
#include "cfik_hal/memory_bus/memory_bus.hpp"

namespace {

using namespace cfik;
namespace cl = can_log;

std::string line_of(const hal::CanFrame& f, std::uint64_t ts = 1700000000123456u) {
  char b[128];
  const std::size_t n = cl::format_candump_line(f, "vcan0", ts, b, sizeof b);
  return std::string(b, n);
}

hal::CanFrame frame(std::uint32_t id, std::vector<std::uint8_t> d) {
  return hal::make_can_frame(id, d.data(), static_cast<std::uint8_t>(d.size()));
}

TEST(CandumpFormat, WritesCandumpLines) {
  EXPECT_EQ(line_of(frame(0x123, {0xDE, 0xAD, 0xBE, 0xEF})), "(1700000000.123456) vcan0 123#DEADBEEF\n");
  EXPECT_EQ(line_of(frame(0x080, {}), 1700000000000001u), "(1700000000.000001) vcan0 080#\n");
  hal::CanFrame ext = frame(0x1ABCDEF, {0x01});
  ext.extended = true;
  EXPECT_EQ(line_of(ext), "(1700000000.123456) vcan0 01ABCDEF#01\n");
  hal::CanFrame rtr = frame(0x701, {});
  rtr.rtr = true;
  rtr.len = 1;
  EXPECT_EQ(line_of(rtr), "(1700000000.123456) vcan0 701#R1\n");
  hal::CanFrame err;
  err.err = true;
  err.id = hal::can_error::kBusOff;
  err.len = 8;
  EXPECT_EQ(line_of(err), "(1700000000.123456) vcan0 20000040#0000000000000000\n");
  char small[16];
  EXPECT_EQ(cl::format_candump_line(frame(0x1, {}), "vcan0", 0, small, sizeof small), 0u);
}

TEST(CandumpFormat, RoundTripsEveryKindOfFrame) {
  std::vector<hal::CanFrame> frames = {frame(0x000, {0x01, 0x05}), frame(0x203, {0x0F, 0, 1, 2, 3, 0x80}),
                                       frame(0x7FF, {1, 2, 3, 4, 5, 6, 7, 8})};
  hal::CanFrame ext = frame(0x1FFFFFFF, {9});
  ext.extended = true;
  frames.push_back(ext);
  hal::CanFrame err;
  err.err = true;
  err.id = hal::can_error::kController;
  err.len = 8;
  err.data[1] = hal::can_error::kCtrlRxPassive;
  frames.push_back(err);
  hal::CanFrame rtr = frame(0x703, {});
  rtr.rtr = true;
  rtr.len = 3;  // a remote frame's requested length: no data
  frames.push_back(rtr);
  hal::CanFrame rtr0 = frame(0x181, {});
  rtr0.rtr = true;
  frames.push_back(rtr0);
  hal::CanFrame ext_rtr = frame(0x12345, {});
  ext_rtr.extended = true;
  ext_rtr.rtr = true;
  ext_rtr.len = 8;
  frames.push_back(ext_rtr);
  for (const auto& f : frames) {
    cl::LogRecord r;
    ASSERT_EQ(cl::parse_candump_line(line_of(f, 42), &r), cl::ParseResult::frame) << line_of(f);
    hal::CanFrame g;
    ASSERT_TRUE(r.to_can_frame(&g));
    EXPECT_EQ(g.id, f.id);
    EXPECT_EQ(g.err, f.err);
    EXPECT_EQ(g.extended, f.extended);
    EXPECT_EQ(g.rtr, f.rtr) << line_of(f);
    EXPECT_EQ(g.len, f.len);
    if (!f.rtr) {
      for (int i = 0; i < f.len; ++i) EXPECT_EQ(g.data[i], f.data[i]);
    }
    EXPECT_EQ(r.timestamp_us, 42u);
    EXPECT_EQ(r.iface, "vcan0");
  }
}

TEST(CandumpParse, ReadsWhatCandumpWrites) {
  cl::LogRecord r;
  // An FD frame as Linux >= 6.0 reports it (flags 5 = BRS | FDF): the flags are masked.
  ASSERT_EQ(cl::parse_candump_line("(1712345678.000100) vcan0 456##5112233", &r), cl::ParseResult::frame);
  EXPECT_TRUE(r.fd);
  EXPECT_EQ(r.id, 0x456u);
  EXPECT_EQ(r.len, 3);
  hal::CanFrame f;
  EXPECT_FALSE(r.to_can_frame(&f));
  ASSERT_EQ(cl::parse_candump_line("(1712345678.000100) vcan0 456##1112233", &r), cl::ParseResult::frame);
  EXPECT_TRUE(r.fd);
  // The direction token newer can-utils append, a len8 DLC, '.' separators, lower case.
  ASSERT_EQ(cl::parse_candump_line("(1712345678.5) can1 1a2#0102 R\n", &r), cl::ParseResult::frame);
  EXPECT_EQ(r.timestamp_us, 1712345678500000u);
  EXPECT_EQ(r.iface, "can1");
  EXPECT_EQ(r.id, 0x1A2u);
  ASSERT_EQ(cl::parse_candump_line("(0.000001) vcan0 123#1122334455667788_D", &r), cl::ParseResult::frame);
  EXPECT_EQ(r.len, 8);
  ASSERT_EQ(cl::parse_candump_line("(0.000001) vcan0 123#11.22.33", &r), cl::ParseResult::frame);
  EXPECT_EQ(r.len, 3);
  ASSERT_EQ(cl::parse_candump_line("(0.000001) vcan0 123#R", &r), cl::ParseResult::frame);
  EXPECT_TRUE(r.rtr);
  // Remote frames with a length, and an 8-byte remote frame's len8 DLC (lib.c prints "R8_D").
  ASSERT_EQ(cl::parse_candump_line("(0.000001) vcan0 12345678#R5", &r), cl::ParseResult::frame);
  EXPECT_TRUE(r.rtr);
  EXPECT_TRUE(r.extended);
  EXPECT_EQ(r.id, 0x12345678u);
  EXPECT_EQ(r.len, 5);
  ASSERT_EQ(cl::parse_candump_line("(0.000001) vcan0 123#R8_9", &r), cl::ParseResult::frame);
  EXPECT_TRUE(r.rtr);
  EXPECT_EQ(r.len, 8);
  // The largest extended id, and error frames up to every class bit (CAN_ERR_FLAG | CAN_ERR_MASK).
  ASSERT_EQ(cl::parse_candump_line("(0.000001) vcan0 1FFFFFFF#00", &r), cl::ParseResult::frame);
  EXPECT_TRUE(r.extended);
  EXPECT_EQ(r.id, 0x1FFFFFFFu);
  ASSERT_EQ(cl::parse_candump_line("(0.000001) vcan0 3FFFFFFF#0000000000000000", &r), cl::ParseResult::frame);
  EXPECT_TRUE(r.err);
  EXPECT_FALSE(r.extended);
  EXPECT_EQ(r.id, 0x1FFFFFFFu);
  EXPECT_EQ(r.len, 8);
  // FD frames of the longer FD lengths, and with an extended id.
  ASSERT_EQ(cl::parse_candump_line("(0.000001) vcan0 456##4" + std::string(24, 'A'), &r), cl::ParseResult::frame);
  EXPECT_EQ(r.len, 12);
  ASSERT_EQ(cl::parse_candump_line("(0.000001) vcan0 00000456##5" + std::string(128, '0'), &r), cl::ParseResult::frame);
  EXPECT_EQ(r.len, 64);
  EXPECT_TRUE(r.extended);
  // A timestamp of 9 fractional digits (the most accepted): the microseconds kept.
  ASSERT_EQ(cl::parse_candump_line("(1.123456789) vcan0 080#", &r), cl::ParseResult::frame);
  EXPECT_EQ(r.timestamp_us, 1123456u);
  EXPECT_EQ(cl::parse_candump_line("", &r), cl::ParseResult::blank);
  EXPECT_EQ(cl::parse_candump_line("   # comment", &r), cl::ParseResult::blank);
}

TEST(CandumpParse, RejectsMalformedLines) {
  const char* bad[] = {
      "garbage",
      "(1700000000.123456) vcan0",
      "1700000000.123456 vcan0 123#00",
      "(17000x0000.123456) vcan0 123#00",
      "(1700000000.123456) vcan0 123DEAD",
      "(1700000000.123456) vcan0 12#00",
      "(1700000000.123456) vcan0 800#00",
      "(1700000000.123456) vcan0 123#0",
      "(1700000000.123456) vcan0 123#GG",
      "(1700000000.123456) vcan0 123#001122334455667788",
      "(1700000000.123456) vcan0 123#R9",
      "(1700000000.123456) vcan0 123##",
      "(1700000000.123456) vcan0 123#00 X",
      "(1700000000.123456) vcan0 123#00 R extra",
      "(1700000000.123456) averyveryverylongname0 123#00",
      // Lines candump never writes: the RTR (bit 30) or EFF (bit 31) flag in an 8-digit id...
      "(1700000000.123456) vcan0 40000123#11",
      "(1700000000.123456) vcan0 80000123#11",
      "(1700000000.123456) vcan0 E0000040#0000000000000000",
      // ...error frames that are remote, FD, or not 8 data bytes...
      "(1700000000.123456) vcan0 20000040#R",
      "(1700000000.123456) vcan0 20000040##10000000000000000",
      "(1700000000.123456) vcan0 20000040#00",
      "(1700000000.123456) vcan0 20000040#",
      // ...a len8 DLC on a frame that does not have 8 bytes, or a bad DLC digit...
      "(1700000000.123456) vcan0 123#11_9",
      "(1700000000.123456) vcan0 123#_9",
      "(1700000000.123456) vcan0 123#R_9",
      "(1700000000.123456) vcan0 123#R5_9",
      "(1700000000.123456) vcan0 123#1122334455667788_8",
      "(1700000000.123456) vcan0 123#1122334455667788_G",
      "(1700000000.123456) vcan0 123#1122334455667788_",
      "(1700000000.123456) vcan0 123#1122334455667788_9A",
      // ...an FD frame of no FD length, a timestamp fraction of more than 9 digits.
      "(1700000000.123456) vcan0 123##1112233445566778899",
      "(1700000000.1234567890) vcan0 123#00",
  };
  for (const char* l : bad) {
    cl::LogRecord r;
    r.id = 0x555;
    std::string why;
    EXPECT_EQ(cl::parse_candump_line(l, &r, &why), cl::ParseResult::malformed) << l;
    EXPECT_FALSE(why.empty()) << l;
    EXPECT_EQ(r.id, 0x555u) << "untouched on malformed: " << l;
  }
  const cl::Log log = cl::parse_candump_text("(1.000000) vcan0 080#\nnot a line\n\n(1.010000) vcan0 080#\n");
  EXPECT_EQ(log.records.size(), 2u);
  ASSERT_EQ(log.malformed.size(), 1u);
  EXPECT_EQ(log.malformed[0].rfind("line 2:", 0), 0u) << log.malformed[0];
  EXPECT_EQ(log.records[1].line, 4u);
}

TEST(CandumpLogger, LogsWhatTheInnerTransportSendsAndReceives) {
  hal::MemoryBus membus{2, 64};
  auto& a = *membus.endpoint(0);
  auto& b = *membus.endpoint(1);
  std::FILE* tmp = std::tmpfile();
  ASSERT_NE(tmp, nullptr);
  {
    cl::CandumpLogger logger(a, tmp, "vcan0", 4096, [] { return std::uint64_t{5000000}; });
    EXPECT_EQ(logger.send(frame(0x080, {})), hal::SendStatus::ok);
    hal::CanFrame bad = frame(0x900, {});
    EXPECT_EQ(logger.send(bad), hal::SendStatus::error);  // rejected: not logged
    ASSERT_EQ(b.send(frame(0x181, {0x27, 0, 1, 0, 0, 0})), hal::SendStatus::ok);
    hal::CanFrame got;
    ASSERT_EQ(logger.receive(&got), hal::ReceiveStatus::frame);
    EXPECT_EQ(logger.stats().tx_frames, 1u);
    EXPECT_EQ(logger.stats().tx_errors, 1u);
    EXPECT_EQ(logger.stats().rx_frames, 1u);
    EXPECT_EQ(logger.lines_logged(), 2u);
    for (int i = 0; i < 200; ++i) (void)logger.send(frame(0x201, {0x0F, 0, 0, 0, 0, 0}));  // overflows the buffer: flushed
    EXPECT_TRUE(logger.flush());
  }
  std::rewind(tmp);
  std::string text;
  char buf[4096];
  for (std::size_t k; (k = std::fread(buf, 1, sizeof buf, tmp)) > 0;) text.append(buf, k);
  std::fclose(tmp);
  const cl::Log log = cl::parse_candump_text(text);
  EXPECT_TRUE(log.malformed.empty());
  ASSERT_EQ(log.records.size(), 202u);
  EXPECT_EQ(log.records[0].id, 0x080u);
  EXPECT_EQ(log.records[0].timestamp_us, 5000000u);
  EXPECT_EQ(log.records[1].id, 0x181u);
}

// A bus file of two joints and a log of a clean CSP bring-up at 100 Hz.
const char* kBus = R"(interface: vcan0
cycle_period_us: 10000
joints:
  - {name: a, node_id: 1, counts_per_rad: 1000, direction: 1, zero_offset_counts: 0, min_rad: -1.0, max_rad: 1.0}
  - {name: b, node_id: 2, counts_per_rad: 1000, direction: -1, zero_offset_counts: 500, min_rad: -2.0, max_rad: 0.5}
)";

struct LogBuilder {
  std::string text;
  std::uint64_t t = 1700000000000000u;
  void add(const hal::CanFrame& f) { text += line_of(f, t); }
  void rpdo(std::uint8_t node, std::uint16_t cw, std::int32_t target) {
    add(frame(0x200u + node, {static_cast<std::uint8_t>(cw & 0xFF), static_cast<std::uint8_t>(cw >> 8),
                              static_cast<std::uint8_t>(target & 0xFF), static_cast<std::uint8_t>((target >> 8) & 0xFF),
                              static_cast<std::uint8_t>((target >> 16) & 0xFF), static_cast<std::uint8_t>((target >> 24) & 0xFF)}));
  }
  void tpdo(std::uint8_t node, std::uint16_t sw, std::int32_t pos) {
    add(frame(0x180u + node, {static_cast<std::uint8_t>(sw & 0xFF), static_cast<std::uint8_t>(sw >> 8),
                              static_cast<std::uint8_t>(pos & 0xFF), static_cast<std::uint8_t>((pos >> 8) & 0xFF),
                              static_cast<std::uint8_t>((pos >> 16) & 0xFF), static_cast<std::uint8_t>((pos >> 24) & 0xFF)}));
  }
  // A good run: boot-up, NMT start, the ladder, then `cycles` cycles of enabled following.
  static LogBuilder good(int cycles = 50, std::int32_t target1 = 100) {
    LogBuilder b;
    b.add(frame(0x701, {0x00}));
    b.add(frame(0x702, {0x00}));
    b.add(frame(0x000, {0x01, 0x01}));
    b.add(frame(0x000, {0x01, 0x02}));
    const std::uint16_t cws[] = {0x06, 0x07, 0x0F};
    const std::uint16_t sws[] = {0x0021, 0x0023, 0x0027};
    for (int k = 0; k < cycles + 3; ++k) {
      const int step = k < 3 ? k : 2;
      b.rpdo(1, cws[step], target1);
      b.rpdo(2, cws[step], 500);
      b.add(frame(0x080, {}));
      b.t += 300;
      b.tpdo(1, sws[step], target1);
      b.tpdo(2, sws[step], 500);
      b.t += 9700;
    }
    return b;
  }
};

std::optional<bus_config::BusFile> bus_file() {
  std::string err;
  auto b = bus_config::parse_bus_config(kBus, "test.yaml", &err);
  EXPECT_TRUE(b) << err;
  return b;
}

TEST(ReplayCheck, PassesACleanBringUp) {
  const auto bus = bus_file();
  ASSERT_TRUE(bus);
  const cl::Log log = cl::parse_candump_text(LogBuilder::good().text);
  const cl::CheckReport rep = cl::check_log(log, &*bus);
  EXPECT_TRUE(rep.ok) << (rep.failures.empty() ? "" : rep.failures[0]);
  EXPECT_EQ(rep.syncs, 53u);
  EXPECT_NEAR(rep.sync_median_us, 10000.0, 1e-6);
  EXPECT_EQ(rep.targets_checked, 2u * 51u);
  // Without the bus file the nodes come from the traffic; limits are not checked.
  const cl::CheckReport rep2 = cl::check_log(log, nullptr);
  EXPECT_TRUE(rep2.ok) << (rep2.failures.empty() ? "" : rep2.failures[0]);
  EXPECT_EQ(rep2.targets_checked, 0u);
}

TEST(ReplayCheck, GarbageFramesAndMalformedLinesDoNotBreakIt) {
  const auto bus = bus_file();
  LogBuilder b = LogBuilder::good();
  b.add(frame(0x181, {0xFF}));                          // a TPDO of the wrong length
  b.add(frame(0x181, {0x00, 0x00, 0, 0, 0, 0}));        // statusword of no state... (0 = not ready)
  b.add(frame(0x201, {1, 2, 3}));                       // a short RPDO
  b.add(frame(0x702, {0x42}));                          // an undefined NMT state
  b.add(frame(0x081, {1, 2}));                          // a short EMCY
  b.add(frame(0x7FF, {0xAA, 0xBB}));
  b.text += "(1700000000.5) vcan0 zz#00\n\x01\x02 binary junk\n";
  const cl::Log log = cl::parse_candump_text(b.text);
  EXPECT_EQ(log.malformed.size(), 2u);
  const cl::CheckReport rep = cl::check_log(log, &*bus);
  EXPECT_TRUE(rep.ok) << (rep.failures.empty() ? "" : rep.failures[0]);
  for (const auto& r : log.records) {
    const std::string d = cl::describe_record(r, log.records.front().timestamp_us, &*bus);
    EXPECT_FALSE(d.empty());
  }
  EXPECT_NE(cl::describe_record(log.records[log.records.size() - 6], 0, &*bus).find("MALFORMED"), std::string::npos);
  EXPECT_NE(cl::describe_record(log.records[log.records.size() - 4], 0, &*bus).find("MALFORMED"), std::string::npos);
}

TEST(ReplayCheck, DescribesEachObject) {
  const auto bus = bus_file();
  LogBuilder b;
  b.add(frame(0x000, {0x01, 0x00}));
  b.add(frame(0x080, {7}));
  b.rpdo(1, 0x0F, 250);
  b.tpdo(2, 0x0027, 0);
  b.add(frame(0x701, {0x05}));
  b.add(frame(0x082, {0x10, 0x23, 0x01, 0, 0, 0, 0, 0}));
  b.add(frame(0x082, {0, 0, 0, 0, 0, 0, 0, 0}));
  const cl::Log log = cl::parse_candump_text(b.text);
  ASSERT_EQ(log.records.size(), 7u);
  auto d = [&](std::size_t i) { return cl::describe_record(log.records[i], b.t, &*bus); };
  EXPECT_NE(d(0).find("NMT start, all nodes"), std::string::npos) << d(0);
  EXPECT_NE(d(1).find("SYNC counter 7"), std::string::npos) << d(1);
  EXPECT_NE(d(2).find("RPDO1 node 1: controlword 0x000F (enable operation), target 250 (a 0.25000 rad)"), std::string::npos) << d(2);
  EXPECT_NE(d(3).find("statusword 0x0027 (operation_enabled)"), std::string::npos) << d(3);
  EXPECT_NE(d(3).find("(b 0.50000 rad)"), std::string::npos) << d(3);
  EXPECT_NE(d(4).find("heartbeat node 1: operational"), std::string::npos) << d(4);
  EXPECT_NE(d(5).find("EMCY node 2: error code 0x2310"), std::string::npos) << d(5);
  EXPECT_NE(d(6).find("error reset"), std::string::npos) << d(6);
}

TEST(ReplayCheck, FailsEachBrokenRule) {
  const auto bus = bus_file();
  auto fails_with = [&](const std::string& text, const std::string& what) {
    const cl::CheckReport rep = cl::check_log(cl::parse_candump_text(text), &*bus);
    EXPECT_FALSE(rep.ok) << what;
    bool found = false;
    for (const auto& f : rep.failures) found = found || f.find(what) != std::string::npos;
    EXPECT_TRUE(found) << "no failure mentioning '" << what << "'; first: " << (rep.failures.empty() ? "-" : rep.failures[0]);
  };
  const std::string good = LogBuilder::good().text;
  auto without = [&](const std::string& line_part) {
    std::string out, l;
    std::istringstream in(good);
    while (std::getline(in, l)) {
      if (l.find(line_part) == std::string::npos) out += l + "\n";
    }
    return out;
  };
  fails_with(without("000#0102"), "node 2 (b): no NMT start");
  {  // NMT start after the first RPDO
    std::string t = without("000#0102");
    const auto pos = t.find("202#");
    const auto eol = t.find('\n', pos);
    t.insert(eol + 1, "(1700000000.000000) vcan0 000#0102\n");
    fails_with(t, "before its NMT start");
  }
  fails_with(without("201#0700"), "miss the 0x0006 -> 0x0007 -> 0x000F sequence");
  fails_with(without("181#2700"), "node 1 (a): no statusword in operation enabled");
  fails_with(LogBuilder::good(50, 1500).text, "targets outside the joint limits");
  {  // a gap of 5 periods in the SYNCs
    LogBuilder b = LogBuilder::good(20);
    b.t += 50000;
    LogBuilder c = b;
    c.text.clear();
    for (int k = 0; k < 20; ++k) {
      c.rpdo(1, 0x0F, 100);
      c.rpdo(2, 0x0F, 500);
      c.add(frame(0x080, {}));
      c.t += 10000;
    }
    fails_with(b.text + c.text, "SYNC gap of");
  }
  {  // irregular cadence: every other interval 3 ms
    LogBuilder b = LogBuilder::good(10);
    for (int k = 0; k < 40; ++k) {
      b.add(frame(0x080, {}));
      b.t += (k % 2) ? 3000 : 10000;
    }
    fails_with(b.text, "outside +-50% of the median");
  }
  const cl::CheckReport none = cl::check_log(cl::parse_candump_text("(1.0) vcan0 080#\n"), nullptr);
  EXPECT_FALSE(none.ok);
  ASSERT_FALSE(none.failures.empty());
  EXPECT_NE(none.failures[0].find("no CSP nodes"), std::string::npos) << none.failures[0];
}

}  // namespace
