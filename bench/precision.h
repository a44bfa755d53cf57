// The paper's precision test: ten lines of generated text written on the virtual machine (with
// the profile's backlash), the drawn trace compared with the intended ink (deviation.h), once
// without and once with the firmware's backlash compensation, in the same run.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "ink/deviation.h"
#include "machine/job.h"
#include "machine/profile.h"
#include "shaping.h"
#include "synth/engine.h"
#include "vm_run.h"

namespace bench {

struct PrecisionOptions {
  std::string engine = "font";
  synth::Options synth;
  size_t lines = 10;    // how many of precision_lines()
  Shaping shaping;      // applied to the job; the deviation is measured against the original
  std::string out_dir;  // the SVG of the worst line goes here ("" = none)
};

nlohmann::json run_precision(const machine::Profile& profile, const PrecisionOptions& options);

// The measurement itself, for any intended ink (handwriting, a drawing): `job` (made from
// `intended`) run on the VM with the profile's backlash and no compensation, with the firmware's
// compensation, and on the same machine without backlash; each trace's deviation from `intended`.
struct VmPrecision {
  VmRun plain, compensated, ideal;
  ink::DeviationReport plain_r, compensated_r, ideal_r;
};
VmPrecision measure_on_vm(const ink::Ink& intended, const machine::Job& job,
                          const machine::Profile& profile);

// The keys both benchmarks report (max_deviation_mm, p99_deviation_mm, compensated, no_backlash,
// targets: the issue-9 tolerances 0.3 mm without and 0.1 mm with compensation, ...); without
// the handwriting's "worst" line.
nlohmann::json precision_json(const VmPrecision& m, const ink::Ink& intended,
                              const machine::Profile& profile);

}  // namespace bench
