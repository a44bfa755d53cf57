#include "output_files.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "ink/ink_json.h"
#include "ink/ink_svg.h"
#include "machine/gcode_export.h"
#include "machine/job_json.h"
#include "machine/preview.h"

namespace app {

namespace {
constexpr size_t kMaxTextBytes = 1 << 20;
}

std::string read_text(const std::string& text, const std::string& file) {
  if (!text.empty() && !file.empty())
    throw std::invalid_argument("give the text or --file, not both");
  if (file.empty()) return text;
  std::ostringstream buf;
  if (file == "-") {
    buf << std::cin.rdbuf();
  } else {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + file);
    buf << in.rdbuf();
  }
  std::string s = buf.str();
  if (s.size() > kMaxTextBytes) {
    throw std::invalid_argument(file + " is " + std::to_string(s.size()) +
                                " bytes; penscript writes at most 1 MiB of text at a time");
  }
  return s;
}

std::string read_file(const std::string& path, const char* what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(std::string("cannot read the ") + what + " " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string page_path(const std::string& path, size_t page, size_t pages) {
  if (path.empty() || pages == 1) return path;
  const size_t dot = path.find_last_of('.');
  const size_t slash = path.find_last_of('/');
  const std::string suffix = "-p" + std::to_string(page + 1);
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return path + suffix;
  return path.substr(0, dot) + suffix + path.substr(dot);
}

void write_file(const std::string& path, const std::string& content) {
  // Written beside the target, then renamed: an interrupted write leaves no half file.
  const std::string partial = path + ".partial";
  {
    std::ofstream out(partial, std::ios::binary);
    if (!out) throw std::runtime_error("cannot write " + path);
    out << content;
    if (!out.flush()) throw std::runtime_error("failed writing " + path);
  }
  std::error_code ec;
  std::filesystem::rename(partial, path, ec);
  if (ec) throw std::runtime_error("cannot write " + path + ": " + ec.message());
}

void save_preview_svg(const machine::Job& job, double page_w_mm, double page_h_mm, bool show_travel,
                      const std::string& path) {
  machine::PreviewOptions po;
  po.page_width_mm = page_w_mm;
  po.page_height_mm = page_h_mm;
  po.show_travel = show_travel;
  ink::save_svg(machine::preview_svg(machine::job_to_ink(job), &job, po), path);
}

void save_trace_svg(const ink::Ink& trace, const ink::Ink& intended, double page_w_mm,
                    double page_h_mm, const std::string& path) {
  machine::PreviewOptions po;
  po.page_width_mm = page_w_mm;
  po.page_height_mm = page_h_mm;
  po.underlay = &intended;
  ink::save_svg(machine::preview_svg(trace, nullptr, po), path);
}

void save_page_files(const PageFiles& f, const std::vector<pipeline::PageJob>& jobs,
                     const machine::Profile& profile, double page_w_mm, double page_h_mm) {
  const size_t n = jobs.size();
  for (size_t i = 0; i < n; ++i) {
    if (!f.ink.empty()) ink::save_json(jobs[i].intended, page_path(f.ink, i, n), false);
    if (!f.job.empty()) machine::save_job(jobs[i].job, page_path(f.job, i, n));
    if (!f.gcode.empty()) {
      machine::GcodeExportOptions go;
      go.servo = f.servo;
      write_file(page_path(f.gcode, i, n), machine::job_to_gcode(jobs[i].job, profile, go));
    }
    if (f.preview && !f.svg.empty()) {
      save_preview_svg(jobs[i].job, page_w_mm, page_h_mm, f.show_travel, page_path(f.svg, i, n));
    }
  }
}

}  // namespace app
