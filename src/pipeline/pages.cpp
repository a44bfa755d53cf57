#include "pipeline/pages.h"

#include "machine/shaping.h"

namespace pipeline {

PageFormat page_format(const PageOptions& options, const machine::Profile& profile) {
  PageFormat f;
  f.size = text::page_size(options.page, profile.axes[0].travel_mm - profile.page_offset_x_mm,
                           profile.axes[1].travel_mm - profile.page_offset_y_mm);
  text::PageOptions& p = f.layout.page;
  p.width_mm = f.size.width_mm;
  p.height_mm = f.size.height_mm;
  p.margin_top_mm = p.margin_right_mm = p.margin_bottom_mm = p.margin_left_mm = options.margin_mm;
  p.line_spacing_mm = options.line_spacing_mm;
  p.align = text::align_from_string(options.align);
  f.layout.chars_per_line = options.chars_per_line;
  return f;
}

TextPages write_text_pages(const std::string& text, synth::Engine& engine,
                           const synth::Options& options, const PageOptions& page,
                           const machine::Profile& profile) {
  TextPages out;
  out.format = page_format(page, profile);
  text::Layout layout = text::lay_out(text, engine, options, out.format.layout);
  out.lines = layout.lines;
  out.shrunk_lines = layout.shrunk_lines;
  const double pitch = text::line_pitch_mm(out.format.layout.page, options.x_height_mm);
  const machine::ShapeOptions shape = machine::shape_options(profile);
  for (text::PageInk& p : layout.pages) {
    out.page_lines.push_back(p.lines.size());
    out.pages.push_back(page.shaping ? machine::shape_page(p.ink, shape, pitch) : std::move(p.ink));
  }
  return out;
}

}  // namespace pipeline
