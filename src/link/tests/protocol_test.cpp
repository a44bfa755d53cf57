#include "link/protocol.h"

#include <gtest/gtest.h>

namespace {

using link::Message;

TEST(Protocol, ParsesTheMachinesMessages) {
  Message ready = link::parse_message("READY PENSCRIPT 0.3.1 QUEUE:32");
  EXPECT_EQ(ready.kind, Message::Kind::kReady);
  EXPECT_EQ(ready.text, "0.3.1");
  EXPECT_EQ(ready.capacity, 32);
  Message ok = link::parse_message("OK ID:17 FREE:3");
  EXPECT_EQ(ok.kind, Message::Kind::kOk);
  EXPECT_EQ(ok.id, 17);
  EXPECT_EQ(ok.free, 3);
  Message imm = link::parse_message("OK FREE:30");
  EXPECT_EQ(imm.id, -1);
  EXPECT_EQ(imm.free, 30);
  Message done = link::parse_message("DONE ID:9 FREE:31");
  EXPECT_EQ(done.kind, Message::Kind::kDone);
  EXPECT_EQ(done.id, 9);
  Message st = link::parse_message("STATUS MOVING X:10 Y:-2 Z:300 FREE:5 HOMED:1");
  EXPECT_EQ(st.state, "MOVING");
  EXPECT_EQ(st.y, -2);
  EXPECT_EQ(st.z, 300);
  EXPECT_TRUE(st.homed);
  Message lim = link::parse_message("LIMITS X:54343 Y:74722 Z:6792 RATE:1150 ACCEL:3400 QUEUE:32");
  EXPECT_EQ(lim.kind, Message::Kind::kLimits);
  EXPECT_EQ(lim.x, 54343);
  EXPECT_EQ(lim.capacity, 32);
  Message err = link::parse_message("ERR 7 OUT_OF_RANGE X beyond travel");
  EXPECT_EQ(err.kind, Message::Kind::kErr);
  EXPECT_EQ(err.code, "7");
  EXPECT_EQ(err.text, "OUT_OF_RANGE X beyond travel");
  EXPECT_EQ(link::parse_message("hello").kind, Message::Kind::kOther);
  EXPECT_EQ(link::parse_message("OK ID:x FREE:").id, -1);  // malformed numbers are not guessed
}

TEST(Protocol, OnlyAnExactReplyIsTakenForOne) {
  // Replies carry no checksum: a damaged one must not pass for another message.
  EXPECT_TRUE(link::parse_message("OK ID:17 FREE:3").exact);
  EXPECT_TRUE(link::parse_message("OK FREE:3").exact);
  EXPECT_TRUE(link::parse_message("DONE ID:9 FREE:31").exact);
  EXPECT_TRUE(link::parse_message("STATUS IDLE X:0 Y:-2 Z:300 FREE:5 HOMED:1").exact);
  EXPECT_TRUE(link::parse_message("READY PENSCRIPT 0.1.0 QUEUE:16").exact);
  EXPECT_FALSE(link::parse_message("OK ID:17 FREE:3DONE ID:4 FREE:2").exact);  // a lost line end
  EXPECT_FALSE(link::parse_message("DONE ID:9 FREE:31 ID:12").exact);
  EXPECT_FALSE(link::parse_message("DONE ID:09 FREE:31").exact);
  EXPECT_FALSE(link::parse_message("DONE ID:9").exact);
  EXPECT_FALSE(link::parse_message("STATUS IDLF X:0 Y:0 Z:0 FREE:5 HOMED:1").exact);
  EXPECT_FALSE(link::parse_message("STATUS IDLE X:0 Y:0 Z:0 FREE:5 HOMED:3").exact);
  Message resend = link::parse_message("ERR 13 bad checksum RESEND:42");
  EXPECT_TRUE(resend.exact);
  EXPECT_EQ(resend.resend, 42);
  EXPECT_EQ(resend.code, "13");
  EXPECT_TRUE(link::parse_message("ERR 11 target out of range").exact);
  EXPECT_EQ(link::parse_message("ERR 11 target out of range").resend, -1);
  // A flipped bit in the code gives another code with the wrong text: damaged, not a refusal.
  EXPECT_FALSE(link::parse_message("ERR 11 bad checksum RESEND:42").exact);
  EXPECT_FALSE(link::parse_message("ERR 14 bad line numbes RESEND:42").exact);
  EXPECT_FALSE(link::parse_message("ERR 99 bad checksum").exact);
}

TEST(Protocol, NumberedLinesCarryTheFirmwaresCrc) {
  // docs/protocol.md's example; zlib's CRC-32: python3 -c "import zlib; print('%08X' %
  // zlib.crc32(b'N1 HOME'))"
  EXPECT_EQ(link::numbered_line(1, "HOME"), "N1 HOME*E1B8142E\n");
  EXPECT_EQ(link::numbered_line(0, "STATUS"), "N0 STATUS*8013A5E3\n");
  const std::string l = link::numbered_line(1234, "MOVE X:1 Y:2 Z:3");
  EXPECT_EQ(l.rfind("N1234 MOVE X:1 Y:2 Z:3*", 0), 0u);
  EXPECT_EQ(l.size(), l.find('*') + 1 + 8 + 1) << "8 hex digits and the line end";
}

TEST(Protocol, MoveLinesAreThePapersFormat) {
  machine::Move m{1200, 800, 200, machine::MoveKind::kDraw, 0};
  EXPECT_EQ(link::move_line(m), "MOVE X:1200 Y:800 Z:200\n");
  EXPECT_EQ(link::lift_line(2717), "MOVE Z:2717\n");
}

}  // namespace
