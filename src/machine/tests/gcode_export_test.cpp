#include "machine/gcode_export.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "machine/transform.h"

namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) {
    if (!l.empty() && l[0] != ';') out.push_back(l);
  }
  return out;
}

// The text the export writes for a value: page mm of the step-rounded target, 3 decimals.
std::string mm(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

size_t count_prefix(const std::vector<std::string>& lines, const std::string& prefix) {
  size_t n = 0;
  for (const auto& l : lines) n += l.rfind(prefix, 0) == 0;
  return n;
}

const machine::Move& first_of(const machine::Job& job, machine::MoveKind kind) {
  for (const machine::Move& m : job.moves) {
    if (m.kind == kind) return m;
  }
  throw std::logic_error("no such move");
}

TEST(GcodeExport, OneLinePerMoveWithFeedsFromTheProfile) {
  machine::Profile p = machine::default_profile();
  machine::Transform t(p);
  ink::Ink page;
  page.strokes = {{{10, 20, 0}, {12, 20, 0}}, {{30, 20, 0}, {30, 22, 0}}};
  machine::Job job = t.build_job(page);
  std::vector<std::string> lines = lines_of(machine::job_to_gcode(job, p));
  ASSERT_GE(lines.size(), 4u);
  EXPECT_EQ(lines[0], "G21");
  EXPECT_EQ(lines[1], "G90");
  EXPECT_EQ(lines.back(), "M2");
  // 1150 steps/s at 339.65 steps/mm = 203 mm/min.
  EXPECT_EQ(count_prefix(lines, "G1 X"), 2u);
  const machine::Move& draw = first_of(job, machine::MoveKind::kDraw);
  EXPECT_NEAR(job.page_x_mm(draw), 12, 0.002);
  const std::string draw_line = "G1 X" + mm(job.page_x_mm(draw)) + " Y" + mm(job.page_y_mm(draw)) +
                                " Z" + mm(job.z_mm(draw)) + " F203";
  EXPECT_NE(std::find(lines.begin(), lines.end(), draw_line), lines.end()) << draw_line;
  size_t travels = 0;
  for (const machine::Move& m : job.moves) travels += m.kind == machine::MoveKind::kTravel;
  EXPECT_GT(travels, 2u) << "the 18 mm travel climbs, goes level and comes down";
  EXPECT_EQ(count_prefix(lines, "G0 X"), travels);
  // A travel carries its Z: the ramped travel's height changes on the way.
  const machine::Move& travel = job.moves[0];
  EXPECT_NE(std::find(lines.begin(), lines.end(),
                      "G0 X" + mm(job.page_x_mm(travel)) + " Y" + mm(job.page_y_mm(travel)) + " Z" +
                          mm(job.z_mm(travel))),
            lines.end());
  // Pen lowered twice at the down height, lifted twice (plus up at the start).
  const machine::Move& lower = first_of(job, machine::MoveKind::kLower);
  EXPECT_EQ(count_prefix(lines, "G1 Z" + mm(job.z_mm(lower)) + " F203"), 2u);
  EXPECT_EQ(count_prefix(lines, "G0 Z"), 3u);
  EXPECT_NEAR(job.z_mm(lower), 10.4, 0.003);
}

TEST(GcodeExport, ServoDialect) {
  machine::Profile p = machine::default_profile();
  machine::Transform t(p);
  ink::Ink page;
  page.strokes = {{{10, 20, 0}, {12, 20, 0}}};
  machine::GcodeExportOptions opt;
  opt.servo = true;
  opt.servo_down = 30;
  machine::Job job = t.build_job(page);
  std::vector<std::string> lines = lines_of(machine::job_to_gcode(job, p, opt));
  EXPECT_EQ(count_prefix(lines, "M3 S30"), 1u);
  EXPECT_EQ(count_prefix(lines, "M5"), 2u);
  EXPECT_EQ(count_prefix(lines, "G1 Z"), 0u);
  const machine::Move& draw = first_of(job, machine::MoveKind::kDraw);
  EXPECT_NE(std::find(lines.begin(), lines.end(),
                      "G1 X" + mm(job.page_x_mm(draw)) + " Y" + mm(job.page_y_mm(draw)) + " F203"),
            lines.end());
}

}  // namespace
