#include "synth/rnn/network_shape.h"

#include <algorithm>

namespace synth::rnn {

std::vector<std::pair<std::string, std::vector<int64_t>>> parameter_shapes(const ModelInfo& info) {
  const int64_t h = info.sizes.hidden, a = int64_t(info.alphabet.size()), k = info.sizes.window;
  const int64_t s = info.sizes.style;
  std::vector<std::pair<std::string, std::vector<int64_t>>> shapes = {
      {"l1_w_ih", {4 * h, input_size() + a + s}},
      {"l1_w_hh", {4 * h, h}},
      {"l1_b", {4 * h}},
      {"win_w", {3 * k, h}},
      {"win_b", {3 * k}},
  };
  for (int n = 2; n <= info.sizes.layers; ++n) {
    const std::string l = "l" + std::to_string(n);
    shapes.push_back({l + "_w_ih", {4 * h, input_size() + h + a + s}});
    shapes.push_back({l + "_w_hh", {4 * h, h}});
    shapes.push_back({l + "_b_ih", {4 * h}});
    shapes.push_back({l + "_b_hh", {4 * h}});
  }
  shapes.push_back({"out_w", {output_size(info.sizes), h * info.sizes.layers}});
  shapes.push_back({"out_b", {output_size(info.sizes)}});
  return shapes;
}

nlohmann::json info_to_json(const ModelInfo& info) {
  nlohmann::json j = {{"hidden", info.sizes.hidden},   {"layers", info.sizes.layers},
                      {"window", info.sizes.window},   {"mixtures", info.sizes.mixtures},
                      {"alphabet", info.alphabet},     {"offset_unit", "x-height"},
                      {"offset_mean", info.norm.mean}, {"offset_std", info.norm.std}};
  // Only when there is a style input, so a file without one keeps the header it always had.
  if (info.sizes.style > 0) j["style"] = info.sizes.style;
  if (!info.style_mean.empty()) {
    j["style_mean"] = info.style_mean;
    j["style_std"] = info.style_std;
  }
  return j;
}

ModelInfo info_from_json(const nlohmann::json& header, const std::string& path) {
  ModelInfo info;
  try {
    info.sizes.hidden = header.at("hidden").get<int>();
    info.sizes.layers = header.at("layers").get<int>();
    info.sizes.window = header.at("window").get<int>();
    info.sizes.mixtures = header.at("mixtures").get<int>();
    info.alphabet = header.at("alphabet").get<std::string>();
    info.norm.mean = header.at("offset_mean").get<std::array<float, 2>>();
    info.norm.std = header.at("offset_std").get<std::array<float, 2>>();
    info.sizes.style = header.value("style", 0);
    if (header.contains("style_mean")) {
      info.style_mean = header.at("style_mean").get<std::vector<float>>();
      info.style_std = header.at("style_std").get<std::vector<float>>();
    }
  } catch (const nlohmann::json::exception& e) {
    throw ModelError(path + ": the header lacks a size or the alphabet (" + e.what() + ")");
  }
  const Sizes& s = info.sizes;
  if (s.hidden < 1 || s.hidden > 4096 || s.layers < 1 || s.layers > 8 || s.window < 1 ||
      s.window > 100 || s.mixtures < 1 || s.mixtures > 100 || s.style < 0 || s.style > 256)
    throw ModelError(path + ": implausible network sizes");
  if (!info.style_mean.empty() &&
      (info.style_mean.size() != size_t(s.style) || info.style_std.size() != size_t(s.style) ||
       !std::all_of(info.style_std.begin(), info.style_std.end(), [](float v) { return v >= 0; })))
    throw ModelError(path + ": the writers' style distribution does not match the style size");
  if (info.alphabet.empty() ||
      !std::all_of(info.alphabet.begin(), info.alphabet.end(), is_printable_ascii))
    throw ModelError(path + ": the alphabet must be non-empty printable ASCII");
  if (!(info.norm.std[0] > 0) || !(info.norm.std[1] > 0))
    throw ModelError(path + ": the offset normalisation must have a positive std");
  return info;
}

void check_parameters(const ModelFile& file, const ModelInfo& info, const std::string& path) {
  for (const auto& [name, shape] : parameter_shapes(info)) {
    auto it = file.tensors.find("p/" + name);
    if (it == file.tensors.end())
      throw ModelError(path + " does not match its sizes: parameter " + name + " is missing");
    if (it->second.shape != shape)
      throw ModelError(path + " does not match its sizes: parameter " + name +
                       " has the wrong shape");
  }
}

bool is_printable_ascii(char c) {
  return c >= ' ' && c <= '~';
}

std::string unknown_characters(const std::string& alphabet, const std::string& text) {
  std::string unknown;
  for (char c : text) {
    if (alphabet.find(c) == std::string::npos && unknown.find(c) == std::string::npos)
      unknown.push_back(c);
  }
  return unknown;
}

}  // namespace synth::rnn
