#include "synth/rnn/sampler.h"

#include <Eigen/Dense>
#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <thread>

namespace synth::rnn {
namespace {

using Eigen::MatrixXf;
using Eigen::VectorXf;
// std::exp(-x) in float is exactly 0 for x beyond 103.97 (under half the smallest denormal).
constexpr float kExpUnderflow = 104.0f;
using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

RowMajor matrix(const ModelFile& file, const std::string& name) {
  const Tensor& t = file.tensors.at("p/" + name);
  const int64_t rows = t.shape.at(0), cols = t.shape.size() > 1 ? t.shape[1] : 1;
  return Eigen::Map<const RowMajor>(t.data.data(), rows, cols);
}

VectorXf vector(const ModelFile& file, const std::string& name) {
  const Tensor& t = file.tensors.at("p/" + name);
  return Eigen::Map<const VectorXf>(t.data.data(), Eigen::Index(t.data.size()));
}

// splitmix64: independent, well-mixed seeds for each (seed, line, attempt).
uint64_t mix(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// A small generator with a portable normal distribution (std::normal_distribution differs between
// standard libraries; the same seed should give the same ink everywhere).
struct Random {
  uint64_t state;
  explicit Random(uint64_t seed) : state(mix(seed)) {}
  uint64_t next() { return state = mix(state); }
  double uniform() { return double(next() >> 11) * 0x1.0p-53; }
  double normal() {
    const double u1 = std::max(uniform(), 1e-300), u2 = uniform();
    return std::sqrt(-2 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }
};

}  // namespace

std::vector<float> random_writer(const ModelInfo& info, uint64_t seed) {
  if (info.sizes.style == 0)
    throw std::invalid_argument("this network has no style inputs: it has no writers to draw from");
  if (info.style_mean.size() != size_t(info.sizes.style))
    throw std::invalid_argument(
        "this network's file does not say where its writers' style vectors lie (style_mean, "
        "style_std): it cannot draw a random writer");
  Random rng(mix(seed) ^ 0x5717E5ull);
  std::vector<float> style;
  for (size_t d = 0; d < info.style_mean.size(); ++d)
    style.push_back(float(info.style_mean[d] + info.style_std[d] * rng.normal()));
  return style;
}

std::vector<float> training_writer(const ModelFile& model, int writer) {
  const auto table = model.tensors.find("p/writer_styles");
  const std::vector<int> writers = model.header.value("style_writers", std::vector<int>{});
  if (table == model.tensors.end() || writers.empty())
    throw std::invalid_argument(
        "this network has no style inputs: it learnt no training writers' hands to write in");
  const auto row = std::find(writers.begin(), writers.end(), writer);
  if (row == writers.end())
    throw std::invalid_argument(
        "this network did not train on writer " + std::to_string(writer) + " (its " +
        std::to_string(writers.size()) + " training writers are numbered " +
        std::to_string(writers.front()) + " to " + std::to_string(writers.back()) + ", with gaps)");
  const Tensor& t = table->second;
  const size_t width = t.shape.size() == 2 ? size_t(t.shape[1]) : 0;
  const size_t at = size_t(row - writers.begin());
  if (t.shape.size() != 2 || size_t(t.shape[0]) != writers.size() ||
      t.data.size() < (at + 1) * width)
    throw std::invalid_argument("this network's writer table does not match its writer list");
  return std::vector<float>(t.data.begin() + long(at * width),
                            t.data.begin() + long((at + 1) * width));
}

std::vector<float> writer_style(const ModelFile& model, const ModelInfo& info,
                                const std::string& writer, uint64_t seed) {
  if (writer.empty()) return {};
  if (writer == "random") return random_writer(info, seed);
  // A training writer's number: digits only, short enough for an int.
  if (writer.size() <= 6 &&
      std::all_of(writer.begin(), writer.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return training_writer(model, std::stoi(writer));
  throw std::invalid_argument("unknown writer '" + writer +
                              "': random, a training writer's number, or none for the "
                              "style's or the average writer");
}

struct Sampler::Impl {
  ModelInfo info;
  Eigen::Index h = 0, a = 0, k = 0, m = 0, layers = 0;
  // The state of a line is one column [x (3); window (A); h_1; ...; h_L], so each layer's input is
  // a slice of it and one matrix-vector product per layer does what three did. Layer n reads x and
  // the window (the first 3 + A rows) and h_{n-1}, h_n (layer 1: h_1): for layers 1 and 2 that is
  // one contiguous slice from the top, deeper layers take two products.
  std::vector<RowMajor> w;  // per layer: columns in the order of the state's rows
  std::vector<VectorXf> bias;
  // Per layer, the style's columns of w_ih [4H x S] (none when S = 0). A line's style vector is
  // the same at every step, so it is folded into that line's biases once (LineState::bias).
  std::vector<RowMajor> w_style;
  RowMajor win_w, out_w;
  VectorXf win_b, out_b;

  Eigen::Index top() const { return 3 + a; }
  Eigen::Index h_at(Eigen::Index n) const { return top() + n * h; }  // row of h_{n+1}
  // The hidden rows layer n (from 0) reads after x and the window.
  Eigen::Index reads_from(Eigen::Index n) const { return n == 0 ? h_at(0) : h_at(n - 1); }
  Eigen::Index reads_rows(Eigen::Index n) const { return n == 0 ? h : 2 * h; }

  // One line's recurrent state, and the scratch its step writes (allocated once per line, so the
  // step itself allocates nothing).
  struct LineState {
    VectorXf s, c, kappa, gates, abk, y;
    std::vector<VectorXf> bias;  // per layer: its bias plus the style's share of its gates
    std::vector<int> chars;
  };

  LineState start(std::vector<int> chars, const std::vector<float>& style) const {
    LineState l;
    l.bias = bias;
    if (!style.empty()) {
      const Eigen::Map<const VectorXf> sv(style.data(), Eigen::Index(style.size()));
      for (size_t n = 0; n < l.bias.size(); ++n) l.bias[n] += w_style[n] * sv;
    }
    l.s = VectorXf::Zero(h_at(layers));
    l.c = VectorXf::Zero(layers * h);
    l.kappa = VectorXf::Zero(k);
    l.gates.resize(4 * h);
    l.abk.resize(3 * k);
    l.y.resize(out_b.size());
    l.chars = std::move(chars);
    return l;
  }

  void lstm(LineState& l, Eigen::Index n) const {
    auto gates = l.gates.array();
    auto sig = [](const auto& x) { return (1 + (-x).exp()).inverse(); };
    auto c = l.c.segment(n * h, h).array();
    c = sig(gates.segment(h, h)) * c + sig(gates.segment(0, h)) * gates.segment(2 * h, h).tanh();
    l.s.segment(h_at(n), h).array() = sig(gates.segment(3 * h, h)) * c.tanh();
  }

  void layer(LineState& l, Eigen::Index n) const {
    const RowMajor& wn = w[size_t(n)];
    const Eigen::Index from = reads_from(n), rows = reads_rows(n);
    if (from == top()) {
      l.gates.noalias() = wn * l.s.head(top() + rows);
    } else {
      l.gates.noalias() = wn.leftCols(top()) * l.s.head(top());
      l.gates.noalias() += wn.rightCols(rows) * l.s.segment(from, rows);
    }
    l.gates += l.bias[size_t(n)];
    lstm(l, n);
  }

  // One step of one line with input x (normalised, already in s.head(3)): afterwards l.y holds the
  // raw outputs; `passed_end` says whether the attention has passed the last character, `focus` is
  // the character it is most on, `end_share` the attention past the end over that on `focus`.
  void step(LineState& l, bool* passed_end, int* focus, float* end_share = nullptr) const {
    layer(l, 0);
    l.abk.noalias() = win_w * l.s.segment(h_at(0), h);
    l.abk = (l.abk + win_b).array().exp().matrix();
    l.kappa += l.abk.segment(2 * k, k);
    auto window = l.s.segment(3, a);
    window.setZero();
    float best = -1, last_best = -1;
    int best_u = 0;
    const size_t length = l.chars.size();
    for (size_t u = 0; u <= length; ++u) {
      float phi = 0;
      for (Eigen::Index j = 0; j < k; ++j) {
        const float d = l.kappa(j) - float(u);
        const float e = l.abk(k + j) * d * d;
        // exp(-e) is exactly 0 in float beyond this, so skipping it changes nothing.
        if (e < kExpUnderflow) phi += l.abk(j) * std::exp(-e);
      }
      if (u < length) {
        window(l.chars[u]) += phi;
        if (phi > best) {
          best = phi;
          best_u = int(u);
        }
      } else {
        last_best = phi;
      }
    }
    if (passed_end) *passed_end = last_best > best;
    if (end_share) *end_share = best > 0 ? last_best / best : 1.0f;
    if (focus) *focus = best_u;
    for (Eigen::Index n = 1; n < layers; ++n) layer(l, n);
    l.y.noalias() = out_w * l.s.segment(h_at(0), layers * h);
    l.y += out_b;
  }

  // Draws a normalised pen move from a line's outputs.
  std::array<float, 3> draw(const VectorXf& y, double sampling_bias, double temperature,
                            Random& rng, VectorXf& pi) const {
    pi = y.segment(1, m) * float(1 + sampling_bias);
    pi.array() -= pi.maxCoeff();
    pi = pi.array().exp();
    double u = rng.uniform() * double(pi.sum());
    Eigen::Index j = 0;
    for (; j < m - 1; ++j) {
      u -= double(pi(j));
      if (u <= 0) break;
    }
    const double mx = y(1 + m + j), my = y(1 + 2 * m + j);
    const double sx =
        std::exp(std::clamp(double(y(1 + 3 * m + j)), -8.0, 6.0) - sampling_bias) * temperature;
    const double sy =
        std::exp(std::clamp(double(y(1 + 4 * m + j)), -8.0, 6.0) - sampling_bias) * temperature;
    const double rho = std::tanh(double(y(1 + 5 * m + j))) * (1 - 1e-4);
    const double z1 = rng.normal(), z2 = rng.normal();
    const double p_eos = 1 / (1 + std::exp(-double(y(0))));
    const float eos = rng.uniform() < p_eos ? 1.0f : 0.0f;
    return {float(mx + sx * z1), float(my + sy * (rho * z1 + std::sqrt(1 - rho * rho) * z2)), eos};
  }

  void check_style(const std::vector<float>& style) const {
    if (style.empty()) return;
    if (style.size() != size_t(info.sizes.style))
      throw std::invalid_argument(
          info.sizes.style == 0
              ? std::string("this network has no style inputs: it takes no style vector")
              : "the style vector has " + std::to_string(style.size()) +
                    " numbers; the network reads " + std::to_string(info.sizes.style));
    if (!std::all_of(style.begin(), style.end(), [](float v) { return std::isfinite(v); }))
      throw std::invalid_argument("the style vector has a number that is not finite");
  }

  std::vector<int> encode_text(const std::string& text) const {
    std::vector<int> out;
    for (char ch : text) {
      const size_t at = info.alphabet.find(ch);
      if (at == std::string::npos)
        throw std::invalid_argument(std::string("the network cannot write '") + ch + "'");
      out.push_back(int(at));
    }
    return out;
  }

  std::array<float, 3> normalised(const std::array<float, 3>& o) const {
    return {(o[0] - info.norm.mean[0]) / info.norm.std[0],
            (o[1] - info.norm.mean[1]) / info.norm.std[1], o[2]};
  }

  // Samples one line to its end (or until the runaway guard stops it). Each line is computed on
  // its own, so its ink does not depend on which other lines share its batch or thread.
  SampledLine line(const std::string& text, size_t line_id, double sampling_bias, int attempt,
                   const SampleOptions& options, const Priming* priming) const {
    const std::string prefix = priming ? priming->line.text + " " : "";
    LineState l = start(encode_text(prefix + text), options.style);
    Random rng(mix(mix(options.seed) + line_id) + uint64_t(attempt));
    VectorXf pi(m);
    if (priming) {
      for (const auto& o : priming->line.offsets) {
        stop_if_cancelled(options.cancel);
        step(l, nullptr, nullptr);
        const auto n = normalised(o);
        for (int d = 0; d < 3; ++d) l.s(d) = n[size_t(d)];
      }
    }
    SampledLine out;
    out.bias = sampling_bias;
    const size_t cap =
        size_t(options.max_points_per_char * double(std::max<size_t>(text.size(), 1))) + 10;
    int last_focus = -1;
    size_t on_focus = 0;
    // After reading a priming line the attention may still be short of its end, and the network
    // then first writes the priming text's last letters (seen: "Lippi - intrigues." primed, the
    // line began "oi- intrigues."). Those pen moves are fed back as usual but are not this line's
    // ink: it starts once the attention reaches the line's own text.
    const int text_start = int(prefix.size());
    bool in_text = text_start == 0;
    size_t leftover = 0;
    size_t stroke_start = 0;
    float stroke_start_share = 0;
    for (;;) {
      bool passed = false;
      int focus = 0;
      float end_share = 0;
      stop_if_cancelled(options.cancel);
      step(l, &passed, &focus, &end_share);
      const auto n = draw(l.y, sampling_bias, options.temperature, rng, pi);
      for (int d = 0; d < 3; ++d) l.s(d) = n[size_t(d)];
      on_focus = focus == last_focus ? on_focus + 1 : 0;
      last_focus = focus;
      in_text = in_text || focus >= text_start || passed;
      if (!in_text) {
        if (++leftover < cap && on_focus <= options.max_points_on_one_char) continue;
        out.runaway = true;  // the attention never left the priming line
        out.offsets.push_back({0, 0, 1});
        return out;
      }
      const float dx = n[0] * info.norm.std[0] + info.norm.mean[0];
      const float dy = n[1] * info.norm.std[1] + info.norm.mean[1];
      const bool pen_down = !out.offsets.empty() && out.offsets.back()[2] < 0.5f;
      if (!pen_down) {
        stroke_start = out.offsets.size();
        stroke_start_share = end_share;
      }
      out.offsets.push_back({dx, dy, n[2]});
      const bool wild = pen_down && std::hypot(dx, dy) > 4.0f;  // a scribble, not a letter
      if (passed) {
        // A stroke the pen began while the attention was already moving past the end belongs to
        // no character: the network starting the letter after the last one. Kept, it is a dot
        // that Tesseract reads as '.' or ':' (on 25 of 60 bench lines). After a final
        // punctuation mark that dot is the mark itself, so only a letter or digit is trimmed.
        const bool ends_in_letter =
            !text.empty() && std::isalnum(static_cast<unsigned char>(text.back()));
        if (ends_in_letter && stroke_start > 0 &&
            double(stroke_start_share) >= options.trailing_stroke_share)
          out.offsets.resize(stroke_start);
        out.offsets.back()[2] = 1;
        return out;
      }
      if (out.offsets.size() >= cap || on_focus > options.max_points_on_one_char || wild) {
        out.runaway = true;
        out.offsets.back()[2] = 1;
        return out;
      }
    }
  }
};

Sampler::Sampler(const ModelFile& file, const std::string& path) : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.info = info_from_json(file.header, path);
  check_parameters(file, s.info, path);
  s.h = s.info.sizes.hidden;
  s.a = Eigen::Index(s.info.alphabet.size());
  s.k = s.info.sizes.window;
  s.m = s.info.sizes.mixtures;
  s.layers = s.info.sizes.layers;
  const Eigen::Index style = s.info.sizes.style;
  // Layer 1: w_ih is [x | window | style], w_hh reads h_1: [x | window] and w_hh match the
  // state's rows.
  const RowMajor w1_ih = matrix(file, "l1_w_ih"), w1_hh = matrix(file, "l1_w_hh");
  RowMajor w1(4 * s.h, s.top() + s.h);
  w1 << w1_ih.leftCols(s.top()), w1_hh;
  s.w.push_back(std::move(w1));
  s.bias.push_back(vector(file, "l1_b"));
  s.w_style.push_back(w1_ih.rightCols(style));
  // Layer n >= 2: w_ih is [x | h_{n-1} | window | style]; reordered to [x | window | h_{n-1} |
  // h_n].
  for (int n = 2; n <= s.info.sizes.layers; ++n) {
    const std::string l = "l" + std::to_string(n);
    const RowMajor ih = matrix(file, l + "_w_ih"), hh = matrix(file, l + "_w_hh");
    RowMajor wn(4 * s.h, s.top() + 2 * s.h);
    wn << ih.leftCols(3), ih.middleCols(3 + s.h, s.a), ih.middleCols(3, s.h), hh;
    s.w.push_back(std::move(wn));
    s.bias.push_back(vector(file, l + "_b_ih") + vector(file, l + "_b_hh"));
    s.w_style.push_back(ih.rightCols(style));
  }
  s.win_w = matrix(file, "win_w");
  s.win_b = vector(file, "win_b");
  s.out_w = matrix(file, "out_w");
  s.out_b = vector(file, "out_b");
}

Sampler::~Sampler() = default;
Sampler::Sampler(Sampler&&) noexcept = default;
Sampler& Sampler::operator=(Sampler&&) noexcept = default;

const ModelInfo& Sampler::info() const {
  return impl_->info;
}

std::vector<SampledLine> Sampler::sample(const std::vector<std::string>& texts,
                                         const SampleOptions& options, const Priming* priming,
                                         std::vector<size_t> ids) const {
  for (const std::string& t : texts) impl_->encode_text(t);  // refuse before any work
  impl_->check_style(options.style);
  if (priming) impl_->encode_text(priming->line.text);
  if (ids.empty())
    for (size_t i = 0; i < texts.size(); ++i) ids.push_back(i);
  if (ids.size() != texts.size()) throw std::invalid_argument("one line id per line");
  if (options.threads < 1) throw std::invalid_argument("threads must be at least 1");

  // Longest lines first, taken by whichever thread is free, so the threads finish together.
  std::vector<size_t> order(texts.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t x, size_t y) { return texts[x].size() > texts[y].size(); });
  std::vector<SampledLine> result(texts.size());
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t at; (at = next++) < order.size();) {
      const size_t i = order[at];
      double b = options.bias;
      result[i] = impl_->line(texts[i], ids[i], b, 0, options, priming);
      for (int attempt = 1; attempt <= options.max_retries && result[i].runaway; ++attempt) {
        b += options.retry_bias_step;
        result[i] = impl_->line(texts[i], ids[i], b, attempt, options, priming);
        result[i].retries = attempt;
      }
    }
  };
  const size_t threads = std::min<size_t>(size_t(options.threads), texts.size());
  std::vector<std::thread> workers;
  std::vector<std::exception_ptr> errors(threads);
  for (size_t t = 1; t < threads; ++t)
    workers.emplace_back([&, t] {
      try {
        work();
      } catch (...) {
        errors[t] = std::current_exception();
      }
    });
  try {
    work();
  } catch (...) {
    errors[0] = std::current_exception();
  }
  for (auto& w : workers) w.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
  return result;
}

std::vector<std::vector<float>> Sampler::outputs(const Example& example,
                                                 const std::vector<float>& style) const {
  impl_->check_style(style);
  Impl::LineState l = impl_->start(example.chars, style);
  std::vector<std::vector<float>> rows;
  for (const auto& o : example.offsets) {
    impl_->step(l, nullptr, nullptr);
    rows.emplace_back(l.y.data(), l.y.data() + l.y.size());
    for (int d = 0; d < 3; ++d) l.s(d) = o[size_t(d)];
  }
  return rows;
}

}  // namespace synth::rnn
