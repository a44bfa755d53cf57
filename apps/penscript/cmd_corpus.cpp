// penscript corpus -o DIR --lines N --seed S [--writers W] [--holdout-font NAME]
// penscript corpus --unipen DIR -o OUT [--sheet DIR]
// Generates the synthetic training corpus, or converts a UNIPEN release of real handwriting, into
// the same JSON Lines (docs/corpus.md).
#include <iostream>

#include "command.h"
#include "engine_options.h"
#include "synth/corpus/generate.h"
#include "synth/corpus/unipen_corpus.h"
#include "synth/font/font_library.h"

namespace {

app::CommandRegistration reg{
    {"corpus", "generate the synthetic handwriting training corpus (JSON Lines)",
     [](CLI::App& sub) {
       auto o = std::make_shared<synth::corpus::CorpusOptions>();
       auto fonts = std::make_shared<std::string>();
       auto quiet = std::make_shared<bool>(false);
       auto unipen = std::make_shared<synth::corpus::unipen::CorpusOptions>();
       auto sites = std::make_shared<std::string>();
       // The synthetic writers' x-height and neatness, spelled as every engine option is.
       auto writing = std::make_shared<app::EngineArgs>();
       writing->options.x_height_mm = o->x_height_mm;
       writing->options.bias = o->bias;
       sub.add_option("-o,--output", o->out_dir,
                      "output directory (train.jsonl, valid.jsonl, meta.json)")
           ->required();
       sub.add_option("--lines", o->lines, "lines in total (train + valid)");
       sub.add_option("--seed", o->seed, "same seed, same corpus");
       sub.add_option("--writers", o->writers, "synthetic writers (each keeps one style)");
       sub.add_option("--valid-fraction", o->valid_fraction,
                      "share of writers held out for validation (0.1)");
       sub.add_option("--holdout-font", o->holdout_font, "a font seen only in validation");
       sub.add_option("--fonts", *fonts, "comma-separated fonts (default: all shipped)");
       app::add_engine_options(sub, *writing, app::kEngineXHeight | app::kEngineBias);
       sub.add_option("--rate", o->sample_rate_hz, "points per second of pen time (100)");
       sub.add_option("--words", o->words_path, "word list (/usr/share/dict/american-english)");
       sub.add_flag("-q,--quiet", *quiet, "no progress");
       sub.add_option("--unipen", unipen->root,
                      "convert this UNIPEN release (holds data/ and include/) instead");
       sub.add_option("--test-fraction", unipen->test_fraction,
                      "--unipen: share of writers kept for evaluation only (0.06)");
       sub.add_option("--sheet", unipen->sheet_dir,
                      "--unipen: write a contact sheet per site (SVG) into this folder");
       sub.add_option("--sites", *sites, "--unipen: comma-separated sites (default: all)");
       return [o, fonts, quiet, unipen, sites, writing, cli = &sub] {
         const synth::Options written = app::engine_options(*writing);
         o->x_height_mm = written.x_height_mm;
         o->bias = written.bias;
         if (!unipen->root.empty()) {
           unipen->out_dir = o->out_dir;
           unipen->seed = o->seed;
           if (cli->count("--valid-fraction")) unipen->valid_fraction = o->valid_fraction;
           if (app::x_height_given(*cli)) unipen->line.x_height_mm = o->x_height_mm;
           if (cli->count("--rate")) unipen->line.rate_hz = o->sample_rate_hz;
           unipen->sites = synth::font::split_font_list(*sites);
           auto report = synth::corpus::unipen::build_corpus(*unipen, [&](const std::string& s) {
             if (!*quiet) std::cerr << "\rsite " << s << "   " << std::flush;
           });
           if (!*quiet) std::cerr << "\r";
           std::cout << report.table();
           for (const auto& e : report.errors) std::cout << "skipped: " << e << "\n";
           const auto& m = report.meta;
           std::cout << "wrote " << o->out_dir << ": " << m.train_lines << " train + "
                     << m.valid_lines << " valid + " << m.test_lines << " test lines, " << m.writers
                     << " writers (" << m.valid_writers.size() << " valid, "
                     << m.test_writers.size() << " test), " << report.points << " points at "
                     << m.rate_hz << " Hz\n";
           return 0;
         }
         o->fonts = synth::font::split_font_list(*fonts);
         auto stats = synth::corpus::generate_corpus(*o, [&](size_t done) {
           if (!*quiet) std::cerr << "\r" << done << " lines" << std::flush;
         });
         if (!*quiet) std::cerr << "\r";
         std::cout << "wrote " << o->out_dir << ": " << stats.meta.train_lines << " train + "
                   << stats.meta.valid_lines << " valid lines, " << stats.meta.writers
                   << " writers (" << stats.meta.valid_writers.size() << " held out), "
                   << stats.meta.fonts.size() << " fonts"
                   << (stats.meta.holdout_font.empty() ? ""
                                                       : " + held-out " + stats.meta.holdout_font)
                   << ", " << stats.points << " points, " << stats.seconds << " s, "
                   << stats.lines_per_second() << " lines/s\n";
         return 0;
       };
     }}};

}  // namespace
