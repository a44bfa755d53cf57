// penscript train: trains the handwriting network on a corpus (docs/training.md). In the
// penscript-torch helper, which `penscript train` execs (apps/penscript/cmd_torch.cpp).
#include <cstdlib>
#include <iostream>

#include "command.h"
#include "synth/rnn/corpus_lines.h"
#include "synth/rnn/trainer.h"
#include "torch_commands.h"

namespace {

struct TrainArgs {
  std::string corpus, output, checkpoint, log;
  synth::rnn::TrainOptions options;
  synth::rnn::PrepareOptions prepare;
  size_t max_lines = 0;
  std::vector<std::string> lr_from;  // STEP:RATE items
};

app::CommandRegistration train_command{
    {"train", app::kTrainDescription, [](CLI::App& sub) -> std::function<int()> {
       auto args = std::make_shared<TrainArgs>();
       auto& o = args->options;
       sub.add_option("--corpus", args->corpus, "corpus folder (train.jsonl, valid.jsonl)")
           ->required();
       sub.add_option("-o,--output", args->output, "the model file to write")->required();
       sub.add_option("--steps", o.steps, "train until this many steps in total");
       sub.add_option("--batch", o.batch, "lines per step");
       sub.add_option("--hidden", o.sizes.hidden, "LSTM units per layer");
       sub.add_option("--layers", o.sizes.layers, "LSTM layers");
       sub.add_option("--window", o.sizes.window, "attention Gaussians (K)");
       sub.add_option("--mixtures", o.sizes.mixtures, "output mixture components (M)");
       sub.add_option("--style-size", o.sizes.style,
                      "a style vector of S numbers per training writer, an input of every LSTM "
                      "layer (0: none); with --init, widens a network without style inputs");
       sub.add_option("--style-l2", o.style_l2,
                      "L2 penalty on the writers' style vectors (weight * mean |s|^2 per line)")
           ->capture_default_str();
       sub.add_option("--seed", o.seed, "seed of the initial weights and the batch order");
       sub.add_flag("--resume", o.resume, "continue from the checkpoint (MODEL.ckpt)");
       sub.add_option("--init", o.init_model_path,
                      "warm start: begin from this trained model's weights (step 0)");
       sub.add_flag("--init-keeps-writers", o.init_keeps_writers,
                    "with --init: keep its style vectors of the training writers it has (by "
                    "writer id: the corpus must number its writers as its own did)");
       sub.add_option("--lr", o.learning_rate, "Adam learning rate");
       sub.add_option("--lr-from", args->lr_from,
                      "STEP:RATE, repeatable: the learning rate from that step on (a schedule "
                      "that a resumed run follows, e.g. --lr-from 8000:1e-4)");
       sub.add_option("--clip", o.clip_norm, "global gradient-norm clip");
       sub.add_option("--threads", o.threads, "libtorch threads");
       sub.add_option("--checkpoint-minutes", o.checkpoint_minutes, "minutes between checkpoints");
       sub.add_option("--checkpoint", args->checkpoint, "checkpoint file (default MODEL.ckpt)");
       sub.add_option("--log", args->log, "loss log, CSV (default MODEL.log.csv)");
       sub.add_option("--validate-every", o.validate_every, "steps between validations");
       sub.add_option("--valid-lines", o.valid_lines, "held-out lines used for validation");
       sub.add_option("--spacing", args->prepare.spacing,
                      "resample points this far apart (x-heights)");
       sub.add_option("--max-points", args->prepare.max_points, "leave out longer lines (points)");
       sub.add_option("--max-chars", args->prepare.max_chars,
                      "leave out longer lines (characters)");
       sub.add_option("--max-lines", args->max_lines, "use at most this many training lines");
       return [args] {
         // Spinning OpenMP workers slow everything down on a shared machine.
         setenv("OMP_WAIT_POLICY", "PASSIVE", 0);
         auto& opt = args->options;
         opt.learning_rate_from = synth::rnn::parse_learning_rate_from(args->lr_from);
         opt.model_path = args->output;
         opt.checkpoint_path = args->checkpoint;
         opt.log_path = args->log;
         opt.progress = [](const std::string& s) { std::cout << s << std::endl; };
         synth::rnn::CorpusLines data = synth::rnn::read_corpus_lines(
             args->corpus, args->prepare, args->max_lines, args->options.valid_lines);
         opt.corpus_record = data.record;
         // With every point kept (--spacing 0), the steps are the corpus's samples in time, so
         // the network's ink can carry time stamps.
         if (args->prepare.spacing <= 0 && data.record.value("rate_hz", 0.0) > 0)
           opt.points_per_second = data.record["rate_hz"].get<double>();
         std::cout << "corpus " << args->corpus << ": " << data.train.size() << " training lines, "
                   << data.valid.size() << " held-out lines (" << data.skipped << " left out), "
                   << "x-height " << data.x_height_mm << " mm" << std::endl;
         synth::rnn::TrainResult r = synth::rnn::train(opt, data.train, data.valid);
         std::cout << "trained to step " << r.steps << " in " << r.wall_seconds << " s; valid "
                   << r.valid_nats_per_point << " nats/point; model " << opt.model_path << "\n";
         return 0;
       };
     }}};

}  // namespace
