#include "bench_args.h"

#include <sstream>
#include <stdexcept>

namespace style_bench {
namespace {

const char* kUsage =
    "usage: style_bench --corpus DIR [--split valid|test] [--model FILE] [--baseline FILE] "
    "[--writers N] [--only ID,ID] [--sizes 5,10,20] [--eval N] [--threads N] [--out DIR] "
    "[--figure FILE.svg] [--no-ocr] [--no-post-train] [--train output|top|all] [--steps N] "
    "[--lr X] [--l2-sp X] [--rehearsal N] [--patience N] [--max-seconds S] [--style-steps N] "
    "[--style-lr X] [--style-patience N] [--style-l2 X]";

std::vector<size_t> parse_list(const std::string& s) {
  std::vector<size_t> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(std::stoul(item));
  return out;
}

}  // namespace

BenchArgs parse_args(int argc, char** argv) {
  BenchArgs b;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value\n" + kUsage);
      return argv[++i];
    };
    if (a == "--model")
      b.model = next();
    else if (a == "--baseline")
      b.baseline = next();
    else if (a == "--corpus")
      b.corpus = next();
    else if (a == "--split")
      b.split = next();
    else if (a == "--writers")
      b.writers = std::stoul(next());
    else if (a == "--sizes")
      b.sizes = parse_list(next());
    else if (a == "--only")
      b.only = parse_list(next());
    else if (a == "--eval")
      b.eval = std::stoul(next());
    else if (a == "--threads")
      b.threads = std::stoi(next());
    else if (a == "--out")
      b.out = next();
    else if (a == "--figure")
      b.figure = next();
    else if (a == "--no-ocr")
      b.ocr = false;
    else if (a == "--no-post-train")
      b.post_train = false;
    else if (a == "--train")
      b.tuning.trainable = synth::rnn::parse_trainable(next());
    else if (a == "--steps")
      b.tuning.steps = std::stoi(next());
    else if (a == "--lr")
      b.tuning.learning_rate = std::stod(next());
    else if (a == "--l2-sp")
      b.tuning.l2_sp = std::stod(next());
    else if (a == "--rehearsal")
      b.tuning.rehearsal = std::stoul(next());
    else if (a == "--patience")
      b.tuning.patience = std::stoi(next());
    else if (a == "--max-seconds")
      b.tuning.max_seconds = std::stod(next());
    else if (a == "--style-steps")
      b.style_steps = std::stoi(next());
    else if (a == "--style-lr")
      b.style_lr = std::stod(next());
    else if (a == "--style-patience")
      b.style_patience = std::stoi(next());
    else if (a == "--style-l2")
      b.style_l2 = std::stod(next());
    else
      throw std::invalid_argument("unknown option " + a + "\n" + kUsage);
  }
  if (b.corpus.empty()) throw std::invalid_argument(std::string("--corpus is needed\n") + kUsage);
  if (b.split != "valid" && b.split != "test")
    throw std::invalid_argument("--split is valid (tuning) or test (evaluation)");
  if (b.sizes.empty() || b.eval == 0) throw std::invalid_argument("--sizes and --eval, please");
  if (b.tuning.trainable == synth::rnn::Trainable::style)
    throw std::invalid_argument("--train style is measured anyway: --style-steps, --style-lr");
  return b;
}

}  // namespace style_bench
