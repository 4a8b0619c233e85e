// CiA 301 codecs: byte order, COB-IDs, NMT, SYNC, heartbeat, EMCY, CSP PDOs; and a sweep of
// arbitrary frames through every decoder (statuses only, never a crash; run under ASan+UBSan
// in the debug preset).
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <random>

#include "cfik_hal/canopen/byte_order.hpp"
#include "cfik_hal/canopen/cob_id.hpp"
#include "cfik_hal/canopen/emcy.hpp"
#include "cfik_hal/canopen/nmt.hpp"
#include "cfik_hal/canopen/objects.hpp"
#include "cfik_hal/canopen/pdo.hpp"

namespace cfik::hal::canopen {
namespace {

using CS = CodecStatus;

CanFrame frame(std::uint32_t id, std::initializer_list<int> bytes) {
  CanFrame f;
  f.id = id;
  for (int b : bytes) f.data[f.len++] = static_cast<std::uint8_t>(b);
  return f;
}

bool same_payload(const CanFrame& a, const CanFrame& b) {
  return a.id == b.id && a.len == b.len && a.rtr == b.rtr && a.err == b.err &&
         a.extended == b.extended && std::memcmp(a.data, b.data, a.len) == 0;
}

TEST(ByteOrder, LittleEndianLayoutAndSignedExtremes) {
  std::uint8_t b[4] = {};
  put_u16_le(b, 0x1234);
  EXPECT_EQ(b[0], 0x34);
  EXPECT_EQ(b[1], 0x12);
  EXPECT_EQ(get_u16_le(b), 0x1234);
  put_i32_le(b, -1);
  EXPECT_EQ(get_u32_le(b), 0xFFFFFFFFu);
  put_i32_le(b, std::numeric_limits<std::int32_t>::min());
  EXPECT_EQ(b[0], 0x00);
  EXPECT_EQ(b[3], 0x80);
  EXPECT_EQ(get_i32_le(b), std::numeric_limits<std::int32_t>::min());
  put_i32_le(b, 0x12345678);
  EXPECT_EQ(b[0], 0x78);
  EXPECT_EQ(b[3], 0x12);
  for (std::int64_t v = std::numeric_limits<std::int32_t>::min(); v <= std::numeric_limits<std::int32_t>::max();
       v += 65521) {
    put_i32_le(b, static_cast<std::int32_t>(v));
    ASSERT_EQ(get_i32_le(b), v);
  }
  put_i32_le(b, std::numeric_limits<std::int32_t>::max());
  EXPECT_EQ(get_i32_le(b), std::numeric_limits<std::int32_t>::max());
}

TEST(Objects, IndicesAndMapping) {
  EXPECT_EQ(od::kControlword, 0x6040);
  EXPECT_EQ(od::kStatusword, 0x6041);
  EXPECT_EQ(od::kModesOfOperation, 0x6060);
  EXPECT_EQ(od::kTargetPosition, 0x607A);
  EXPECT_EQ(od::kPositionActualValue, 0x6064);
  EXPECT_EQ(od::kProducerHeartbeatTime, 0x1017);
  EXPECT_EQ(kModeCsp, 8);
  EXPECT_EQ(kMapControlword, 0x60400010u);
  EXPECT_EQ(kMapTargetPosition, 0x607A0020u);
  EXPECT_EQ(kMapStatusword, 0x60410010u);
  EXPECT_EQ(kMapPositionActual, 0x60640020u);
}

TEST(CobId, BuildersAndEveryElevenBitIdClassified) {
  EXPECT_EQ(tpdo_cob_id(1, 1), 0x181u);
  EXPECT_EQ(tpdo_cob_id(4, 127), 0x4FFu);
  EXPECT_EQ(rpdo_cob_id(1, 5), 0x205u);
  EXPECT_EQ(rpdo_cob_id(2, 5), 0x305u);
  EXPECT_EQ(emcy_cob_id(3), 0x083u);
  EXPECT_EQ(heartbeat_cob_id(127), 0x77Fu);
  EXPECT_EQ(tpdo_cob_id(0, 1), 0u);
  EXPECT_EQ(tpdo_cob_id(5, 1), 0u);
  EXPECT_EQ(rpdo_cob_id(1, 0), 0u);
  EXPECT_EQ(rpdo_cob_id(1, 128), 0u);
  EXPECT_EQ(emcy_cob_id(0), 0u);
  for (std::uint32_t id = 0; id <= 0x7FFu; ++id) {
    const CobId c = classify_cob_id(id);
    const std::uint32_t fn = id >> 7;  // 4-bit function code
    const std::uint32_t node = id & 0x7Fu;
    CobKind k = CobKind::unknown;
    std::uint8_t pdo = 0;
    if (id == 0) k = CobKind::nmt;
    else if (id == 0x80) k = CobKind::sync;
    else if (id == 0x100) k = CobKind::time;
    else if (node != 0 && fn == 1) k = CobKind::emcy;
    else if (node != 0 && (fn == 3 || fn == 5 || fn == 7 || fn == 9)) {
      k = CobKind::tpdo;
      pdo = static_cast<std::uint8_t>((fn - 1) / 2);
    } else if (node != 0 && (fn == 4 || fn == 6 || fn == 8 || fn == 10)) {
      k = CobKind::rpdo;
      pdo = static_cast<std::uint8_t>((fn - 2) / 2);
    } else if (node != 0 && fn == 11) k = CobKind::sdo_tx;
    else if (node != 0 && fn == 12) k = CobKind::sdo_rx;
    else if (node != 0 && fn == 14) k = CobKind::heartbeat;
    ASSERT_EQ(c.kind, k) << std::hex << id;
    ASSERT_EQ(c.pdo, pdo) << std::hex << id;
    const bool per_node = k != CobKind::unknown && k != CobKind::nmt && k != CobKind::sync && k != CobKind::time;
    ASSERT_EQ(c.node, per_node ? node : 0u) << std::hex << id;
  }
  EXPECT_EQ(classify_cob_id(0x800).kind, CobKind::unknown);
  EXPECT_EQ(classify_cob_id(0xFFFFFFFFu).kind, CobKind::unknown);
}

TEST(Nmt, EncodeDecodeAndRejects) {
  CanFrame f;
  ASSERT_EQ(encode_nmt(NmtCommand::start, 5, &f), CS::ok);
  EXPECT_TRUE(same_payload(f, frame(0x000, {0x01, 0x05})));
  const NmtCommand all[] = {NmtCommand::start, NmtCommand::stop, NmtCommand::enter_pre_operational,
                            NmtCommand::reset_node, NmtCommand::reset_communication};
  for (NmtCommand c : all) {
    for (int node = 0; node <= 127; ++node) {
      ASSERT_EQ(encode_nmt(c, static_cast<std::uint8_t>(node), &f), CS::ok);
      NmtMessage m;
      ASSERT_EQ(decode_nmt(f, &m), CS::ok);
      EXPECT_EQ(m.command, c);
      EXPECT_EQ(m.node, node);
    }
  }
  EXPECT_EQ(encode_nmt(NmtCommand::start, 128, &f), CS::bad_argument);
  EXPECT_EQ(encode_nmt(static_cast<NmtCommand>(0x03), 1, &f), CS::bad_argument);
  NmtMessage m;
  EXPECT_EQ(decode_nmt(frame(0x000, {0x01}), &m), CS::wrong_length);
  EXPECT_EQ(decode_nmt(frame(0x000, {0x01, 0x05, 0x00}), &m), CS::wrong_length);
  EXPECT_EQ(decode_nmt(frame(0x000, {0x03, 0x05}), &m), CS::bad_content);
  EXPECT_EQ(decode_nmt(frame(0x000, {0x01, 0x80}), &m), CS::bad_content);
  EXPECT_EQ(decode_nmt(frame(0x001, {0x01, 0x05}), &m), CS::wrong_id);
  CanFrame r = frame(0x000, {0x01, 0x05});
  r.rtr = true;
  EXPECT_EQ(decode_nmt(r, &m), CS::not_data_frame);
}

TEST(Sync, WithAndWithoutCounter) {
  CanFrame f;
  ASSERT_EQ(encode_sync(&f), CS::ok);
  EXPECT_TRUE(same_payload(f, frame(0x080, {})));
  SyncMessage s;
  ASSERT_EQ(decode_sync(f, &s), CS::ok);
  EXPECT_FALSE(s.has_counter);
  for (int c = 1; c <= 240; ++c) {
    ASSERT_EQ(encode_sync(static_cast<std::uint8_t>(c), &f), CS::ok);
    ASSERT_EQ(decode_sync(f, &s), CS::ok);
    EXPECT_TRUE(s.has_counter);
    EXPECT_EQ(s.counter, c);
  }
  EXPECT_EQ(encode_sync(0, &f), CS::bad_argument);
  EXPECT_EQ(encode_sync(241, &f), CS::bad_argument);
  EXPECT_EQ(decode_sync(frame(0x080, {0}), &s), CS::bad_content);
  EXPECT_EQ(decode_sync(frame(0x080, {241}), &s), CS::bad_content);
  EXPECT_EQ(decode_sync(frame(0x080, {1, 2}), &s), CS::wrong_length);
  EXPECT_EQ(decode_sync(frame(0x081, {}), &s), CS::wrong_id);
}

TEST(Heartbeat, EveryNodeEveryStateAndRejects) {
  const NmtState states[] = {NmtState::boot_up, NmtState::stopped, NmtState::operational,
                             NmtState::pre_operational};
  CanFrame f;
  for (int node = 1; node <= 127; ++node) {
    for (NmtState st : states) {
      ASSERT_EQ(encode_heartbeat(static_cast<std::uint8_t>(node), st, &f), CS::ok);
      EXPECT_EQ(f.id, 0x700u + static_cast<std::uint32_t>(node));
      Heartbeat h;
      ASSERT_EQ(decode_heartbeat(f, &h), CS::ok);
      EXPECT_EQ(h.node, node);
      EXPECT_EQ(h.state, st);
    }
  }
  EXPECT_EQ(encode_heartbeat(0, NmtState::operational, &f), CS::bad_argument);
  EXPECT_EQ(encode_heartbeat(128, NmtState::operational, &f), CS::bad_argument);
  Heartbeat h;
  EXPECT_EQ(decode_heartbeat(frame(0x705, {0x06}), &h), CS::bad_content);
  EXPECT_EQ(decode_heartbeat(frame(0x705, {0x85}), &h), CS::bad_content) << "toggle bit is not heartbeat";
  EXPECT_EQ(decode_heartbeat(frame(0x700, {0x05}), &h), CS::wrong_id);
  EXPECT_EQ(decode_heartbeat(frame(0x605, {0x05}), &h), CS::wrong_id);
  EXPECT_EQ(decode_heartbeat(frame(0x705, {}), &h), CS::wrong_length);
  EXPECT_EQ(decode_heartbeat(frame(0x705, {0x05, 0x00}), &h), CS::wrong_length);
}

TEST(Emcy, LayoutRoundTripAndRejects) {
  Emcy e;
  e.node = 7;
  e.error_code = 0x2310;  // continuous over-current
  e.error_register = error_register::kGeneric | error_register::kCurrent;
  const std::uint8_t vendor[5] = {1, 2, 3, 4, 5};
  std::memcpy(e.vendor, vendor, 5);
  CanFrame f;
  ASSERT_EQ(encode_emcy(e, &f), CS::ok);
  EXPECT_TRUE(same_payload(f, frame(0x087, {0x10, 0x23, 0x03, 1, 2, 3, 4, 5})));
  Emcy d;
  ASSERT_EQ(decode_emcy(f, &d), CS::ok);
  EXPECT_EQ(d.node, 7);
  EXPECT_EQ(d.error_code, 0x2310);
  EXPECT_EQ(d.error_register, 0x03);
  EXPECT_EQ(std::memcmp(d.vendor, vendor, 5), 0);
  EXPECT_FALSE(is_error_reset(d));
  ASSERT_EQ(decode_emcy(frame(0x0FF, {0, 0, 0, 0, 0, 0, 0, 0}), &d), CS::ok);
  EXPECT_EQ(d.node, 127);
  EXPECT_TRUE(is_error_reset(d));
  EXPECT_EQ(decode_emcy(frame(0x080, {0, 0, 0, 0, 0, 0, 0, 0}), &d), CS::wrong_id) << "0x080 is SYNC";
  EXPECT_EQ(decode_emcy(frame(0x087, {0, 0, 0, 0, 0, 0, 0}), &d), CS::wrong_length);
  e.node = 0;
  EXPECT_EQ(encode_emcy(e, &f), CS::bad_argument);
}

TEST(Pdo, CspLayoutIsLittleEndian) {
  CanFrame f;
  ASSERT_EQ(encode_rpdo(1, 3, CspCommand{0x000F, 0x12345678}, &f), CS::ok);
  EXPECT_TRUE(same_payload(f, frame(0x203, {0x0F, 0x00, 0x78, 0x56, 0x34, 0x12})));
  ASSERT_EQ(encode_tpdo(1, 3, CspFeedback{0x0637, -2}, &f), CS::ok);
  EXPECT_TRUE(same_payload(f, frame(0x183, {0x37, 0x06, 0xFE, 0xFF, 0xFF, 0xFF})));
}

TEST(Pdo, RoundTripEveryPdoNodeAndExtremes) {
  const std::int32_t positions[] = {0, 1, -1, std::numeric_limits<std::int32_t>::max(),
                                    std::numeric_limits<std::int32_t>::min(), 123456789};
  for (std::uint8_t pdo = 1; pdo <= 4; ++pdo) {
    for (int n = 1; n <= 127; ++n) {
      const auto node = static_cast<std::uint8_t>(n);
      for (std::int32_t p : positions) {
        CanFrame f;
        ASSERT_EQ(encode_rpdo(pdo, node, CspCommand{0x001F, p}, &f), CS::ok);
        CspCommand c;
        ASSERT_EQ(decode_rpdo(f, pdo, node, &c), CS::ok);
        EXPECT_EQ(c.controlword, 0x001F);
        EXPECT_EQ(c.target_position, p);
        ASSERT_EQ(encode_tpdo(pdo, node, CspFeedback{0x0027, p}, &f), CS::ok);
        CspFeedback fb;
        ASSERT_EQ(decode_tpdo(f, pdo, node, &fb), CS::ok);
        EXPECT_EQ(fb.statusword, 0x0027);
        EXPECT_EQ(fb.position_actual, p);
      }
    }
  }
}

TEST(Pdo, Rejects) {
  CanFrame f;
  CspFeedback fb;
  EXPECT_EQ(encode_tpdo(0, 1, CspFeedback{}, &f), CS::bad_argument);
  EXPECT_EQ(encode_tpdo(5, 1, CspFeedback{}, &f), CS::bad_argument);
  EXPECT_EQ(encode_rpdo(1, 0, CspCommand{}, &f), CS::bad_argument);
  EXPECT_EQ(encode_rpdo(1, 128, CspCommand{}, &f), CS::bad_argument);
  ASSERT_EQ(encode_tpdo(1, 3, CspFeedback{0x0027, 42}, &f), CS::ok);
  EXPECT_EQ(decode_tpdo(f, 1, 4, &fb), CS::wrong_id) << "another node's TPDO";
  EXPECT_EQ(decode_tpdo(f, 2, 3, &fb), CS::wrong_id) << "another TPDO number";
  EXPECT_EQ(decode_tpdo(f, 0, 3, &fb), CS::bad_argument);
  CanFrame longer = f;
  longer.len = 8;
  EXPECT_EQ(decode_tpdo(longer, 1, 3, &fb), CS::wrong_length);
  CanFrame huge = f;
  huge.len = 200;
  EXPECT_EQ(decode_tpdo(huge, 1, 3, &fb), CS::wrong_length);
  CanFrame ext = f;
  ext.extended = true;
  EXPECT_EQ(decode_tpdo(ext, 1, 3, &fb), CS::not_data_frame);
  CanFrame bad_sw = frame(0x183, {0x01, 0x00, 0, 0, 0, 0});  // ready without quick stop bit
  fb.statusword = 0xBEEF;
  EXPECT_EQ(decode_tpdo(bad_sw, 1, 3, &fb), CS::bad_content);
  EXPECT_EQ(fb.statusword, 0xBEEF) << "nothing written unless ok";
  CspCommand c;
  EXPECT_EQ(decode_rpdo(f, 1, 3, &c), CS::wrong_id) << "a TPDO is not an RPDO";
}

// Arbitrary frames through every decoder: each returns a defined status, writes its output
// only on ok, and an ok frame re-encodes to exactly the same frame (the decoders are strict).
TEST(Decoders, ArbitraryFramesGiveStatusesNeverCrashes) {
  std::mt19937 rng(20240601u);
  std::uniform_int_distribution<int> byte(0, 255);
  const std::uint8_t lens[] = {0, 1, 2, 5, 6, 7, 8, 9, 15, 255};
  std::size_t oks = 0, frames = 0;
  for (std::uint32_t id = 0; id <= 0x800u; ++id) {
    for (std::uint8_t len : lens) {
      for (int flags = 0; flags < 4; ++flags) {
        CanFrame f;
        f.id = id;
        f.len = len;
        f.rtr = flags == 1;
        f.err = flags == 2;
        f.extended = flags == 3;
        for (auto& b : f.data) b = static_cast<std::uint8_t>(byte(rng));
        if ((id & 7u) == 0u) f.data[0] = 0x27;  // some valid statuswords / states
        if ((id & 7u) == 1u) f.data[0] = 0x05;
        ++frames;
        const CobId cob = classify_cob_id(id);
        CanFrame re;
        // Each output starts at a sentinel: a frame a decoder refuses must leave it as it was.
        NmtMessage nmt{NmtCommand::reset_node, 99};
        if (decode_nmt(f, &nmt) == CS::ok) {
          ++oks;
          ASSERT_EQ(encode_nmt(nmt.command, nmt.node, &re), CS::ok);
          ASSERT_TRUE(same_payload(re, f));
        } else {
          ASSERT_EQ(nmt.command, NmtCommand::reset_node);
          ASSERT_EQ(nmt.node, 99);
        }
        SyncMessage sync{true, 201};
        if (decode_sync(f, &sync) == CS::ok) {
          ++oks;
          ASSERT_EQ(sync.has_counter ? encode_sync(sync.counter, &re) : encode_sync(&re), CS::ok);
          ASSERT_TRUE(same_payload(re, f));
        } else {
          ASSERT_TRUE(sync.has_counter);
          ASSERT_EQ(sync.counter, 201);
        }
        Heartbeat hb{99, NmtState::stopped};
        if (decode_heartbeat(f, &hb) == CS::ok) {
          ++oks;
          ASSERT_EQ(encode_heartbeat(hb.node, hb.state, &re), CS::ok);
          ASSERT_TRUE(same_payload(re, f));
        } else {
          ASSERT_EQ(hb.node, 99);
          ASSERT_EQ(hb.state, NmtState::stopped);
        }
        Emcy em;
        em.node = 99;
        em.error_code = 0xBEEF;
        em.error_register = 0x5A;
        if (decode_emcy(f, &em) == CS::ok) {
          ++oks;
          ASSERT_EQ(encode_emcy(em, &re), CS::ok);
          ASSERT_TRUE(same_payload(re, f));
        } else {
          ASSERT_EQ(em.node, 99);
          ASSERT_EQ(em.error_code, 0xBEEF);
          ASSERT_EQ(em.error_register, 0x5A);
        }
        const std::uint8_t node = cob.node == 0 ? std::uint8_t{1} : cob.node;
        for (std::uint8_t pdo = 1; pdo <= 4; ++pdo) {
          CspFeedback fb{0xAAAA, 7};
          const CS s = decode_tpdo(f, pdo, node, &fb);
          if (s == CS::ok) {
            ++oks;
            ASSERT_EQ(encode_tpdo(pdo, node, fb, &re), CS::ok);
            ASSERT_TRUE(same_payload(re, f));
          } else {
            ASSERT_EQ(fb.statusword, 0xAAAA);
            ASSERT_EQ(fb.position_actual, 7);
          }
          CspCommand cmd{0x5555, 9};
          if (decode_rpdo(f, pdo, node, &cmd) == CS::ok) {
            ++oks;
            ASSERT_EQ(encode_rpdo(pdo, node, cmd, &re), CS::ok);
            ASSERT_TRUE(same_payload(re, f));
          } else {
            ASSERT_EQ(cmd.controlword, 0x5555);
          }
        }
      }
    }
  }
  EXPECT_GT(frames, 80000u);
  EXPECT_GT(oks, 500u) << "the sweep also reaches the accepting paths";
  EXPECT_STREQ(to_string(CS::wrong_length), "wrong_length");
}

}  // namespace
}  // namespace cfik::hal::canopen
