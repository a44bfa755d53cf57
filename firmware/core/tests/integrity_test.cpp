// The integrity layer: N<number> <command>*<checksum>, resend requests, duplicate lines.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "fake_hal.h"
#include "firmware/core/crc32.h"

namespace fwtest {
namespace {

using fw::kX;

// "N<n> <command>*<CRC-32 of every byte before the star, 8 hex digits>"
std::string numbered(uint32_t n, const std::string& command) {
  const std::string body = "N" + std::to_string(n) + " " + command;
  char crc[9];
  std::snprintf(crc, sizeof crc, "%08X",
                static_cast<unsigned>(fw::crc32(body.data(), body.size())));
  return body + "*" + crc;
}

struct Ready {
  Ready() {
    m.boot();
    m.next_line();
  }
  FakeMachine m;
};

TEST(Integrity, ChecksumOfAKnownLine) {
  // The standard CRC-32 (zlib's): python3 -c "import zlib; print('%08X' % zlib.crc32(b'N1 HOME'))"
  EXPECT_EQ(numbered(1, "HOME"), "N1 HOME*E1B8142E");
  EXPECT_EQ(fw::crc32("123456789", 9), 0xCBF43926u);
  EXPECT_EQ(fw::crc32("", 0), 0u);
}

TEST(Integrity, ChecksumIsEightHexDigitsOfEitherCase) {
  Ready r;
  EXPECT_EQ(r.m.command("N1 HOME*e1b8142e"), "OK ID:1 FREE:31");
  EXPECT_EQ(r.m.command(numbered(2, "MOVE X:10") + "  "), "OK ID:2 FREE:30") << "trailing spaces";
  const std::string good = numbered(3, "MOVE X:20");
  EXPECT_EQ(r.m.command(good.substr(0, good.size() - 1)), "ERR 13 bad checksum RESEND:3")
      << "seven digits";
  const size_t star = good.find('*');
  EXPECT_EQ(r.m.command(good.substr(0, star) + "*0" + good.substr(star + 1)),
            "ERR 13 bad checksum RESEND:3")
      << "nine digits";
  EXPECT_EQ(r.m.command("N3 MOVE X:20*12"), "ERR 13 bad checksum RESEND:3")
      << "Marlin's XOR is no longer accepted";
}

// The damage Marlin's 8-bit XOR lets through: a byte lost and the same byte doubled elsewhere
// (X:300 Y:20 -> X:30 Y:200), or the same bit flipped in two bytes. The CRC refuses both.
TEST(Integrity, DamageThatCancelsInAnXorIsRefused) {
  Ready r;
  EXPECT_EQ(r.m.command(numbered(1, "HOME")), "OK ID:1 FREE:31");
  const std::string good = numbered(2, "MOVE X:300 Y:20");
  const std::string crc = good.substr(good.find('*'));
  std::string shifted = "N2 MOVE X:30 Y:200" + crc;
  std::string flipped = good;
  flipped[10] = static_cast<char>(flipped[10] ^ 0x01);  // X:300 -> X:200
  flipped[16] = static_cast<char>(flipped[16] ^ 0x01);  // Y:20 -> Y:30
  auto xor_of = [](const std::string& l) {
    uint8_t x = 0;
    for (char c : l.substr(0, l.find('*'))) x = static_cast<uint8_t>(x ^ c);
    return x;
  };
  ASSERT_EQ(xor_of(shifted), xor_of(good)) << "the XOR would have passed it";
  ASSERT_EQ(xor_of(flipped), xor_of(good)) << "the XOR would have passed it";
  EXPECT_EQ(r.m.command(shifted), "ERR 13 bad checksum RESEND:2");
  EXPECT_EQ(r.m.command(flipped), "ERR 13 bad checksum RESEND:2");
  EXPECT_EQ(r.m.command(good), "OK ID:2 FREE:30");
}

// Every single flipped bit of a line, and every single lost or doubled byte, is refused or asks
// for a resend; none runs.
TEST(Integrity, EverySingleByteFaultIsRefused) {
  Ready r;
  EXPECT_EQ(r.m.command(numbered(1, "HOME")), "OK ID:1 FREE:31");
  const std::string good = numbered(2, "MOVE X:120 Y:80 Z:20");
  std::vector<std::string> damaged;
  for (size_t i = 0; i < good.size(); ++i) {
    for (int bit = 0; bit < 7; ++bit) {
      std::string l = good;
      l[i] = static_cast<char>(l[i] ^ (1 << bit));
      damaged.push_back(l);
    }
    damaged.push_back(good.substr(0, i) + good.substr(i + 1));
    damaged.push_back(good.substr(0, i + 1) + good.substr(i));
  }
  for (const std::string& l : damaged) {
    if (l.find('\n') != std::string::npos) continue;  // a flip into a line end: two lines
    const std::string reply = r.m.command(l);
    EXPECT_EQ(reply.rfind("ERR ", 0), 0u) << l << " -> " << reply;
  }
  EXPECT_EQ(r.m.command(good), "OK ID:2 FREE:30") << "nothing of the damaged ones ran";
}

TEST(Integrity, NumberedLinesRunAndTheirNumberIsTheId) {
  Ready r;
  EXPECT_EQ(r.m.command(numbered(1, "HOME")), "OK ID:1 FREE:31");
  EXPECT_EQ(r.m.command(numbered(2, "MOVE X:10")), "OK ID:2 FREE:30");
  EXPECT_EQ(r.m.command(numbered(3, "status")).rfind("STATUS ", 0), 0u);
  EXPECT_EQ(r.m.next_line(), "OK FREE:30");
  r.m.wait_done(2);
  EXPECT_EQ(r.m.firmware().position(kX), 10);
}

TEST(Integrity, BadChecksumAsksForAResend) {
  Ready r;
  EXPECT_EQ(r.m.command(numbered(1, "HOME")), "OK ID:1 FREE:31");
  EXPECT_EQ(r.m.command("N2 MOVE X:10*0"), "ERR 13 bad checksum RESEND:2");
  EXPECT_EQ(r.m.command("N2 MOVE X:10"), "ERR 13 bad checksum RESEND:2") << "no checksum";
  EXPECT_EQ(r.m.command("N2 MOVE X:10*abc"), "ERR 13 bad checksum RESEND:2");
  // One flipped bit in the command: the checksum no longer matches.
  std::string line = numbered(2, "MOVE X:10");
  line[8] = '3';
  EXPECT_EQ(r.m.command(line), "ERR 13 bad checksum RESEND:2");
  EXPECT_EQ(r.m.command(numbered(2, "MOVE X:10")), "OK ID:2 FREE:30");
}

TEST(Integrity, WrongNumberAsksForTheExpectedOne) {
  Ready r;
  EXPECT_EQ(r.m.command(numbered(1, "HOME")), "OK ID:1 FREE:31");
  EXPECT_EQ(r.m.command(numbered(3, "MOVE X:10")), "ERR 14 bad line number RESEND:2");
  EXPECT_EQ(r.m.command("N2x HOME*1"), "ERR 14 bad line number RESEND:2");
  EXPECT_EQ(r.m.command("N99999999999 HOME*1"), "ERR 14 bad line number RESEND:2");
  EXPECT_EQ(r.m.command(numbered(2, "MOVE X:10")), "OK ID:2 FREE:30");
}

TEST(Integrity, DuplicateLineIsAnsweredAgainNotRunTwice) {
  Ready r;
  EXPECT_EQ(r.m.command(numbered(1, "HOME")), "OK ID:1 FREE:31");
  r.m.wait_done(1);
  r.m.clear_steps();
  EXPECT_EQ(r.m.command(numbered(2, "MOVE X:10")), "OK ID:2 FREE:31");
  EXPECT_EQ(r.m.command(numbered(2, "MOVE X:10")), "OK ID:2 FREE:31") << "the same answer";
  std::vector<std::string> rest = r.m.wait_done(1);
  ASSERT_EQ(rest.size(), 1u);
  EXPECT_EQ(rest[0], "DONE ID:2 FREE:32");
  r.m.run_for(500000);
  EXPECT_EQ(r.m.pending_lines(), 0u) << "exactly one DONE";
  EXPECT_EQ(r.m.steps(kX).size(), 10u) << "moved once";
}

TEST(Integrity, RefusedCommandDoesNotUseUpItsNumber) {
  Ready r;
  EXPECT_EQ(r.m.command(numbered(1, "HOME")), "OK ID:1 FREE:31");
  EXPECT_EQ(r.m.command(numbered(2, "MOVE X:9999")), "ERR 11 target out of range");
  EXPECT_EQ(r.m.command(numbered(2, "MOVE X:20")), "OK ID:2 FREE:30");
}

TEST(Integrity, CorruptedNumberedLineAsksForAResend) {
  Ready r;
  EXPECT_EQ(r.m.command(numbered(1, "HOME")), "OK ID:1 FREE:31");
  EXPECT_EQ(r.m.command(std::string("N2 MOVE\x01 X:1*5")), "ERR 2 bad character RESEND:2");
  EXPECT_EQ(r.m.command("N2 " + std::string(120, 'A')), "ERR 1 line too long RESEND:2");
}

TEST(Integrity, PlainLinesStillWorkAndIdsFollowOn) {
  Ready r;
  EXPECT_EQ(r.m.command(numbered(1, "HOME")), "OK ID:1 FREE:31");
  EXPECT_EQ(r.m.command("MOVE X:10"), "OK ID:2 FREE:30");
  EXPECT_EQ(r.m.command(numbered(2, "MOVE X:20")), "OK ID:2 FREE:29");
}

TEST(Integrity, NumberedStopIsAnsweredOnceAtRest) {
  Ready r;
  EXPECT_EQ(r.m.command(numbered(1, "HOME")), "OK ID:1 FREE:31");
  r.m.wait_done(1);
  EXPECT_EQ(r.m.command(numbered(2, "STOP")), "OK FREE:32");
  EXPECT_EQ(r.m.command(numbered(2, "STOP")), "OK FREE:32");
  EXPECT_EQ(r.m.command(numbered(3, "MOVE X:5")), "OK ID:3 FREE:31");
}

}  // namespace
}  // namespace fwtest
