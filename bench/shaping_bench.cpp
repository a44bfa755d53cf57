#include "shaping_bench.h"

#include <iterator>

#include "ink/deviation.h"
#include "machine/transform.h"
#include "pages.h"
#include "shaping.h"
#include "speed.h"
#include "vm_run.h"

namespace bench {

using nlohmann::json;

json run_shaping(const machine::Profile& profile, const ShapingBenchOptions& options) {
  std::unique_ptr<synth::Engine> engine = synth::make_engine(options.engine);
  const double pitch = line_pitch_mm(options.synth);
  const ink::Ink page =
      write_a5_page(*engine, options.tiny ? tiny_text() : page_text(), options.synth);
  std::vector<std::string> lines = precision_lines();
  if (options.tiny) lines.resize(1);
  const LinePage ten = write_line_page(*engine, lines, options.synth);

  machine::Profile low = profile;
  low.pen.up_z_mm = options.low_up_z_mm >= 0 ? options.low_up_z_mm : profile.pen.contact_z_mm - 0.5;
  if (low.pen.up_z_mm >= low.pen.contact_z_mm) {
    throw std::invalid_argument("the low pen-up height must be above the contact height");
  }
  struct Variant {
    std::string name, shaping;
    const machine::Profile* profile;
    bool ramp;  // machine::TransformOptions::ramp_travel
  };
  // The last is what `penscript write` does by default.
  const Variant variants[] = {{"none", "none", &profile, false},
                              {"simplify", "simplify", &profile, false},
                              {"order", "order", &profile, false},
                              {"simplify+order", "all", &profile, false},
                              {"low lift", "none", &low, false},
                              {"simplify+order+low lift", "all", &low, false},
                              {"ramped travel", "none", &profile, true},
                              {"simplify+order+ramped travel", "all", &profile, true}};
  json j;
  j["benchmark"] = "shaping";
  j["low_lift_up_z_mm"] = low.pen.up_z_mm;
  double base_time = 0;
  for (const Variant& v : variants) {
    const Shaping s = shaping_from_name(v.shaping, *v.profile);
    const ink::Ink shaped_page = apply_shaping(page, s, {}, pitch);
    machine::TransformOptions to;
    to.ramp_travel = v.ramp;
    const PageTiming t = time_page(shaped_page, *v.profile, {}, to);
    // The paper's stop-and-go on the same shaped job, for the first and the last variant: the
    // speed-up that shaping leaves to the planner (both get the same job).
    const bool with_stop = &v == &variants[0] || &v == &variants[std::size(variants) - 1];
    machine::Profile stop_profile = *v.profile;
    stop_profile.firmware.planner = fw::PlannerMode::kStopAndGo;
    const double stop_s = with_stop ? time_page(shaped_page, stop_profile, {}, to).time_s : 0;
    const ink::Ink shaped_lines = apply_shaping(ten.ink, s, ten.stroke_line, pitch);
    VmRunOptions comp;
    comp.compensate_backlash = true;
    const machine::Job job = machine::Transform(*v.profile, to).build_job(shaped_lines);
    const VmRun run = run_on_vm(job, *v.profile, comp);
    const ink::DeviationReport d = ink::measure_deviation(ten.ink, run.trace);
    if (v.name == "none") base_time = t.time_s;
    json row = {{"name", v.name},
                {"pen_up_z_mm", v.profile->pen.up_z_mm},
                {"ramp_travel", v.ramp},
                {"page_time_s", t.time_s},
                {"page_time_ratio", base_time > 0 ? t.time_s / base_time : 1},
                {"lower_bound_s", t.lower_bound_s},
                {"ratio_to_lower_bound", t.time_s / t.lower_bound_s},
                {"moves", t.moves},
                {"travel_mm", t.travel_mm},
                {"underruns", t.underruns},
                {"compensated_max_deviation_mm", d.max_mm},
                {"compensated_p99_deviation_mm", d.p99_mm},
                {"page_strokes", shaped_page.strokes.size()},
                {"page_drawn_strokes", t.trace.strokes.size()},
                {"lines_drawn_strokes", run.trace.strokes.size()},
                {"lines_strokes", shaped_lines.strokes.size()},
                {"min_travel_clearance_mm", t.min_travel_clearance_mm}};
    if (with_stop) {
      row["stop_and_go_page_time_s"] = stop_s;
      row["speedup_vs_stop_and_go"] = t.time_s > 0 ? stop_s / t.time_s : 0;
    }
    j["variants"].push_back(row);
  }
  return j;
}

}  // namespace bench
