// The files the commands read and write for a person: the text to write, and outputs per page.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "ink/ink.h"
#include "machine/job.h"
#include "machine/profile.h"
#include "pipeline/page_job.h"

namespace app {

// The text given on the command line, or read from `file` ('-': standard input), at most 1 MiB.
// Throws std::invalid_argument for both or too much, std::runtime_error for a file not readable.
std::string read_text(const std::string& text, const std::string& file);

// A whole file (a template, a CSV); std::runtime_error "cannot read the WHAT PATH" if it cannot be.
std::string read_file(const std::string& path, const char* what);

// out.svg -> out.svg for a single page, out-p2.svg for the second of several.
std::string page_path(const std::string& path, size_t page, size_t pages);

// Written whole or not at all (beside the target, then renamed); throws std::runtime_error saying
// which file could not be written.
void write_file(const std::string& path, const std::string& content);

// The job's preview (what is drawn, pen-up travel dashed with `show_travel`) on a page this size.
void save_preview_svg(const machine::Job& job, double page_w_mm, double page_h_mm, bool show_travel,
                      const std::string& path);

// What the virtual machine drew over the intended ink, faint beneath it.
void save_trace_svg(const ink::Ink& trace, const ink::Ink& intended, double page_w_mm,
                    double page_h_mm, const std::string& path);

// The files a command saves of its planned pages (empty: not asked for), each page its own file.
struct PageFiles {
  std::string ink, job, gcode, svg;  // the intended ink, the job in steps, G-code, a preview
  bool servo = false;                // G-code pen as servo M3/M5
  bool show_travel = false;          // the preview draws pen-up travel
  bool preview = true;  // false: a VM run, whose picture is made from its trace after writing
};
void save_page_files(const PageFiles& files, const std::vector<pipeline::PageJob>& jobs,
                     const machine::Profile& profile, double page_w_mm, double page_h_mm);

}  // namespace app
