// The long run of issue 10: a many-page document streamed to the virtual machine as fast as it
// simulates, the way `penscript write --vm` streams it (one job per page on one connection, every
// page journaled), with the process's resident memory sampled after each page. Memory must stay
// flat: nothing may keep a copy of every line, reply, move or trace point of a finished page.
#pragma once
#include <cstddef>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "machine/profile.h"
#include "synth/engine.h"

namespace bench {

// The resident set size of this process, in KiB (/proc/self/statm); 0 where there is no /proc.
size_t resident_kib();

// Page `k` (0-based) of the long document: the A5 letter of pages.h with its words rotated by
// page, under a heading "Page k+1.", so every page differs and every run writes the same.
std::string long_page_text(int k);

struct LongRunOptions {
  int pages = 20;
  std::string engine = "font";
  synth::Options synth;
  // The SQLite journal the pages go to, as `penscript write` journals a job (a file, so that the
  // memory measured is what a real run uses).
  std::string journal_path;
  // Called after each page with its row of the result, to print progress.
  std::function<void(const nlohmann::json& page)> on_page;
};

// Writes options.pages A5 pages; per page: moves, strokes intended and drawn, simulated and wall
// seconds, resident KiB after it. Totals, and the growth from the first page to the last. Throws
// std::runtime_error when a page does not finish.
nlohmann::json run_long(const machine::Profile& profile, const LongRunOptions& options);

}  // namespace bench
