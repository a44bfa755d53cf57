#include "speed.h"

#include <algorithm>
#include <cmath>

#include "machine/job_time.h"
#include "machine/transform.h"
#include "pages.h"
#include "svg_canvas.h"
#include "vm_run.h"

namespace bench {

namespace {

using nlohmann::json;

machine::Profile with_planner(machine::Profile p, fw::PlannerMode mode) {
  p.firmware.planner = mode;
  return p;
}

// One straight pen-down move from a to b (page mm), as a single MOVE.
double straight_line_speed(const machine::Profile& profile, double ax, double ay, double bx,
                           double by) {
  ink::Ink line;
  line.strokes.push_back({{ax, ay, 0}, {bx, by, 0}});
  machine::TransformOptions to;
  to.max_segment_mm = 1e6;  // one move, as the paper's firmware would get it
  const machine::Job job = machine::Transform(profile, to).build_job(line);
  const VmRun run = run_on_vm(job, profile);
  return max_trace_speed(run.trace, 5.0);
}

std::string bars_svg(const std::vector<std::pair<std::string, double>>& bars,
                     const std::string& title) {
  double top = 0;
  for (const auto& b : bars) top = std::max(top, b.second);
  const double w = 160, row = 12, h = 16 + row * static_cast<double>(bars.size());
  SvgCanvas svg(0, 0, w, h, 800);
  svg.text(2, 7, 5, title);
  for (size_t i = 0; i < bars.size(); ++i) {
    const double y = 12 + row * static_cast<double>(i);
    const double len = top > 0 ? 95 * bars[i].second / top : 0;
    svg.rect(50, y, len, row * 0.7, i == 0 ? "#1a3fb0" : "#9aa7c7");
    svg.text(48, y + 6, 4.5, bars[i].first, "end");
    char v[32];
    std::snprintf(v, sizeof v, "%.0f s", bars[i].second);
    svg.text(52 + len, y + 6, 4.5, v);
  }
  return svg.str();
}

}  // namespace

double max_trace_speed(const ink::Ink& trace, double window_mm) {
  double best = 0;
  for (const ink::Stroke& s : trace.strokes) {
    std::vector<double> along(s.size(), 0);
    for (size_t i = 1; i < s.size(); ++i) {
      along[i] = along[i - 1] + std::hypot(s[i].x - s[i - 1].x, s[i].y - s[i - 1].y);
    }
    size_t j = 0;
    for (size_t i = 0; i < s.size(); ++i) {
      if (j < i) j = i;
      while (j < s.size() && along[j] - along[i] < window_mm) ++j;
      if (j == s.size()) break;
      const double dt = s[j].t - s[i].t;
      if (dt > 0) best = std::max(best, (along[j] - along[i]) / dt);
    }
  }
  return best;
}

nlohmann::json junctions_json(const vm::JunctionStats& s) {
  json turns = json::object();
  for (int t = 0; t < static_cast<int>(vm::Turn::kCount); ++t) {
    const uint64_t n = s.by_turn[t];
    turns[vm::turn_name(static_cast<vm::Turn>(t))] = {
        {"junctions", n},
        {"at_rest", s.rest_by_turn[t]},
        {"mean_speed_steps_s", n > 0 ? s.speed_sum_by_turn[t] / static_cast<double>(n) : 0.0}};
  }
  return {{"junctions", s.junctions},
          {"at_speed", s.junctions - s.at_rest},
          {"at_rest", s.at_rest},
          {"at_rest_pen_touches_or_leaves_paper", s.rest_pen},
          {"at_rest_lift_to_travel_or_travel_to_drop", s.rest_pen_up},
          {"at_rest_backlash_takeup", s.rest_takeup},
          {"at_rest_other", s.rest_other},
          {"xy_by_turn", turns},
          {"max_rate_jump_steps_s", {s.max_rate_jump[0], s.max_rate_jump[1], s.max_rate_jump[2]}},
          {"max_rate_jump_at_command", s.max_jump_block_id}};
}

double max_rate_jump(const vm::JunctionStats& s) {
  return *std::max_element(s.max_rate_jump.begin(), s.max_rate_jump.end());
}

bool rate_jumps_within_jerk(const vm::JunctionStats& s, const machine::Profile& profile) {
  for (int a = 0; a < 3; ++a) {
    if (s.max_rate_jump[a] > profile.axes[a].jerk * 1.001) return false;
  }
  return true;
}

PageTiming time_page(const ink::Ink& page, const machine::Profile& profile,
                     const VmRunOptions& options, const machine::TransformOptions& transform) {
  const machine::Job job = machine::Transform(profile, transform).build_job(page);
  const VmRun run = run_on_vm(job, profile, options);
  PageTiming t;
  t.time_s = run.job_time_s;
  t.lower_bound_s = lower_bound(job, profile).total_s;
  t.estimate_s = machine::job_time_s(job, profile);
  t.underruns = run.underruns;
  t.moves = job.moves.size();
  const machine::JobSummary s = job.summary();
  t.pen_down_mm = s.pen_down_mm;
  t.travel_mm = s.travel_mm;
  t.min_travel_clearance_mm = run.min_travel_clearance_mm;
  t.junctions = run.junctions;
  t.trace = run.trace;
  return t;
}

json run_speed(const machine::Profile& profile, const SpeedOptions& options) {
  json j;
  j["benchmark"] = "speed";
  const machine::AxisProfile& x = profile.axes[0];
  j["profile_max_speed_mm_min"] = 60.0 * x.max_rate / x.steps_per_mm();
  // The paper's maximum speed: a long straight move along X, Y, and the diagonal, from the trace.
  const double len = options.tiny ? 20 : 100;
  const double vx = straight_line_speed(profile, 10, 30, 10 + len, 30);
  j["max_speed_mm_min"] = 60 * vx;
  if (!options.tiny) {
    j["max_speed_y_mm_min"] = 60 * straight_line_speed(profile, 20, 20, 20, 20 + len);
    j["max_speed_diagonal_mm_min"] =
        60 *
        straight_line_speed(profile, 10, 20, 10 + len / std::sqrt(2.0), 20 + len / std::sqrt(2.0));
  }

  std::unique_ptr<synth::Engine> engine = synth::make_engine(options.engine);
  const std::string& text = options.tiny ? tiny_text() : page_text();
  const ink::Ink written = write_a5_page(*engine, text, options.synth);
  const ink::Ink page = apply_shaping(written, options.shaping, {}, line_pitch_mm(options.synth));
  VmRunOptions vo;
  vo.compensate_backlash = options.compensate_backlash;
  machine::TransformOptions to;
  to.ramp_travel = options.ramp_travel;
  const PageTiming look =
      time_page(page, with_planner(profile, fw::PlannerMode::kLookAhead), vo, to);
  const PageTiming stop =
      time_page(page, with_planner(profile, fw::PlannerMode::kStopAndGo), vo, to);
  // The paper's machine on the same text: no shaping, every lift straight to the up height,
  // stop-and-go. The 2x target is against this.
  machine::TransformOptions flat;
  flat.ramp_travel = false;
  const PageTiming paper =
      time_page(written, with_planner(profile, fw::PlannerMode::kStopAndGo), vo, flat);

  j["engine"] = options.engine;
  j["shaping"] = shaping_name(options.shaping);
  j["page"] = {{"text_chars", page.text.size()},
               {"strokes", page.strokes.size()},
               {"moves", look.moves},
               {"pen_down_mm", look.pen_down_mm},
               {"travel_mm", look.travel_mm}};
  j["page_time_s"] = look.time_s;
  j["stop_and_go_page_time_s"] = stop.time_s;
  j["paper_page_time_s"] = paper.time_s;
  j["speedup_vs_paper"] = look.time_s > 0 ? paper.time_s / look.time_s : 0;
  j["ramp_travel"] = options.ramp_travel;
  j["lower_bound_s"] = look.lower_bound_s;
  j["rest_to_rest_estimate_s"] = look.estimate_s;
  j["speedup_vs_stop_and_go"] = look.time_s > 0 ? stop.time_s / look.time_s : 0;
  j["ratio_to_lower_bound"] = look.lower_bound_s > 0 ? look.time_s / look.lower_bound_s : 0;
  j["stop_and_go_ratio_to_lower_bound"] =
      look.lower_bound_s > 0 ? stop.time_s / look.lower_bound_s : 0;
  j["pen_up_z_mm"] = profile.pen.up_z_mm;
  j["drawn_strokes"] = look.trace.strokes.size();
  j["min_travel_clearance_mm"] =
      std::min(look.min_travel_clearance_mm, stop.min_travel_clearance_mm);
  j["compensate_backlash"] = options.compensate_backlash;
  j["junction_rule"] = profile.firmware.junction == fw::JunctionRule::kDeviation ? "deviation"
                       : profile.firmware.junction == fw::JunctionRule::kJerk    ? "jerk"
                                                                                 : "both";
  j["jerk_steps_s"] = {profile.axes[0].jerk, profile.axes[1].jerk, profile.axes[2].jerk};
  j["junctions"] = junctions_json(look.junctions);
  j["max_rate_jump_steps_s"] = max_rate_jump(look.junctions);
  j["stop_and_go_junctions_at_rest"] = stop.junctions.at_rest;
  j["underruns"] = look.underruns;
  j["stop_and_go_underruns"] = stop.underruns;
  j["targets"] = {{"speedup_ge_2", paper.time_s >= 2 * look.time_s},
                  {"within_1.5_of_lower_bound", look.time_s <= 1.5 * look.lower_bound_s},
                  {"underruns_zero", look.underruns == 0},
                  {"rate_jumps_within_jerk", rate_jumps_within_jerk(look.junctions, profile)}};
  if (!options.out_dir.empty()) {
    const std::string path = options.out_dir + "/bench-speed-page-time.svg";
    write_text_file(path, bars_svg({{"look-ahead", look.time_s},
                                    {"stop-and-go", stop.time_s},
                                    {"the paper's", paper.time_s},
                                    {"lower bound", look.lower_bound_s}},
                                   "A5 page time (simulated machine seconds)"));
    j["svg"] = path;
  }
  return j;
}

}  // namespace bench
