#include "synth/rnn/style_inputs.h"

#include <algorithm>
#include <stdexcept>

#include "synth/rnn/network_shape.h"

namespace synth::rnn {

ModelFile with_style_inputs(const ModelFile& model, int style) {
  if (style < 1) throw std::invalid_argument("the style size must be at least 1");
  const ModelInfo old_info = info_from_json(model.header, "<network>");
  check_parameters(model, old_info, "<network>");
  if (old_info.sizes.style != 0)
    throw ModelError("the network already has style inputs of " +
                     std::to_string(old_info.sizes.style));
  ModelInfo info = old_info;
  info.sizes.style = style;
  ModelFile out;
  out.header = model.header;
  out.header.erase("trainer");
  out.header.erase("kind");
  const nlohmann::json sizes = info_to_json(info);
  for (const auto& [key, value] : sizes.items()) out.header[key] = value;
  for (const auto& [name, shape] : parameter_shapes(info)) {
    const Tensor& from = model.tensors.at("p/" + name);
    if (from.shape == shape) {
      out.tensors["p/" + name] = from;
      continue;
    }
    // A w_ih: the old columns, then `style` zeros, row by row (row-major).
    const int64_t rows = shape.at(0), cols = shape.at(1), old_cols = from.shape.at(1);
    Tensor t;
    t.shape = shape;
    t.data.assign(size_t(rows * cols), 0.0f);
    for (int64_t r = 0; r < rows; ++r)
      std::copy(from.data.begin() + r * old_cols, from.data.begin() + (r + 1) * old_cols,
                t.data.begin() + r * cols);
    out.tensors["p/" + name] = std::move(t);
  }
  return out;
}

}  // namespace synth::rnn
