#include "precision.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ink/deviation.h"
#include "machine/transform.h"
#include "pages.h"
#include "svg_canvas.h"
#include "vm_run.h"

namespace bench {

namespace {

using nlohmann::json;

json worst_json(const ink::DeviationReport& r, const LinePage& page) {
  const ink::DeviationSample& w = r.worst;
  json j = {{"distance_mm", w.distance_mm},
            {"x_mm", w.x},
            {"y_mm", w.y},
            {"kind",
             w.drawn ? "drawn point away from the intended ink" : "intended point the pen missed"}};
  if (w.stroke >= 0 && static_cast<size_t>(w.stroke) < page.stroke_line.size()) {
    const int line = page.stroke_line[static_cast<size_t>(w.stroke)];
    int first = w.stroke;
    while (first > 0 && page.stroke_line[static_cast<size_t>(first - 1)] == line) --first;
    j["line"] = line + 1;
    j["stroke_in_line"] = w.stroke - first + 1;
    j["along_stroke_mm"] = w.along_mm;
    j["line_text"] = page.lines[static_cast<size_t>(line)];
  }
  return j;
}

json report_json(const ink::DeviationReport& r, const ink::Ink& intended, const VmRun& run) {
  // The same after the best translation: the shape error without the page's registration.
  const auto [dx, dy] = ink::best_shift(intended, run.trace);
  ink::Ink shifted = run.trace;
  ink::translate(shifted, -dx, -dy);
  const ink::DeviationReport a = ink::measure_deviation(intended, shifted);
  return {{"registration_shift_mm", {dx, dy}},
          {"aligned_max_deviation_mm", a.max_mm},
          {"aligned_p99_deviation_mm", a.p99_mm},
          {"max_deviation_mm", r.max_mm},
          {"p99_deviation_mm", r.p99_mm},
          {"p95_deviation_mm", r.p95_mm},
          {"mean_deviation_mm", r.mean_mm},
          {"drawn_to_intended_max_mm", r.drawn_to_intended_max_mm},
          {"intended_to_drawn_max_mm", r.intended_to_drawn_max_mm},
          {"samples", r.samples},
          {"drawn_strokes", run.trace.strokes.size()},
          {"job_time_s", run.job_time_s},
          {"underruns", run.underruns}};
}

// The worst line: intended ink (grey, wide), drawn trace (blue), each large deviation as a red
// whisker from the sample toward its nearest point, magnified so that 0.1 mm shows.
std::string worst_line_svg(const LinePage& page, const ink::Ink& trace,
                           const ink::DeviationReport& r, double magnify,
                           const std::string& title) {
  int line = 0;
  if (r.worst.stroke >= 0) line = page.stroke_line[static_cast<size_t>(r.worst.stroke)];
  ink::Ink intended;
  for (size_t i = 0; i < page.ink.strokes.size(); ++i) {
    if (page.stroke_line[i] == line) intended.strokes.push_back(page.ink.strokes[i]);
  }
  ink::Box box = ink::bounds(intended);
  const double m = 2.0;
  const double x0 = box.min_x - m, y0 = box.min_y - m - 3, w = box.width() + 2 * m,
               h = box.height() + 2 * m + 3;
  ink::Ink drawn;  // the trace's strokes that fall in this line's box
  for (const ink::Stroke& s : trace.strokes) {
    if (s.empty()) continue;
    const ink::Point& p = s[s.size() / 2];
    if (p.x >= x0 && p.x <= x0 + w && p.y >= y0 && p.y <= y0 + h) drawn.strokes.push_back(s);
  }
  SvgCanvas svg(x0, y0, w, h, 1600);
  svg.ink(intended, "#b0b0b0", 0.30);
  svg.ink(drawn, "#1a3fb0", 0.06);
  for (const ink::DeviationSample& s : r.large) {
    if (s.stroke < 0 || page.stroke_line[static_cast<size_t>(s.stroke)] != line) continue;
    svg.line(s.near_x, s.near_y, s.near_x + magnify * (s.x - s.near_x),
             s.near_y + magnify * (s.y - s.near_y), "#d02020", 0.04, 0.8);
  }
  svg.circle(r.worst.x, r.worst.y, 0.6, "#d02020", 0.08);
  svg.text(x0 + 0.5, y0 + 1.8, 1.4, title);
  return svg.str();
}

}  // namespace

json run_precision(const machine::Profile& profile, const PrecisionOptions& options) {
  const std::vector<std::string>& all = precision_lines();
  if (options.lines == 0 || options.lines > all.size()) {
    throw std::invalid_argument("precision: between 1 and " + std::to_string(all.size()) +
                                " lines");
  }
  std::unique_ptr<synth::Engine> engine = synth::make_engine(options.engine);
  const std::vector<std::string> lines(all.begin(), all.begin() + static_cast<long>(options.lines));
  const LinePage page = write_line_page(*engine, lines, options.synth);
  const ink::Ink shaped =
      apply_shaping(page.ink, options.shaping, page.stroke_line, line_pitch_mm(options.synth));
  const machine::Job job = machine::Transform(profile).build_job(shaped);

  const VmPrecision m = measure_on_vm(page.ink, job, profile);
  const ink::DeviationReport& r_plain = m.plain_r;
  const ink::DeviationReport& r_comp = m.compensated_r;

  json j = precision_json(m, page.ink, profile);
  j["worst"] = worst_json(r_plain, page);
  j["compensated"]["worst"] = worst_json(r_comp, page);
  j["no_backlash"]["worst"] = worst_json(m.ideal_r, page);
  j["benchmark"] = "precision";
  j["engine"] = options.engine;
  j["shaping"] = shaping_name(options.shaping);
  j["lines"] = lines.size();
  if (!options.out_dir.empty()) {
    const double magnify = 10;
    const std::string a = options.out_dir + "/bench-precision-worst-line.svg";
    const std::string b = options.out_dir + "/bench-precision-worst-line-compensated.svg";
    char title[160];
    std::snprintf(title, sizeof title,
                  "no compensation: max %.3f mm, p99 %.3f mm (red: deviations x%.0f)",
                  r_plain.max_mm, r_plain.p99_mm, magnify);
    write_text_file(a, worst_line_svg(page, m.plain.trace, r_plain, magnify, title));
    std::snprintf(title, sizeof title,
                  "backlash compensation: max %.3f mm, p99 %.3f mm (red: deviations x%.0f)",
                  r_comp.max_mm, r_comp.p99_mm, magnify);
    write_text_file(b, worst_line_svg(page, m.compensated.trace, r_comp, magnify, title));
    j["svg"] = {a, b};
  }
  return j;
}

VmPrecision measure_on_vm(const ink::Ink& intended, const machine::Job& job,
                          const machine::Profile& profile) {
  VmRunOptions plain, compensated;
  compensated.compensate_backlash = true;
  // The same machine without any backlash: what is left is step rounding and the planner.
  machine::Profile ideal = profile;
  for (machine::AxisProfile& a : ideal.axes) a.backlash_mm = 0;
  VmPrecision m;
  m.plain = run_on_vm(job, profile, plain);
  m.compensated = run_on_vm(job, profile, compensated);
  m.ideal = run_on_vm(job, ideal, plain);
  m.plain_r = ink::measure_deviation(intended, m.plain.trace);
  m.compensated_r = ink::measure_deviation(intended, m.compensated.trace);
  m.ideal_r = ink::measure_deviation(intended, m.ideal.trace);
  return m;
}

json precision_json(const VmPrecision& m, const ink::Ink& intended,
                    const machine::Profile& profile) {
  const ink::DeviationReport& r_plain = m.plain_r;
  const ink::DeviationReport& r_comp = m.compensated_r;
  json j = report_json(r_plain, intended, m.plain);
  j["strokes"] = intended.strokes.size();
  j["pen_down_mm"] = ink::pen_down_length(intended);
  j["moves"] = m.plain.moves;
  j["backlash_mm"] = {profile.axes[0].backlash_mm, profile.axes[1].backlash_mm,
                      profile.axes[2].backlash_mm};
  j["compensated"] = report_json(r_comp, intended, m.compensated);
  j["no_backlash"] = report_json(m.ideal_r, intended, m.ideal);
  j["compensated_max_deviation_mm"] = r_comp.max_mm;
  j["compensated_p99_deviation_mm"] = r_comp.p99_mm;
  j["compensation_max_ratio"] = r_plain.max_mm > 0 ? r_comp.max_mm / r_plain.max_mm : 0;
  j["compensation_job_time_ratio"] =
      m.plain.job_time_s > 0 ? m.compensated.job_time_s / m.plain.job_time_s : 0;
  j["targets"] = {{"max_uncompensated_le_0.3_mm", r_plain.max_mm <= 0.3},
                  {"max_compensated_le_0.1_mm", r_comp.max_mm <= 0.1},
                  {"underruns_zero", m.plain.underruns == 0 && m.compensated.underruns == 0}};
  return j;
}

}  // namespace bench
