#include "baseline_sampler.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rnn_bench {
using namespace synth::rnn;
namespace {

using Eigen::MatrixXf;
using Eigen::VectorXf;
using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

MatrixXf matrix(const ModelFile& file, const std::string& name) {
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

struct Layer {
  MatrixXf w_x, w_below, w_window, w_hh;  // w_below is empty for the first layer
  VectorXf b;
};

}  // namespace

struct BaselineSampler::Impl {
  ModelInfo info;
  std::vector<Layer> layers;
  MatrixXf win_w;
  VectorXf win_b;
  MatrixXf out_w;
  VectorXf out_b;

  // The recurrent state of a batch of lines (one column each).
  struct State {
    std::vector<MatrixXf> h, c;
    MatrixXf window, kappa;
  };

  State start(Eigen::Index batch) const {
    State s;
    const int h = info.sizes.hidden;
    for (size_t n = 0; n < layers.size(); ++n) {
      s.h.push_back(MatrixXf::Zero(h, batch));
      s.c.push_back(MatrixXf::Zero(h, batch));
    }
    s.window = MatrixXf::Zero(Eigen::Index(info.alphabet.size()), batch);
    s.kappa = MatrixXf::Zero(info.sizes.window, batch);
    return s;
  }

  static void lstm(MatrixXf gates, MatrixXf& h, MatrixXf& c) {
    const Eigen::Index n = h.rows();
    auto sig = [](const auto& x) { return (1 + (-x).exp()).inverse(); };
    const auto i = sig(gates.middleRows(0, n).array());
    const auto f = sig(gates.middleRows(n, n).array());
    const auto g = gates.middleRows(2 * n, n).array().tanh();
    const auto o = sig(gates.middleRows(3 * n, n).array());
    c = (f * c.array() + i * g).matrix();
    h = (o * c.array().tanh()).matrix();
  }

  // One step for the batch: x [3,B] normalised input; chars[b] the character indices of line b.
  // Returns the raw outputs [O,B]; phi_end[b] says whether the attention has passed the last
  // character of line b, and focus[b] is the character the attention is most on.
  MatrixXf step(State& s, const MatrixXf& x, const std::vector<std::vector<int>>& chars,
                std::vector<char>* passed_end, std::vector<int>* focus) const {
    const Eigen::Index batch = x.cols();
    const int k = info.sizes.window;
    const Layer& first = layers[0];
    MatrixXf gates = first.w_x * x + first.w_window * s.window + first.w_hh * s.h[0];
    gates.colwise() += first.b;
    lstm(std::move(gates), s.h[0], s.c[0]);
    MatrixXf abk = ((win_w * s.h[0]).colwise() + win_b).array().exp().matrix();
    s.kappa += abk.middleRows(2 * k, k);
    s.window.setZero();
    for (Eigen::Index b = 0; b < batch; ++b) {
      const auto& line = chars[size_t(b)];
      float best = -1, last_best = -1;
      int best_u = 0;
      for (size_t u = 0; u <= line.size(); ++u) {
        float phi = 0;
        for (int j = 0; j < k; ++j) {
          const float d = s.kappa(j, b) - float(u);
          phi += abk(j, b) * std::exp(-abk(k + j, b) * d * d);
        }
        if (u < line.size()) {
          s.window(line[u], b) += phi;
          if (phi > best) {
            best = phi;
            best_u = int(u);
          }
        } else {
          last_best = phi;
        }
      }
      if (passed_end) (*passed_end)[size_t(b)] = last_best > best;
      if (focus) (*focus)[size_t(b)] = best_u;
    }
    for (size_t n = 1; n < layers.size(); ++n) {
      const Layer& l = layers[n];
      MatrixXf g = l.w_x * x + l.w_below * s.h[n - 1] + l.w_window * s.window + l.w_hh * s.h[n];
      g.colwise() += l.b;
      lstm(std::move(g), s.h[n], s.c[n]);
    }
    MatrixXf out = out_b.replicate(1, batch);
    const int h = info.sizes.hidden;
    for (size_t n = 0; n < layers.size(); ++n)
      out.noalias() += out_w.middleCols(Eigen::Index(n) * h, h) * s.h[n];
    return out;
  }

  // Draws a normalised pen move from one column of outputs.
  std::array<float, 3> draw(const Eigen::Ref<const VectorXf>& y, double bias, double temperature,
                            Random& rng) const {
    const int m = info.sizes.mixtures;
    VectorXf logits = y.segment(1, m) * float(1 + bias);
    logits.array() -= logits.maxCoeff();
    VectorXf pi = logits.array().exp();
    double u = rng.uniform() * double(pi.sum());
    int j = 0;
    for (; j < m - 1; ++j) {
      u -= double(pi(j));
      if (u <= 0) break;
    }
    const double mx = y(1 + m + j), my = y(1 + 2 * m + j);
    const double sx =
        std::exp(std::clamp(double(y(1 + 3 * m + j)), -8.0, 6.0) - bias) * temperature;
    const double sy =
        std::exp(std::clamp(double(y(1 + 4 * m + j)), -8.0, 6.0) - bias) * temperature;
    const double rho = std::tanh(double(y(1 + 5 * m + j))) * (1 - 1e-4);
    const double z1 = rng.normal(), z2 = rng.normal();
    const double p_eos = 1 / (1 + std::exp(-double(y(0))));
    const float eos = rng.uniform() < p_eos ? 1.0f : 0.0f;
    return {float(mx + sx * z1), float(my + sy * (rho * z1 + std::sqrt(1 - rho * rho) * z2)), eos};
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

  // Samples the given lines together; biases[i] and attempt numbers per line.
  std::vector<SampledLine> run(const std::vector<std::string>& texts,
                               const std::vector<size_t>& line_ids,
                               const std::vector<double>& biases, int attempt,
                               const SampleOptions& options, const Priming* priming) const {
    const Eigen::Index batch = Eigen::Index(texts.size());
    std::vector<std::vector<int>> chars;
    std::vector<Random> rngs;
    const std::string prefix = priming ? priming->line.text + " " : "";
    for (size_t i = 0; i < texts.size(); ++i) {
      chars.push_back(encode_text(prefix + texts[i]));
      rngs.emplace_back(mix(mix(options.seed) + line_ids[i]) + uint64_t(attempt));
    }
    State s = start(batch);
    MatrixXf x = MatrixXf::Zero(3, batch);
    auto normalised = [this](const std::array<float, 3>& o) {
      return std::array<float, 3>{(o[0] - info.norm.mean[0]) / info.norm.std[0],
                                  (o[1] - info.norm.mean[1]) / info.norm.std[1], o[2]};
    };
    if (priming) {
      for (const auto& o : priming->line.offsets) {
        step(s, x, chars, nullptr, nullptr);
        const auto n = normalised(o);
        for (Eigen::Index b = 0; b < batch; ++b)
          for (int d = 0; d < 3; ++d) x(d, b) = n[size_t(d)];
      }
    }
    std::vector<SampledLine> out(texts.size());
    std::vector<char> done(texts.size(), 0), passed(texts.size(), 0);
    std::vector<int> focus(texts.size(), 0), last_focus(texts.size(), -1);
    std::vector<size_t> on_focus(texts.size(), 0), cap(texts.size());
    for (size_t i = 0; i < texts.size(); ++i) {
      out[i].bias = biases[i];
      cap[i] =
          size_t(options.max_points_per_char * double(std::max<size_t>(texts[i].size(), 1))) + 10;
    }
    size_t remaining = texts.size();
    while (remaining > 0) {
      MatrixXf y = step(s, x, chars, &passed, &focus);
      for (Eigen::Index b = 0; b < batch; ++b) {
        const size_t i = size_t(b);
        if (done[i]) continue;
        const auto n = draw(y.col(b), biases[i], options.temperature, rngs[i]);
        for (int d = 0; d < 3; ++d) x(d, b) = n[size_t(d)];
        const float dx = n[0] * info.norm.std[0] + info.norm.mean[0];
        const float dy = n[1] * info.norm.std[1] + info.norm.mean[1];
        const bool pen_down = !out[i].offsets.empty() && out[i].offsets.back()[2] < 0.5f;
        out[i].offsets.push_back({dx, dy, n[2]});
        on_focus[i] = focus[i] == last_focus[i] ? on_focus[i] + 1 : 0;
        last_focus[i] = focus[i];
        const bool wild = pen_down && std::hypot(dx, dy) > 4.0f;  // a scribble, not a letter
        if (passed[i] && !out[i].offsets.empty()) {
          out[i].offsets.back()[2] = 1;
          done[i] = 1;
        } else if (out[i].offsets.size() >= cap[i] ||
                   on_focus[i] > options.max_points_on_one_char || wild) {
          out[i].runaway = true;
          out[i].offsets.back()[2] = 1;
          done[i] = 1;
        }
        if (done[i]) {
          --remaining;
          x.col(b).setZero();
        }
      }
    }
    return out;
  }
};

BaselineSampler::BaselineSampler(const ModelFile& file, const std::string& path)
    : impl_(std::make_unique<Impl>()) {
  impl_->info = info_from_json(file.header, path);
  check_parameters(file, impl_->info, path);
  const int64_t a = int64_t(impl_->info.alphabet.size()), h = impl_->info.sizes.hidden;
  Layer first;
  MatrixXf w_ih = matrix(file, "l1_w_ih");
  first.w_x = w_ih.leftCols(3);
  first.w_window = w_ih.rightCols(a);
  first.w_hh = matrix(file, "l1_w_hh");
  first.b = vector(file, "l1_b");
  impl_->layers.push_back(std::move(first));
  for (int n = 2; n <= impl_->info.sizes.layers; ++n) {
    const std::string l = "l" + std::to_string(n);
    Layer layer;
    MatrixXf w = matrix(file, l + "_w_ih");
    layer.w_x = w.leftCols(3);
    layer.w_below = w.middleCols(3, h);
    layer.w_window = w.rightCols(a);
    layer.w_hh = matrix(file, l + "_w_hh");
    layer.b = vector(file, l + "_b_ih") + vector(file, l + "_b_hh");
    impl_->layers.push_back(std::move(layer));
  }
  impl_->win_w = matrix(file, "win_w");
  impl_->win_b = vector(file, "win_b");
  impl_->out_w = matrix(file, "out_w");
  impl_->out_b = vector(file, "out_b");
}

BaselineSampler::~BaselineSampler() = default;
BaselineSampler::BaselineSampler(BaselineSampler&&) noexcept = default;
BaselineSampler& BaselineSampler::operator=(BaselineSampler&&) noexcept = default;

const ModelInfo& BaselineSampler::info() const {
  return impl_->info;
}

std::vector<SampledLine> BaselineSampler::sample(const std::vector<std::string>& texts,
                                                 const SampleOptions& options,
                                                 const Priming* priming,
                                                 std::vector<size_t> ids) const {
  for (const std::string& t : texts) impl_->encode_text(t);  // refuse before any work
  if (priming) impl_->encode_text(priming->line.text);
  if (ids.empty())
    for (size_t i = 0; i < texts.size(); ++i) ids.push_back(i);
  if (ids.size() != texts.size()) throw std::invalid_argument("one line id per line");
  std::vector<SampledLine> result =
      impl_->run(texts, ids, std::vector<double>(texts.size(), options.bias), 0, options, priming);
  for (int attempt = 1; attempt <= options.max_retries; ++attempt) {
    std::vector<std::string> again;
    std::vector<size_t> again_ids;
    std::vector<double> biases;
    std::vector<size_t> where;
    for (size_t i = 0; i < result.size(); ++i)
      if (result[i].runaway) {
        again.push_back(texts[i]);
        again_ids.push_back(ids[i]);
        where.push_back(i);
        biases.push_back(result[i].bias + options.retry_bias_step);
      }
    if (again.empty()) break;
    std::vector<SampledLine> retried =
        impl_->run(again, again_ids, biases, attempt, options, priming);
    for (size_t j = 0; j < again.size(); ++j) {
      retried[j].retries = attempt;
      result[where[j]] = std::move(retried[j]);
    }
  }
  return result;
}

std::vector<std::vector<float>> BaselineSampler::outputs(const Example& example) const {
  Impl::State s = impl_->start(1);
  std::vector<std::vector<int>> chars = {example.chars};
  MatrixXf x = MatrixXf::Zero(3, 1);
  std::vector<std::vector<float>> rows;
  for (const auto& o : example.offsets) {
    MatrixXf y = impl_->step(s, x, chars, nullptr, nullptr);
    rows.emplace_back(y.data(), y.data() + y.size());
    for (int d = 0; d < 3; ++d) x(d, 0) = o[size_t(d)];
  }
  return rows;
}

}  // namespace rnn_bench
