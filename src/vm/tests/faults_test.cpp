#include "vm/faults.h"

#include <gtest/gtest.h>

namespace {

TEST(FaultSpec, EmptyIsNoFaults) {
  EXPECT_FALSE(vm::parse_faults("").any());
}

TEST(FaultSpec, ParsesEveryKey) {
  vm::FaultSpec s = vm::parse_faults(
      "drop=0.01,corrupt=0.02,dup=0.005,reset-at=30,reset-at=45.5,close-at=60,switch-at=y@12.5,"
      "skip=0.001,seed=7");
  EXPECT_DOUBLE_EQ(s.drop, 0.01);
  EXPECT_DOUBLE_EQ(s.corrupt, 0.02);
  EXPECT_DOUBLE_EQ(s.dup, 0.005);
  EXPECT_DOUBLE_EQ(s.skip, 0.001);
  ASSERT_EQ(s.reset_at_s.size(), 2u);
  EXPECT_DOUBLE_EQ(s.reset_at_s[1], 45.5);
  ASSERT_EQ(s.close_at_s.size(), 1u);
  ASSERT_EQ(s.switch_at.size(), 1u);
  EXPECT_EQ(s.switch_at[0].axis, 1);
  EXPECT_DOUBLE_EQ(s.switch_at[0].at_s, 12.5);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_TRUE(s.any());
}

TEST(FaultSpec, ParsesFaultsPlacedByMoveNumber) {
  const vm::FaultSpec s =
      vm::parse_faults("reset-after-move=120,reset-after-move=7,close-after-move=300");
  EXPECT_EQ(s.reset_after_move, (std::vector<uint64_t>{120, 7}));
  EXPECT_EQ(s.close_after_move, (std::vector<uint64_t>{300}));
  EXPECT_TRUE(s.any());
  const vm::FaultSpec back = vm::parse_faults(vm::to_string(s));
  EXPECT_EQ(back.reset_after_move, s.reset_after_move);
  EXPECT_EQ(back.close_after_move, s.close_after_move);
}

TEST(FaultSpec, RoundTripsThroughItsSpelling) {
  vm::FaultSpec s = vm::parse_faults("dup=0.25,switch-at=z@1.5,close-at=3,seed=99");
  vm::FaultSpec back = vm::parse_faults(vm::to_string(s));
  EXPECT_DOUBLE_EQ(back.dup, 0.25);
  EXPECT_EQ(back.switch_at.at(0).axis, 2);
  EXPECT_DOUBLE_EQ(back.close_at_s.at(0), 3);
  EXPECT_EQ(back.seed, 99u);
}

TEST(FaultSpec, BadInputGivesAClearError) {
  auto message = [](const std::string& text) {
    try {
      vm::parse_faults(text);
    } catch (const vm::FaultSpecError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("drop=2").find("0..1"), std::string::npos);
  EXPECT_NE(message("drop=abc").find("not a number"), std::string::npos);
  EXPECT_NE(message("drop=").find("needs a value"), std::string::npos);
  EXPECT_NE(message("drop").find("key=value"), std::string::npos);
  EXPECT_NE(message("flood=1").find("unknown key 'flood'"), std::string::npos);
  EXPECT_NE(message("switch-at=12").find("AXIS@SECONDS"), std::string::npos);
  EXPECT_NE(message("switch-at=w@1").find("AXIS@SECONDS"), std::string::npos);
  EXPECT_NE(message("reset-at=-1").find("reset-at"), std::string::npos);
  EXPECT_NE(message("seed=1.5").find("whole number"), std::string::npos);
  EXPECT_NE(message("drop=nan").find("not a number"), std::string::npos);
  EXPECT_NE(message("reset-after-move=0").find("move number"), std::string::npos);
  EXPECT_NE(message("close-after-move=2.5").find("move number"), std::string::npos);
}

}  // namespace
