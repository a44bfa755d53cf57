// The only translation unit that includes libtorch (it costs ~25 s and 1.2 GB to compile).
#include "synth/rnn/trainer.h"

#include <torch/torch.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "synth/rnn/style_inputs.h"

namespace synth::rnn {
namespace {

using torch::Tensor;
namespace F = torch::nn::functional;
using Clock = std::chrono::steady_clock;

constexpr double kLog2Pi = 1.8378770664093453;
// The training writers' style vectors [writers x S], a parameter of the trainer (and of the files
// it writes), not of the network: the sampler reads a vector, never the table.
constexpr const char* kStyleTable = "writer_styles";

// The network's parameters by name, in parameter_shapes() order (then the style table, training).
struct Network {
  ModelInfo info;
  std::vector<std::string> names;
  std::map<std::string, Tensor> p;
  std::vector<int> style_writers;      // the table's rows: corpus writer ids
  std::map<int, int64_t> writer_rows;  // writer id -> row

  Tensor& operator[](const std::string& name) { return p.at(name); }
};

void set_style_table(Network& net, std::vector<int> writers, Tensor table) {
  net.style_writers = std::move(writers);
  net.writer_rows.clear();
  for (size_t i = 0; i < net.style_writers.size(); ++i)
    net.writer_rows[net.style_writers[i]] = int64_t(i);
  net.names.push_back(kStyleTable);
  net.p[kStyleTable] = table.set_requires_grad(true);
}

Network network_from_file(const ModelFile& file, const ModelInfo& info) {
  Network net;
  net.info = info;
  for (const auto& [name, shape] : parameter_shapes(info)) {
    const Tensor& t = torch::from_blob(const_cast<float*>(file.tensors.at("p/" + name).data.data()),
                                       shape, torch::kFloat32);
    net.names.push_back(name);
    net.p[name] = t.clone().set_requires_grad(true);
  }
  return net;
}

Tensor to_torch(const synth::rnn::Tensor& t) {
  return torch::from_blob(const_cast<float*>(t.data.data()), t.shape, torch::kFloat32).clone();
}

// The training writers' style table of a model file and the writer each row belongs to; an
// undefined tensor (and no writers) when the file has none. Throws ModelError when the file has
// writers but no table, or a table of another shape.
torch::Tensor writers_table(const ModelFile& file, const ModelInfo& info, const std::string& path,
                            std::vector<int>& writers) {
  writers = file.header.value("style_writers", std::vector<int>{});
  if (info.sizes.style == 0 || writers.empty()) return {};
  const auto table = file.tensors.find(std::string("p/") + kStyleTable);
  if (table == file.tensors.end())
    throw ModelError(path + " has style inputs but no table of the writers' vectors");
  if (table->second.shape != std::vector<int64_t>{int64_t(writers.size()), info.sizes.style})
    throw ModelError(path + ": the writers' style table does not match its writers");
  return to_torch(table->second);
}

synth::rnn::Tensor from_torch(const Tensor& t) {
  Tensor c = t.detach().contiguous().to(torch::kFloat32);
  synth::rnn::Tensor out;
  out.shape = c.sizes().vec();
  out.data.assign(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
  return out;
}

// A padded batch. x: inputs [B,T,3] (a zero start, then the offsets shifted by one), y: targets
// [B,T,3], mask [B,T]; chars: one-hot [B,U,A], char_mask [B,U].
struct Batch {
  Tensor x, y, mask, chars, char_mask;
  int64_t points = 0, lines = 0;
};

Batch make_batch(const std::vector<const Example*>& examples, int64_t alphabet) {
  const int64_t b = int64_t(examples.size());
  int64_t t_max = 1, u_max = 1;
  for (const Example* e : examples) {
    t_max = std::max<int64_t>(t_max, int64_t(e->offsets.size()));
    u_max = std::max<int64_t>(u_max, int64_t(e->chars.size()));
  }
  Batch batch;
  batch.x = torch::zeros({b, t_max, 3});
  batch.y = torch::zeros({b, t_max, 3});
  batch.mask = torch::zeros({b, t_max});
  batch.chars = torch::zeros({b, u_max, alphabet});
  batch.char_mask = torch::zeros({b, u_max});
  auto x = batch.x.accessor<float, 3>();
  auto y = batch.y.accessor<float, 3>();
  auto m = batch.mask.accessor<float, 2>();
  auto c = batch.chars.accessor<float, 3>();
  auto cm = batch.char_mask.accessor<float, 2>();
  for (int64_t i = 0; i < b; ++i) {
    const Example& e = *examples[size_t(i)];
    for (size_t t = 0; t < e.offsets.size(); ++t) {
      for (int d = 0; d < 3; ++d) {
        y[i][int64_t(t)][d] = e.offsets[t][size_t(d)];
        if (t + 1 < e.offsets.size()) x[i][int64_t(t) + 1][d] = e.offsets[t][size_t(d)];
      }
      m[i][int64_t(t)] = 1;
    }
    for (size_t u = 0; u < e.chars.size(); ++u) {
      c[i][int64_t(u)][e.chars[u]] = 1;
      cm[i][int64_t(u)] = 1;
    }
    batch.points += int64_t(e.offsets.size());
  }
  batch.lines = b;
  return batch;
}

// The style vector each line of a training batch reads [B,S]: its writer's row of the table, zero
// for a line whose writer has none. Undefined for a network without style inputs.
Tensor writer_styles(const Network& net, const std::vector<const Example*>& examples) {
  const int64_t b = int64_t(examples.size()), s = net.info.sizes.style;
  if (s == 0) return {};
  auto table = net.p.find(kStyleTable);
  if (table == net.p.end() || net.writer_rows.empty()) return torch::zeros({b, s});
  std::vector<int64_t> rows;
  std::vector<float> known;
  for (const Example* e : examples) {
    auto it = net.writer_rows.find(e->writer);
    rows.push_back(it == net.writer_rows.end() ? 0 : it->second);
    known.push_back(it == net.writer_rows.end() ? 0.0f : 1.0f);
  }
  return table->second.index_select(0, torch::tensor(rows, torch::kLong)) *
         torch::tensor(known).unsqueeze(1);
}

// One style vector for every line of a batch of `b`: the fine-tuned one (kStyleParameter) if
// there is one, else zero (validation: its writers are not among the training writers).
Tensor shared_style(const Network& net, int64_t b) {
  const int64_t s = net.info.sizes.style;
  if (s == 0) return {};
  auto it = net.p.find(kStyleParameter);
  if (it == net.p.end()) return torch::zeros({b, s});
  return it->second.unsqueeze(0).expand({b, s});
}

// The forward pass over a whole batch: raw outputs [B,T,output_size]. `style` [B,S] (undefined
// when S = 0) joins every layer's input, as the last columns of its w_ih.
Tensor forward(Network& net, const Batch& batch, const Tensor& style) {
  const Sizes& s = net.info.sizes;
  const int64_t b = batch.x.size(0), t_len = batch.x.size(1), h = s.hidden, k = s.window;
  const int64_t u_len = batch.chars.size(1), a = int64_t(net.info.alphabet.size());
  Tensor w_ih = net["l1_w_ih"];
  // The pen input's share of the first layer's gates, for all steps at once.
  Tensor x_gates = torch::matmul(batch.x, w_ih.narrow(1, 0, 3).t()) + net["l1_b"];
  // The style's share is the same at every step. Added on its own, so zero columns (a network
  // widened for style inputs) add exact zeros and change nothing.
  if (s.style > 0)
    x_gates = x_gates + torch::matmul(style, w_ih.narrow(1, 3 + a, s.style).t()).unsqueeze(1);
  // unbind, not select(1, t) in the loop: select's backward writes a zero tensor of the whole
  // sequence for every step (quadratic in the length; it made training steps 10x slower).
  const std::vector<Tensor> x_steps = x_gates.unbind(1);
  Tensor w_window = w_ih.narrow(1, 3, a).t();
  Tensor w_hh = net["l1_w_hh"].t();
  Tensor win_w = net["win_w"].t(), win_b = net["win_b"];
  Tensor u = torch::arange(u_len, torch::kFloat32).view({1, 1, u_len});
  Tensor hid = torch::zeros({b, h}), cell = torch::zeros({b, h});
  Tensor window = torch::zeros({b, w_window.size(0)}), kappa = torch::zeros({b, k, 1});
  std::vector<Tensor> h1s, windows;
  h1s.reserve(size_t(t_len));
  windows.reserve(size_t(t_len));
  for (int64_t t = 0; t < t_len; ++t) {
    Tensor gates = x_steps[size_t(t)] + torch::mm(window, w_window) + torch::mm(hid, w_hh);
    auto g = gates.chunk(4, 1);
    cell = torch::sigmoid(g[1]) * cell + torch::sigmoid(g[0]) * torch::tanh(g[2]);
    hid = torch::sigmoid(g[3]) * torch::tanh(cell);
    Tensor abk = torch::exp(torch::addmm(win_b, hid, win_w)).view({b, 3, k, 1});
    kappa = kappa + abk.select(1, 2);
    Tensor phi = (abk.select(1, 0) * torch::exp(-abk.select(1, 1) * (kappa - u).pow(2))).sum(1);
    phi = phi * batch.char_mask;
    window = torch::bmm(phi.unsqueeze(1), batch.chars).squeeze(1);
    h1s.push_back(hid);
    windows.push_back(window);
  }
  std::vector<Tensor> layers = {torch::stack(h1s, 1)};
  Tensor all_windows = torch::stack(windows, 1);
  for (int n = 2; n <= s.layers; ++n) {
    const std::string l = "l" + std::to_string(n);
    Tensor input = s.style > 0 ? torch::cat({batch.x, layers.back(), all_windows,
                                             style.unsqueeze(1).expand({b, t_len, s.style})},
                                            2)
                               : torch::cat({batch.x, layers.back(), all_windows}, 2);
    Tensor zero = torch::zeros({1, b, h});
    auto out = torch::lstm(input, {zero, zero},
                           {net[l + "_w_ih"], net[l + "_w_hh"], net[l + "_b_ih"], net[l + "_b_hh"]},
                           /*has_biases=*/true, /*num_layers=*/1, /*dropout=*/0, /*train=*/true,
                           /*bidirectional=*/false, /*batch_first=*/true);
    layers.push_back(std::get<0>(out));
  }
  return torch::matmul(torch::cat(layers, 2), net["out_w"].t()) + net["out_b"];
}

// Negative log-likelihood per point [B,T] (0 where masked).
Tensor point_loss(const Tensor& out, const Batch& batch, int64_t m) {
  Tensor eos_logit = out.select(2, 0);
  Tensor log_pi = torch::log_softmax(out.narrow(2, 1, m), 2);
  Tensor mu_x = out.narrow(2, 1 + m, m), mu_y = out.narrow(2, 1 + 2 * m, m);
  Tensor ls_x = out.narrow(2, 1 + 3 * m, m).clamp(-8, 6);
  Tensor ls_y = out.narrow(2, 1 + 4 * m, m).clamp(-8, 6);
  Tensor rho = torch::tanh(out.narrow(2, 1 + 5 * m, m)) * (1 - 1e-4);
  Tensor zx = (batch.y.narrow(2, 0, 1) - mu_x) * torch::exp(-ls_x);
  Tensor zy = (batch.y.narrow(2, 1, 1) - mu_y) * torch::exp(-ls_y);
  Tensor one_minus = 1 - rho * rho;
  Tensor log_n = -kLog2Pi - ls_x - ls_y - 0.5 * torch::log(one_minus) -
                 (zx * zx + zy * zy - 2 * rho * zx * zy) / (2 * one_minus);
  Tensor nll_xy = -torch::logsumexp(log_pi + log_n, 2);
  Tensor e = batch.y.select(2, 2);
  Tensor nll_eos = e * F::softplus(-eos_logit) + (1 - e) * F::softplus(eos_logit);
  return (nll_xy + nll_eos) * batch.mask;
}

struct Adam {
  std::map<std::string, Tensor> m, v;
  int64_t t = 0;
};

double clip_gradients(Network& net, double max_norm) {
  double sq = 0;
  for (const auto& name : net.names) sq += net[name].grad().pow(2).sum().item<double>();
  const double norm = std::sqrt(sq);
  if (std::isfinite(norm) && norm > max_norm) {
    torch::NoGradGuard no_grad;
    for (const auto& name : net.names) net[name].grad().mul_(max_norm / norm);
  }
  return norm;
}

void adam_step(Network& net, Adam& adam, double lr) {
  torch::NoGradGuard no_grad;
  constexpr double b1 = 0.9, b2 = 0.999, eps = 1e-8;
  ++adam.t;
  const double c1 = 1 - std::pow(b1, double(adam.t)), c2 = 1 - std::pow(b2, double(adam.t));
  for (const auto& name : net.names) {
    Tensor& p = net[name];
    const Tensor& g = p.grad();
    auto [mit, added_m] = adam.m.try_emplace(name, torch::zeros_like(p));
    auto [vit, added_v] = adam.v.try_emplace(name, torch::zeros_like(p));
    (void)added_m;
    (void)added_v;
    mit->second.mul_(b1).add_(g, 1 - b1);
    vit->second.mul_(b2).addcmul_(g, g, 1 - b2);
    p.addcdiv_(mit->second, (vit->second / c2).sqrt_().add_(eps), -lr / c1);
    p.mutable_grad().zero_();
  }
}

Network initialise(const ModelInfo& info, uint64_t seed) {
  torch::manual_seed(seed);
  Network net;
  net.info = info;
  const double bound = 1.0 / std::sqrt(double(info.sizes.hidden));
  for (const auto& [name, shape] : parameter_shapes(info)) {
    Tensor t = torch::empty(shape).uniform_(-bound, bound);
    const int64_t h = info.sizes.hidden, k = info.sizes.window;
    if (name == "l1_b" || name.find("_b_ih") != std::string::npos) {
      t.zero_();
      t.narrow(0, h, h).fill_(1.0);  // forget gates start open
    } else if (name.find("_b_hh") != std::string::npos) {
      t.zero_();
    } else if (name == "win_b") {
      // alpha ~ 1, beta ~ 1 (a window about one character wide), kappa moving slowly at first.
      t.zero_();
      t.narrow(0, 2 * k, k).fill_(-3.0);
    } else if (name == "out_b") {
      t.zero_();
    }
    net.names.push_back(name);
    net.p[name] = t.set_requires_grad(true);
  }
  return net;
}

// The per-dimension mean and (population) std of the table's rows, for drawing a random writer.
void style_distribution(const Network& net, ModelInfo& info) {
  info.style_mean.clear();
  info.style_std.clear();
  auto table = net.p.find(kStyleTable);
  if (table == net.p.end() || table->second.size(0) == 0) return;
  torch::NoGradGuard no_grad;
  const Tensor mean = table->second.mean(0), std = table->second.std(0, /*unbiased=*/false);
  for (int64_t d = 0; d < mean.size(0); ++d) {
    info.style_mean.push_back(mean[d].item<float>());
    info.style_std.push_back(std[d].item<float>());
  }
}

ModelFile to_file(const Network& net, const Adam* adam) {
  ModelFile file;
  ModelInfo info = net.info;
  style_distribution(net, info);
  file.header = info_to_json(info);
  if (!net.style_writers.empty()) file.header["style_writers"] = net.style_writers;
  for (const auto& name : net.names) {
    file.tensors["p/" + name] = from_torch(net.p.at(name));
    if (adam && adam->t > 0) {
      file.tensors["m/" + name] = from_torch(adam->m.at(name));
      file.tensors["v/" + name] = from_torch(adam->v.at(name));
    }
  }
  return file;
}

struct Evaluation {
  double per_point = 0, per_line = 0;
};

Evaluation evaluate(Network& net, const std::vector<Example>& examples, size_t batch_size) {
  torch::NoGradGuard no_grad;
  double total = 0;
  int64_t points = 0, lines = 0;
  for (size_t at = 0; at < examples.size(); at += batch_size) {
    std::vector<const Example*> chunk;
    for (size_t i = at; i < std::min(examples.size(), at + batch_size); ++i)
      chunk.push_back(&examples[i]);
    Batch batch = make_batch(chunk, int64_t(net.info.alphabet.size()));
    const Tensor style = shared_style(net, batch.lines);
    total +=
        point_loss(forward(net, batch, style), batch, net.info.sizes.mixtures).sum().item<double>();
    points += batch.points;
    lines += batch.lines;
  }
  Evaluation e;
  if (points > 0) e.per_point = total / double(points);
  if (lines > 0) e.per_line = total / double(lines);
  return e;
}

// A new training log: its header line only. Each step's row follows it in `train`.
void start_log(const std::string& path) {
  std::ofstream(path, std::ios::trunc)
      << "step,epoch,train_nats_per_point,train_nats_per_line,valid_nats_per_point,"
         "valid_nats_per_line,grad_norm,wall_seconds\n";
}

// Keeps the log's rows up to `step` (a resumed run rewrites what came after its checkpoint).
void truncate_log(const std::string& path, int64_t step) {
  std::ifstream in(path);
  if (!in) return;
  std::string line, kept;
  bool header = true;
  while (std::getline(in, line)) {
    if (header || std::stoll(line.substr(0, line.find(','))) <= step) kept += line + "\n";
    header = false;
  }
  in.close();
  std::ofstream(path, std::ios::trunc) << kept;
}

std::string fixed(double v, int digits = 4) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

}  // namespace

std::vector<std::pair<int64_t, double>> parse_learning_rate_from(
    const std::vector<std::string>& items) {
  std::vector<std::pair<int64_t, double>> out;
  for (const std::string& item : items) {
    const auto bad = [&](const std::string& why) {
      return std::invalid_argument("--lr-from '" + item + "': " + why);
    };
    const size_t colon = item.find(':');
    if (colon == std::string::npos) throw bad("write STEP:RATE, e.g. 8000:1e-4");
    const std::string step_text = item.substr(0, colon), rate_text = item.substr(colon + 1);
    int64_t step = 0;
    const auto [end, ec] =
        std::from_chars(step_text.data(), step_text.data() + step_text.size(), step);
    if (ec != std::errc() || end != step_text.data() + step_text.size() || step_text.empty())
      throw bad("the step is not a whole number");
    char* rate_end = nullptr;
    const double rate = std::strtod(rate_text.c_str(), &rate_end);
    if (rate_text.empty() || *rate_end != '\0') throw bad("the rate is not a number");
    if (step < 1) throw bad("the step must be 1 or more");
    if (!std::isfinite(rate) || rate < 0) throw bad("the rate must be a number 0 or more");
    for (const auto& [s, r] : out)
      if (s == step) throw bad("step " + std::to_string(step) + " is given twice");
    out.emplace_back(step, rate);
  }
  std::sort(out.begin(), out.end());
  return out;
}

double learning_rate_at(const TrainOptions& options, int64_t step) {
  double rate = options.learning_rate;
  int64_t latest = 0;  // the entries need not be sorted
  for (const auto& [from, r] : options.learning_rate_from) {
    if (step >= from && from > latest) {
      rate = r;
      latest = from;
    }
  }
  return rate;
}

ModelFile initial_model(const ModelInfo& info, uint64_t seed) {
  return to_file(initialise(info, seed), nullptr);
}

std::vector<std::vector<float>> torch_outputs(const ModelFile& model, const Example& example,
                                              const std::vector<float>& style) {
  const ModelInfo info = info_from_json(model.header, "<model>");
  check_parameters(model, info, "<model>");
  if (!style.empty() && style.size() != size_t(info.sizes.style))
    throw std::invalid_argument("the style vector has " + std::to_string(style.size()) +
                                " numbers; the network reads " + std::to_string(info.sizes.style));
  Network net = network_from_file(model, info);
  torch::NoGradGuard no_grad;
  Batch batch = make_batch({&example}, int64_t(info.alphabet.size()));
  torch::Tensor s;
  if (info.sizes.style > 0)
    s = style.empty() ? torch::zeros({1, info.sizes.style})
                      : torch::tensor(style).view({1, info.sizes.style});
  torch::Tensor out = forward(net, batch, s).squeeze(0).contiguous();
  std::vector<std::vector<float>> rows(size_t(out.size(0)));
  for (int64_t t = 0; t < out.size(0); ++t) {
    torch::Tensor row = out[t];
    rows[size_t(t)].assign(row.data_ptr<float>(), row.data_ptr<float>() + row.numel());
  }
  return rows;
}

double torch_loss(const ModelFile& model, const std::vector<Example>& examples,
                  const std::vector<float>& style) {
  const ModelInfo info = info_from_json(model.header, "<model>");
  check_parameters(model, info, "<model>");
  if (!style.empty() && style.size() != size_t(info.sizes.style))
    throw std::invalid_argument("the style vector does not fit the network");
  Network net = network_from_file(model, info);
  if (!style.empty()) net.p[kStyleParameter] = torch::tensor(style);
  return evaluate(net, examples, 16).per_point;
}

TrainResult train(const TrainOptions& options, const std::vector<Line>& train_lines,
                  const std::vector<Line>& valid_lines) {
  const std::string ckpt_path =
      options.checkpoint_path.empty() ? options.model_path + ".ckpt" : options.checkpoint_path;
  const std::string log_path =
      options.log_path.empty() ? options.model_path + ".log.csv" : options.log_path;
  auto say = [&](const std::string& s) {
    if (options.progress) options.progress(s);
  };
  // The folders of what it writes, made now: the first checkpoint comes minutes into the run, too
  // late to learn that `-o runs/anna/net.psrnn` had no folder.
  for (const std::string& path : {options.model_path, ckpt_path, log_path}) {
    const std::filesystem::path parent = std::filesystem::absolute(path).parent_path();
    std::error_code ec;
    std::filesystem::create_directories(parent, ec);
    if (ec)
      throw std::runtime_error("cannot make the folder " + parent.string() + ": " + ec.message());
  }
  torch::set_num_threads(std::max(1, options.threads));

  // Where we start: a fresh network, or the checkpoint.
  Network net;
  Adam adam;
  uint64_t order_seed = options.seed;  // an exact resume keeps the checkpoint's batch order
  size_t batch_size = options.batch;
  int64_t step = 0;
  uint64_t epoch = 0;
  size_t batch_index = 0;
  double wall_before = 0;
  nlohmann::json record;
  // With init_keeps_writers: the warm start's style table and the writer of each of its rows.
  torch::Tensor init_table;
  std::vector<int> init_writers;
  if (options.resume) {
    ModelFile ckpt = load_model_file(ckpt_path);
    if (ckpt.header.value("kind", "") != "checkpoint")
      throw ModelError(ckpt_path + " is not a training checkpoint");
    const ModelInfo info = info_from_json(ckpt.header, ckpt_path);
    check_parameters(ckpt, info, ckpt_path);
    net = network_from_file(ckpt, info);
    std::vector<int> writers;
    torch::Tensor table = writers_table(ckpt, info, ckpt_path, writers);
    if (table.defined()) set_style_table(net, writers, table);
    const nlohmann::json& tr = ckpt.header.at("trainer");
    step = tr.at("step").get<int64_t>();
    epoch = tr.at("epoch").get<uint64_t>();
    batch_index = tr.at("batch_index").get<size_t>();
    wall_before = tr.value("wall_seconds", 0.0);
    order_seed = tr.at("seed").get<uint64_t>();
    batch_size = tr.at("batch").get<size_t>();
    if (order_seed != options.seed || batch_size != options.batch)
      say("note: continuing with the checkpoint's seed and batch size");
    record = ckpt.header.value("training", nlohmann::json::object());
    // The writers' vectors are rows by writer number; a corpus that numbers its writers otherwise
    // (made by other cleaning) would hand each row to another person, silently.
    const nlohmann::json was = record.value("corpus", nlohmann::json::object());
    if (info.sizes.style > 0 && was.contains("writer_names") &&
        options.corpus_record.contains("writer_names") &&
        was.at("writer_names") != options.corpus_record.at("writer_names"))
      throw std::invalid_argument(
          ckpt_path + " was trained on a corpus that numbers its writers otherwise (" +
          std::to_string(was.at("writer_names").size()) + " writers, this one " +
          std::to_string(options.corpus_record.at("writer_names").size()) +
          "): its writers' style vectors would be read for other people. Resume on the corpus it "
          "was trained on, or warm-start a new run from its model (docs/training.md)");
    adam.t = tr.at("adam_t").get<int64_t>();
    if (adam.t > 0)
      for (const auto& name : net.names) {
        adam.m[name] = to_torch(ckpt.tensors.at("m/" + name));
        adam.v[name] = to_torch(ckpt.tensors.at("v/" + name));
      }
    truncate_log(log_path, step);
    say("resumed " + ckpt_path + " at step " + std::to_string(step));
  } else if (!options.init_model_path.empty()) {
    ModelFile init = load_model_file(options.init_model_path);
    ModelInfo info = info_from_json(init.header, options.init_model_path);
    check_parameters(init, info, options.init_model_path);
    const int want_style = options.sizes.style;
    if (want_style > 0 && info.sizes.style == 0) {
      init = with_style_inputs(init, want_style);
      info = info_from_json(init.header, options.init_model_path);
      say("the warm start gets style inputs of " + std::to_string(want_style) +
          " (zero columns: it starts as the same function)");
    } else if (want_style > 0 && want_style != info.sizes.style) {
      throw std::invalid_argument(options.init_model_path + " has style inputs of " +
                                  std::to_string(info.sizes.style) + ", not " +
                                  std::to_string(want_style));
    }
    net = network_from_file(init, info);
    if (options.init_keeps_writers) {
      init_table = writers_table(init, info, options.init_model_path, init_writers);
      if (!init_table.defined())
        throw ModelError(options.init_model_path + " has no table of its writers' style vectors");
    }
    record["warm_start"] = {{"from", options.init_model_path},
                            {"its_training", init.header.value("training", nlohmann::json())}};
    say("warm start from " + options.init_model_path);
  } else {
    ModelInfo info;
    info.sizes = options.sizes;
    info.alphabet = collect_alphabet(train_lines);
    info.norm = offset_statistics(train_lines);
    if (info.alphabet.empty()) throw std::runtime_error("the training lines have no text");
    net = initialise(info, options.seed);
  }
  // A new style table (fresh or warm start), one row per training writer. Small random rows, not
  // zero: with zero rows and zero columns (a widened warm start) neither would get a gradient.
  // Without writers there is no table: every line reads the zero vector.
  std::vector<int> writers;
  if (net.info.sizes.style > 0 && !options.resume)
    for (const Line& l : train_lines)
      if (l.writer >= 0) writers.push_back(l.writer);
  std::sort(writers.begin(), writers.end());
  writers.erase(std::unique(writers.begin(), writers.end()), writers.end());
  if (!writers.empty()) {
    torch::manual_seed(options.seed + 1);
    const int64_t s = net.info.sizes.style;
    torch::Tensor table = torch::randn({int64_t(writers.size()), s}) * 0.1;
    size_t kept = 0;
    for (size_t i = 0; i < init_writers.size(); ++i) {
      const auto at = std::lower_bound(writers.begin(), writers.end(), init_writers[i]);
      if (at == writers.end() || *at != init_writers[i]) continue;
      table[at - writers.begin()] = init_table[int64_t(i)];
      ++kept;
    }
    set_style_table(net, writers, table);
    say("style vectors of " + std::to_string(s) + " for " + std::to_string(writers.size()) +
        " training writers" +
        (options.init_keeps_writers ? " (" + std::to_string(kept) + " from the warm start)" : ""));
  }
  if (net.info.sizes.style > 0)
    say("validation reads the zero style vector (its writers are not among the training writers)");
  if (!options.resume) start_log(log_path);  // a resumed run keeps its log's rows up to its step
  const ModelInfo& info = net.info;

  std::vector<Example> train_ex, valid_ex;
  for (const Line& l : train_lines)
    if (unknown_characters(info.alphabet, l.text).empty()) train_ex.push_back(encode(l, info));
  for (const Line& l : valid_lines) {
    if (valid_ex.size() >= options.valid_lines) break;
    if (unknown_characters(info.alphabet, l.text).empty()) valid_ex.push_back(encode(l, info));
  }
  std::vector<size_t> lengths;
  for (const Example& e : train_ex) lengths.push_back(e.offsets.size());
  BatchOrder order(lengths, batch_size, order_seed);

  const auto started = Clock::now();
  auto elapsed = [&] {
    return wall_before + std::chrono::duration<double>(Clock::now() - started).count();
  };
  TrainResult result;
  Evaluation last_valid;
  auto checkpoint = [&] {
    ModelFile file = to_file(net, &adam);
    record["steps"] = step;
    record["wall_seconds"] = elapsed();
    record["valid_nats_per_point"] = last_valid.per_point;
    record["valid_nats_per_line"] = last_valid.per_line;
    record["train_lines"] = train_ex.size();
    record["batch"] = batch_size;
    record["seed"] = order_seed;
    record["learning_rate"] = options.learning_rate;
    if (!options.learning_rate_from.empty())
      record["learning_rate_from"] = options.learning_rate_from;  // [[step, rate], ...]
    if (!options.corpus_record.is_null()) record["corpus"] = options.corpus_record;
    if (options.points_per_second > 0) record["points_per_second"] = options.points_per_second;
    file.header["training"] = record;
    file.header["kind"] = "checkpoint";
    file.header["trainer"] = {{"step", step},
                              {"epoch", epoch},
                              {"batch_index", batch_index},
                              {"seed", order_seed},
                              {"batch", batch_size},
                              {"adam_t", adam.t},
                              {"wall_seconds", elapsed()}};
    save_model_file(file, ckpt_path);
    ModelFile model = to_file(net, nullptr);
    model.header["kind"] = "model";
    if (record.contains("points_per_second"))
      model.header["points_per_second"] = record["points_per_second"];
    model.header["training"] = record;
    save_model_file(model, options.model_path);
  };

  auto last_checkpoint = Clock::now();
  std::ofstream log(log_path, std::ios::app);
  double recent = 0;
  int recent_n = 0;
  while (step < options.steps) {
    std::vector<const Example*> chosen;
    for (size_t i : order.batch(epoch, batch_index)) chosen.push_back(&train_ex[i]);
    if (++batch_index == order.batches_per_epoch()) {
      batch_index = 0;
      ++epoch;
    }
    Batch batch = make_batch(chosen, int64_t(info.alphabet.size()));
    const torch::Tensor style = writer_styles(net, chosen);
    torch::Tensor total = point_loss(forward(net, batch, style), batch, info.sizes.mixtures).sum();
    const double loss_sum = total.item<double>();
    torch::Tensor objective = total / double(batch.points);
    if (style.defined() && options.style_l2 > 0)
      objective = objective + options.style_l2 * style.pow(2).sum() / double(batch.lines);
    objective.backward();
    const double norm = clip_gradients(net, options.clip_norm);
    ++step;
    if (std::isfinite(loss_sum) && std::isfinite(norm)) {
      adam_step(net, adam, learning_rate_at(options, step));
    } else {
      for (const auto& name : net.names) net[name].mutable_grad().zero_();
      say("step " + std::to_string(step) + ": non-finite loss or gradient, update skipped");
    }
    const double per_point = loss_sum / double(batch.points);
    recent += per_point;
    ++recent_n;
    result.train_nats_per_point = per_point;
    std::string valid_cols = ",";
    if (options.validate_every > 0 &&
        (step % options.validate_every == 0 || step == options.steps) && !valid_ex.empty()) {
      last_valid = evaluate(net, valid_ex, batch_size);
      valid_cols = fixed(last_valid.per_point) + "," + fixed(last_valid.per_line, 2);
      say("step " + std::to_string(step) + "  train " + fixed(recent / recent_n) +
          " nats/point  valid " + fixed(last_valid.per_point) + " nats/point, " +
          fixed(last_valid.per_line, 1) + " nats/line  (" + fixed(elapsed(), 0) + " s)");
      recent = 0;
      recent_n = 0;
    }
    log << step << "," << epoch << "," << fixed(per_point) << ","
        << fixed(loss_sum / double(batch.lines), 2) << "," << valid_cols << "," << fixed(norm, 3)
        << "," << fixed(elapsed(), 1) << "\n";
    log.flush();
    const bool by_steps =
        options.checkpoint_every_steps > 0 && step % options.checkpoint_every_steps == 0;
    const bool by_time = std::chrono::duration<double>(Clock::now() - last_checkpoint).count() >=
                         options.checkpoint_minutes * 60;
    if (by_steps || by_time || step == options.steps) {
      checkpoint();
      last_checkpoint = Clock::now();
      say("checkpoint at step " + std::to_string(step) + " -> " + ckpt_path);
    }
  }
  result.steps = step;
  result.valid_nats_per_point = last_valid.per_point;
  result.valid_nats_per_line = last_valid.per_line;
  result.wall_seconds = elapsed();
  return result;
}

struct FineTuner::Impl {
  Network net;
  Adam adam;
  double learning_rate = 0, clip_norm = 0;
  double anchor_lambda = 0;
  std::map<std::string, torch::Tensor> anchor;  // w0 of anchor()
};

FineTuner::FineTuner(const ModelFile& base, const std::vector<std::string>& trainable,
                     double learning_rate, double clip_norm, int threads)
    : impl_(std::make_unique<Impl>()) {
  const ModelInfo info = info_from_json(base.header, "<base network>");
  check_parameters(base, info, "<base network>");
  torch::set_num_threads(std::max(1, threads));
  impl_->net = network_from_file(base, info);
  impl_->learning_rate = learning_rate;
  impl_->clip_norm = clip_norm;
  // clip_gradients and adam_step walk net.names: only the trained parameters go there.
  Network& net = impl_->net;
  if (std::find(trainable.begin(), trainable.end(), kStyleParameter) != trainable.end()) {
    if (info.sizes.style == 0)
      throw std::invalid_argument(
          "the network has no style inputs: a style vector cannot be fitted");
    net.p[kStyleParameter] = torch::zeros({int64_t(info.sizes.style)}).set_requires_grad(true);
  }
  for (const std::string& name : trainable)
    if (!net.p.count(name)) throw std::invalid_argument("the network has no parameter " + name);
  for (const std::string& name : net.names) {
    const bool trains = std::find(trainable.begin(), trainable.end(), name) != trainable.end();
    net.p[name].set_requires_grad(trains);
  }
  net.names = trainable;
}

FineTuner::~FineTuner() = default;

double FineTuner::step(const std::vector<Example>& batch_lines) {
  Network& net = impl_->net;
  std::vector<const Example*> chosen;
  for (const Example& e : batch_lines) chosen.push_back(&e);
  Batch batch = make_batch(chosen, int64_t(net.info.alphabet.size()));
  const torch::Tensor style = shared_style(net, batch.lines);
  torch::Tensor total =
      point_loss(forward(net, batch, style), batch, net.info.sizes.mixtures).sum();
  const double loss_sum = total.item<double>();
  if (net.names.empty()) return loss_sum / double(batch.points);
  torch::Tensor objective = total / double(batch.points);
  if (impl_->anchor_lambda > 0)
    for (const auto& [name, w0] : impl_->anchor)
      objective = objective + impl_->anchor_lambda * (net.p.at(name) - w0).pow(2).sum();
  objective.backward();
  const double norm = clip_gradients(net, impl_->clip_norm);
  if (std::isfinite(loss_sum) && std::isfinite(norm))
    adam_step(net, impl_->adam, impl_->learning_rate);
  else
    for (const auto& name : net.names) net[name].mutable_grad().zero_();
  return loss_sum / double(batch.points);
}

double FineTuner::loss(const std::vector<Example>& examples) {
  return evaluate(impl_->net, examples, 16).per_point;
}

void FineTuner::anchor(double lambda) {
  if (!(lambda >= 0) || !std::isfinite(lambda))
    throw std::invalid_argument("the L2-SP weight must be 0 or more");
  impl_->anchor_lambda = lambda;
  impl_->anchor.clear();
  torch::NoGradGuard no_grad;
  for (const std::string& name : impl_->net.names)
    impl_->anchor[name] = impl_->net.p.at(name).detach().clone();
}

double FineTuner::anchor_distance() const {
  torch::NoGradGuard no_grad;
  double sum = 0;
  for (const auto& [name, w0] : impl_->anchor)
    sum += (impl_->net.p.at(name) - w0).pow(2).sum().item<double>();
  return sum;
}

std::map<std::string, synth::rnn::Tensor> FineTuner::parameters() const {
  std::map<std::string, synth::rnn::Tensor> out;
  for (const std::string& name : impl_->net.names) out[name] = from_torch(impl_->net.p.at(name));
  return out;
}

void FineTuner::set_parameters(const std::map<std::string, synth::rnn::Tensor>& values) {
  torch::NoGradGuard no_grad;
  for (const auto& [name, value] : values) {
    torch::Tensor& p = impl_->net.p.at(name);
    if (p.sizes().vec() != value.shape)
      throw std::invalid_argument("parameter " + name + " has another shape");
    p.copy_(to_torch(value));
  }
}

}  // namespace synth::rnn
