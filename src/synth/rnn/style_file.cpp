#include "synth/rnn/style_file.h"

#include <cstdint>
#include <cstdio>
#include <cstring>

#include "synth/rnn/dataset.h"

namespace synth::rnn {
namespace {

// FNV-1a, 64 bits: no cryptographic claim, only "is this the same network".
struct Fnv {
  uint64_t h = 1469598103934665603ull;
  void add(const void* data, size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  }
  void add(const std::string& s) { add(s.data(), s.size() + 1); }
};

}  // namespace

std::string model_fingerprint(const ModelFile& model) {
  const ModelInfo info = info_from_json(model.header, "<network>");
  check_parameters(model, info, "<network>");
  Fnv f;
  f.add(info_to_json(info).dump());
  for (const auto& [name, shape] : parameter_shapes(info)) {
    const Tensor& t = model.tensors.at("p/" + name);
    f.add(name);
    f.add(t.data.data(), t.data.size() * sizeof(float));
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(f.h));
  return hex;
}

void save_style_file(const StyleFile& style, const std::string& path) {
  ModelFile file;
  file.header = {{"kind", "style"},
                 {"style_version", kStyleFileVersion},
                 {"name", style.name},
                 {"base_fingerprint", style.base_fingerprint},
                 {"priming_text", style.priming.line.text},
                 {"adapt", style.record}};
  for (const auto& [name, t] : style.parameters) file.tensors["p/" + name] = t;
  Tensor priming;
  priming.shape = {int64_t(style.priming.line.offsets.size()), 3};
  for (const auto& o : style.priming.line.offsets)
    priming.data.insert(priming.data.end(), o.begin(), o.end());
  file.tensors["priming"] = priming;
  if (!style.style_vector.empty())
    file.tensors["style_vector"] = Tensor{{int64_t(style.style_vector.size())}, style.style_vector};
  save_model_file(file, path);
}

StyleFile load_style_file(const std::string& path, const ModelFile& base) {
  ModelFile file = load_model_file(path);
  const nlohmann::json& h = file.header;
  if (h.value("kind", "") != "style")
    throw ModelError(path +
                     " is a network file, not a style (give it with --model, or a style "
                     "made by `penscript adapt`)");
  const int version = h.value("style_version", 0);
  if (version != kStyleFileVersion)
    throw ModelError(path + " is a style of version " + std::to_string(version) +
                     "; this penscript reads version " + std::to_string(kStyleFileVersion) +
                     ": adapt it again with `penscript adapt`");
  StyleFile style;
  try {
    style.name = h.at("name").get<std::string>();
    style.base_fingerprint = h.at("base_fingerprint").get<std::string>();
    style.priming.line.text = h.at("priming_text").get<std::string>();
    style.record = h.value("adapt", nlohmann::json::object());
  } catch (const nlohmann::json::exception& e) {
    throw ModelError(path + ": damaged style header (" + e.what() + ")");
  }
  const std::string base_print = model_fingerprint(base);
  if (style.base_fingerprint != base_print)
    throw ModelError("the style '" + style.name + "' (" + path +
                     ") was adapted from another network (fingerprint " + style.base_fingerprint +
                     ", this one is " + base_print + "): run `penscript adapt --style " +
                     style.name + "` again with this network");
  const ModelInfo info = info_from_json(base.header, "<network>");
  std::map<std::string, std::vector<int64_t>> shapes;
  for (const auto& [name, shape] : parameter_shapes(info)) shapes[name] = shape;
  for (auto& [key, t] : file.tensors) {
    if (key == "priming") continue;
    if (key == "style_vector") {
      if (t.shape != std::vector<int64_t>{info.sizes.style} || info.sizes.style == 0)
        throw ModelError(path + ": its style vector does not fit the network: damaged style");
      style.style_vector = t.data;
      continue;
    }
    const std::string name = key.rfind("p/", 0) == 0 ? key.substr(2) : "";
    if (!shapes.count(name) || shapes[name] != t.shape)
      throw ModelError(path + ": tensor " + key + " does not fit the network: damaged style");
    style.parameters[name] = std::move(t);
  }
  auto priming = file.tensors.find("priming");
  if (priming == file.tensors.end() || priming->second.shape.size() != 2 ||
      priming->second.shape[1] != 3)
    throw ModelError(path + ": the priming line is missing: damaged style");
  const Tensor& p = priming->second;
  for (int64_t i = 0; i < p.shape[0]; ++i)
    style.priming.line.offsets.push_back(
        {p.data[size_t(3 * i)], p.data[size_t(3 * i + 1)], p.data[size_t(3 * i + 2)]});
  const std::string unknown = unknown_characters(info.alphabet, style.priming.line.text);
  if (!unknown.empty()) throw ModelError(path + ": the priming text has unknown characters");
  return style;
}

ModelFile apply_style(const ModelFile& base, const StyleFile& style) {
  ModelFile out = base;
  for (const auto& [name, t] : style.parameters) {
    auto it = out.tensors.find("p/" + name);
    if (it == out.tensors.end() || it->second.shape != t.shape)
      throw ModelError("the style's parameter " + name + " does not fit the network");
    it->second = t;
  }
  return out;
}

}  // namespace synth::rnn
