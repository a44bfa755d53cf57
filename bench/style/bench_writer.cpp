#include "bench_writer.h"

#include <algorithm>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "ink/ink_json.h"
#include "ink/ink_svg.h"
#include "synth/rnn/adapt.h"
#include "synth/rnn/style_file.h"

namespace style_bench {
namespace {

using Records = std::vector<synth::corpus::Record>;

std::vector<synth::rnn::StyleSample> samples_of(const Records& lines, const std::string& tag) {
  std::vector<synth::rnn::StyleSample> samples;
  for (size_t i = 0; i < lines.size(); ++i) {
    synth::rnn::StyleSample s;
    s.text = lines[i].text;
    s.ink = synth::corpus::ink_from_record(lines[i]);
    s.x_height = kXh;
    s.label = tag + " line " + std::to_string(i);
    samples.push_back(s);
  }
  return samples;
}

std::string losses(const synth::rnn::AdaptResult& r) {
  std::ostringstream note;
  note << std::fixed << std::setprecision(3) << "held-out " << r.heldout_before << " -> "
       << r.heldout_after << " nats/pt (step " << r.best_step << " of " << r.steps << ")";
  return note.str();
}

// The style file at `path` without its priming line: the fitted vector alone.
std::string vector_only(const std::string& path, const synth::rnn::ModelFile& base) {
  synth::rnn::StyleFile style = synth::rnn::load_style_file(path, base);
  style.priming = {};
  const std::string out =
      path.substr(0, path.size() - std::string(".psstyle").size()) + "-unprimed.psstyle";
  synth::rnn::save_style_file(style, out);
  return out;
}

}  // namespace

void bench_writer(BenchContext& ctx, const Writer& writer, Figure& figure) {
  const BenchArgs& a = ctx.args;
  const Records eval(writer.lines.end() - std::ptrdiff_t(a.eval), writer.lines.end());
  const Records pool(writer.lines.begin(), writer.lines.end() - std::ptrdiff_t(a.eval));
  std::vector<std::string> texts;
  for (const auto& r : eval) texts.push_back(r.text);
  const std::vector<ink::Ink> own_lines = inks(eval, ctx.rate_hz);
  const Union own = mean_union(own_lines, kXh);
  const int id = writer.id;
  const std::string tag = "w" + std::to_string(id);
  ctx.results.add_own(id, inks(pool, ctx.rate_hz), own_lines, own);

  synth::Options o;
  o.seed = 11;
  o.x_height_mm = kXh;
  auto write = [&](synth::Engine& engine, const std::string& style) {
    synth::Options so = o;
    so.style = style;
    return engine.write_lines(texts, so);
  };
  const auto base_lines = write(*ctx.engine, "none");
  ctx.results.add(id, "pretrained", 0, base_lines, own, {}, "");
  if (ctx.baseline)
    ctx.results.add(id, "before-style: pretrained", 0, write(*ctx.baseline, "none"), own, {}, "");
  const bool styled = ctx.model.header.value("style", 0) > 0;
  const std::string train_name = "post-trained (" + trainable_name(a.tuning.trainable) + ")";
  size_t figure_n = 0;
  for (size_t n : a.sizes)
    if (n <= pool.size() && (figure_n != 10)) figure_n = n;
  for (size_t n : a.sizes) {
    if (n > pool.size()) {
      std::cout << "| " << id << " | " << n << " | (only " << pool.size()
                << " lines besides the reference) | | | | | | |\n";
      continue;
    }
    ctx.results.also_at(id, n);
    const auto samples = samples_of(Records(pool.begin(), pool.begin() + std::ptrdiff_t(n)), tag);
    std::map<std::string, Timing> times;
    auto adapt = [&](synth::rnn::AdaptOptions ao, const std::string& model,
                     const std::string& what) {
      ao.model_path = model;
      ao.style = "bench-" + tag + "-" + std::to_string(n) + "-" + what;
      ao.output = a.out + "/" + ao.style + ".psstyle";
      ao.threads = a.threads;
      const std::clock_t cpu = std::clock();
      synth::rnn::AdaptResult r = synth::rnn::adapt_style(ao, samples);
      times[what] = {r.seconds, double(std::clock() - cpu) / CLOCKS_PER_SEC};
      return r;
    };
    std::string priming_text = samples.front().text;
    synth::rnn::AdaptResult vec, post;
    if (styled) {
      synth::rnn::AdaptOptions ao;
      ao.trainable = synth::rnn::Trainable::style;
      ao.max_seconds = a.tuning.max_seconds;
      ao.steps = a.style_steps;
      ao.learning_rate = a.style_lr;
      ao.l2_sp = a.style_l2;
      if (a.style_patience > 0) ao.patience = a.style_patience;
      vec = adapt(ao, a.model, "vector");
      priming_text = vec.priming_text;
    }
    if (a.post_train) {
      post = adapt(a.tuning, a.model, "top");
      priming_text = post.priming_text;
    }
    // Priming alone: the same line the styles prime with, through the networks as they are.
    ink::Ink prime;
    for (const auto& s : samples)
      if (s.text == priming_text) prime = s.ink, prime.text = s.text;
    const std::string prime_path =
        a.out + "/bench-" + tag + "-" + std::to_string(n) + "-priming.json";
    ink::save_json(prime, prime_path);
    const auto primed = write(*ctx.engine, prime_path);
    ctx.results.add(id, "primed", n, primed, own, {}, "");
    std::vector<ink::Ink> vector_lines, post_lines;
    if (styled && vec.saved) {
      vector_lines = write(*ctx.engine, vector_only(vec.path, ctx.model));
      ctx.results.add(id, "style vector", n, vector_lines, own, times["vector"], losses(vec));
      ctx.results.add(id, "style vector + primed", n, write(*ctx.engine, vec.path), own,
                      times["vector"], losses(vec));
    }
    if (a.post_train && post.saved) {
      post_lines = write(*ctx.engine, post.path);
      ctx.results.add(id, train_name, n, post_lines, own, times["top"], losses(post));
    }
    if (ctx.baseline) {
      ctx.results.add(id, "before-style: primed", n, write(*ctx.baseline, prime_path), own, {}, "");
      if (a.post_train) {
        const auto r = adapt(a.tuning, a.baseline, "before-top");
        if (r.saved)
          ctx.results.add(id, "before-style: " + train_name, n, write(*ctx.baseline, r.path), own,
                          times["before-top"], losses(r));
      }
    }
    if (figure.rows.empty() && n == figure_n) {
      figure.rows = {own_lines.front(), base_lines.front(), primed.front()};
      figure.caption =
          "writer " + std::to_string(id) + "'s own line, the pretrained network, primed";
      if (!vector_lines.empty()) {
        figure.rows.push_back(vector_lines.front());
        figure.caption += ", style vector";
      }
      if (!post_lines.empty()) {
        figure.rows.push_back(post_lines.front());
        figure.caption += ", " + train_name;
      }
      figure.caption += " from " + std::to_string(n) + " lines (top to bottom): \"" +
                        own_lines.front().text + "\"";
    }
  }
}

void save_figure(const Figure& figure, const std::string& path) {
  std::vector<ink::Ink> placed = figure.rows;
  std::vector<ink::SvgLayer> layers;
  for (size_t i = 0; i < placed.size(); ++i) ink::translate(placed[i], 0, double(i + 1) * 4 * kXh);
  for (const ink::Ink& l : placed) layers.push_back({&l, "#1a1a6e", 0.35, 1.0});
  ink::save_svg(ink::to_svg(layers), path);
}

}  // namespace style_bench
