// penscript merge --template FILE --data FILE.csv [--format card-a6|envelope-dl|...]
//   [--return-address FILE] [--seed N] [--engine E] (--svg DIR | --json FILE)
// A mail merge: one letter per row of the data, each with its own seed. The whole merge is checked
// first (the data, the template, every field, every letter on its card or envelope and on the
// machine's bed); only then is anything written, so it is made whole or not at all.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>

#include "command.h"
#include "engine_options.h"
#include "fleet/merge_jobs.h"
#include "ink/ink_svg.h"
#include "machine/profile.h"
#include "merge/letter.h"
#include "merge/merge.h"
#include "output_files.h"
#include "synth/engine.h"

namespace {

struct MergeArgs {
  std::string template_file, data_file, format = "card-a6", return_file, profile_file;
  app::EngineArgs engine;  // --seed is the base seed: each letter's is derived from it and its row
  std::string svg_dir, json_file;
};

int report(const std::vector<std::string>& problems, size_t total) {
  std::fprintf(stderr, "penscript merge: %zu problem%s; nothing was written:\n", total,
               total == 1 ? "" : "s");
  for (const std::string& p : problems) std::fprintf(stderr, "  %s\n", p.c_str());
  if (total > problems.size()) std::fprintf(stderr, "  and %zu more\n", total - problems.size());
  return 1;
}

int run_merge(const MergeArgs& a) {
  if (a.svg_dir.empty() && a.json_file.empty()) {
    throw std::invalid_argument("say what to make: --svg DIR (previews), --json FILE (documents)");
  }
  try {
    const merge::Template body =
        merge::parse_template(app::read_file(a.template_file, "template"), a.template_file);
    std::optional<merge::Template> back;
    if (!a.return_file.empty()) {
      back = merge::parse_template(app::read_file(a.return_file, "return address"), a.return_file);
    }
    const merge::CsvTable data = merge::read_csv_file(a.data_file);
    std::unique_ptr<synth::Engine> engine = synth::make_engine(app::engine_name(a.engine));
    merge::MergeOptions mo;
    mo.format = a.format;
    mo.options = app::engine_options(a.engine);
    const machine::Profile profile =
        a.profile_file.empty() ? machine::default_profile() : machine::load_profile(a.profile_file);
    const fleet::CheckedMerge merged =
        fleet::check_merge(data, body, back ? &*back : nullptr, mo, *engine, profile);
    const std::vector<merge::Document>& docs = merged.documents;
    const std::vector<merge::Letter>& letters = merged.letters;

    if (!a.svg_dir.empty()) {
      std::filesystem::create_directories(a.svg_dir);
      const size_t digits = std::to_string(docs.size()).size();
      for (size_t i = 0; i < letters.size(); ++i) {
        ink::SvgOptions so;
        so.page_width_mm = letters[i].format.width_mm;
        so.page_height_mm = letters[i].format.height_mm;
        so.margin_mm = 0;
        so.page_border = true;
        std::string n = std::to_string(docs[i].row);
        n.insert(0, digits - n.size(), '0');
        app::write_file(a.svg_dir + "/row-" + n + ".svg", ink::to_svg(letters[i].ink, so));
      }
    }
    if (!a.json_file.empty())
      app::write_file(a.json_file, merge::documents_to_json(docs).dump(2) + "\n");
    std::fprintf(stderr, "%zu letters on %s (engine %s, base seed %llu)%s%s%s%s\n", docs.size(),
                 letters.front().format.description.c_str(), engine->name().c_str(),
                 static_cast<unsigned long long>(mo.options.seed),
                 a.svg_dir.empty() ? "" : ", previews in ", a.svg_dir.c_str(),
                 a.json_file.empty() ? "" : ", documents in ", a.json_file.c_str());
    return 0;
  } catch (const merge::MergeError& e) {
    return report(e.problems, e.total);
  } catch (const merge::TemplateError& e) {
    return report(e.problems, e.problems.size());
  }
}

app::CommandRegistration reg{
    {"merge", "a mail merge: one card or envelope per row of a CSV file", [](CLI::App& sub) {
       auto a = std::make_shared<MergeArgs>();
       sub.add_option("--template", a->template_file,
                      "the letter's text with {{column}} fields ({{column?}}: may be empty)")
           ->required();
       sub.add_option("--data", a->data_file, "the rows: a CSV file with a header row")->required();
       sub.add_option("--format", a->format,
                      "card-a6, card-a7, card-5x7, envelope-dl, envelope-c5, envelope-c6, "
                      "envelope-us10, a5, a4, letter (card-a6)");
       sub.add_option("--return-address", a->return_file,
                      "envelopes: the sender's address, top-left (a template too)");
       app::add_engine_options(sub, a->engine);
       sub.add_option("--profile", a->profile_file, "machine profile JSON (the bed it must fit)");
       sub.add_option("--svg", a->svg_dir, "write a preview of each letter into DIR (row-N.svg)");
       sub.add_option("--json", a->json_file, "write the documents for the queue to FILE");
       return [a] { return run_merge(*a); };
     }}};

}  // namespace
