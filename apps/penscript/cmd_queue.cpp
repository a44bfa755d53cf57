// penscript queue: the job queue a fleet of machines shares (src/fleet): add documents, list the
// jobs and machines, and a person's decisions (cancel, requeue, confirm, pause). `queue add
// --template --data` is a mail merge straight into the queue, checked whole first (docs/merge.md).
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "command.h"
#include "engine_options.h"
#include "fleet/batch_files.h"
#include "fleet/merge_jobs.h"
#include "fleet/queue.h"
#include "fleet/queue_view.h"
#include "output_files.h"

namespace {

struct QueueArgs {
  std::string url;
  std::vector<std::string> files;
  std::string documents;
  bool json = false;
  std::vector<int64_t> ids;
  int64_t id = 0;
  std::string machine;
  double timeout_s = 60;
  // queue add --template --data: a merge added as one batch
  std::string template_file, data_file, format = "card-a6", return_file, profile_file;
  app::EngineArgs engine;  // --seed is the merge's base seed, as in `penscript merge`
};

void add_url_option(CLI::App& sub, QueueArgs& a) {
  sub.add_option("--queue", a.url,
                 "sqlite:PATH or postgresql://USER@HOST/DB (default: $PENSCRIPT_QUEUE, else "
                 "sqlite:$XDG_DATA_HOME/penscript/queue.db)");
}

std::unique_ptr<fleet::Queue> open(const QueueArgs& a) {
  return fleet::open_queue(a.url.empty() ? fleet::default_queue_url() : a.url);
}

// The merge checked whole (every row, every letter on its format and the machine's bed); a bad
// row is reported with its line and column and nothing is added.
std::vector<fleet::NewJob> merged_jobs(const QueueArgs& a) {
  if (a.template_file.empty() != a.data_file.empty())
    throw std::invalid_argument("a merge needs both --template FILE and --data FILE.csv");
  fleet::MergeTexts texts;
  texts.template_text = app::read_file(a.template_file, "template");
  texts.template_name = a.template_file;
  texts.csv_text = app::read_file(a.data_file, "data");
  texts.csv_name = a.data_file;
  if (!a.return_file.empty()) {
    texts.return_address_text = app::read_file(a.return_file, "return address");
    texts.return_address_name = a.return_file;
  }
  merge::MergeOptions mo;
  mo.format = a.format;
  mo.options = app::engine_options(a.engine);
  const auto engine = synth::make_engine(app::engine_name(a.engine));
  const machine::Profile profile =
      a.profile_file.empty() ? machine::default_profile() : machine::load_profile(a.profile_file);
  return fleet::merge_jobs(texts, mo, *engine, profile);
}

int report_refused_merge(const merge::MergeError& e) {
  std::cerr << "penscript queue: " << e.total << " problem" << (e.total == 1 ? "" : "s")
            << " in the merge; nothing was added:\n";
  for (const std::string& p : e.problems) std::cerr << "  " << p << "\n";
  if (e.total > e.problems.size())
    std::cerr << "  and " << e.total - e.problems.size() << " more\n";
  return 1;
}

int run_add(const QueueArgs& a) {
  const bool merging = !a.template_file.empty() || !a.data_file.empty();
  if (a.files.empty() && a.documents.empty() && !merging)
    throw fleet::QueueError(
        "nothing to add: give text files, --documents FILE.json, or --template FILE --data "
        "FILE.csv");
  std::vector<fleet::NewJob> batch;  // every file read before anything is added
  if (merging) {
    try {
      batch = merged_jobs(a);
    } catch (const merge::MergeError& e) {
      return report_refused_merge(e);
    }
  }
  for (const std::string& f : a.files)
    for (fleet::NewJob& j : fleet::jobs_from_text_file(f)) batch.push_back(std::move(j));
  if (!a.documents.empty())
    for (fleet::NewJob& j : fleet::jobs_from_documents_file(a.documents))
      batch.push_back(std::move(j));
  for (int64_t id : open(a)->add_batch(batch)) std::cout << id << "\n";
  return 0;
}

int run_list(const QueueArgs& a) {
  auto q = open(a);
  const auto jobs = q->jobs();
  const auto machines = q->machines();
  const int64_t now = q->now_ms();
  if (a.json)
    std::cout << fleet::to_json(jobs, machines, now).dump(2) << "\n";
  else
    std::cout << fleet::format_table(jobs, machines, now);
  return 0;
}

// Each id on its own: one that is refused is reported and the rest still go ahead.
int for_each_id(const QueueArgs& a, const char* done, void (fleet::Queue::*op)(int64_t)) {
  auto q = open(a);
  int rc = 0;
  for (int64_t id : a.ids) {
    try {
      ((*q).*op)(id);
      std::cout << done << " job " << id << "\n";
    } catch (const fleet::QueueError& e) {
      std::cerr << "penscript queue: " << e.what() << "\n";
      rc = 1;
    }
  }
  return rc;
}

int run_reap(const QueueArgs& a) {
  const fleet::Reaped r = open(a)->reap(static_cast<int64_t>(a.timeout_s * 1000));
  for (const std::string& m : r.machines) std::cout << "machine " << m << " is offline\n";
  for (int64_t id : r.returned) std::cout << "job " << id << " is waiting again\n";
  for (int64_t id : r.need_attention) std::cout << "job " << id << " needs attention\n";
  return 0;
}

app::CommandRegistration registration{
    {"queue", "The job queue a fleet of machines shares: add, list, cancel, requeue, confirm",
     [](CLI::App& sub) {
       auto a = std::make_shared<QueueArgs>();
       sub.require_subcommand(1);
       CLI::App* add = sub.add_subcommand("add",
                                          "Add text files (one document each) or "
                                          "--documents as one batch; prints the job ids");
       add->add_option("FILE", a->files, "Plain text files")->check(CLI::ExistingFile);
       add->add_option("--documents", a->documents, "A JSON array of documents")
           ->check(CLI::ExistingFile);
       add->add_option("--template", a->template_file,
                       "A mail merge: the letter's text with {{column}} fields (docs/merge.md)")
           ->check(CLI::ExistingFile);
       add->add_option("--data", a->data_file, "The merge's rows: a CSV file with a header row")
           ->check(CLI::ExistingFile);
       add->add_option("--format", a->format,
                       "The merge's card, envelope or sheet: card-a6, card-a7, card-5x7, "
                       "envelope-dl, envelope-c5, envelope-c6, envelope-us10, a5, a4, letter")
           ->capture_default_str();
       add->add_option("--return-address", a->return_file,
                       "Envelopes: the sender's address, top-left (a template too)")
           ->check(CLI::ExistingFile);
       add->add_option("--profile", a->profile_file,
                       "Machine profile JSON: the bed the merge's letters must fit");
       app::add_engine_options(*add, a->engine);
       CLI::App* list = sub.add_subcommand("list",
                                           "Each job's state, machine and progress, and "
                                           "the machines");
       list->add_flag("--json", a->json, "As JSON");
       CLI::App* cancel = sub.add_subcommand("cancel", "Cancel jobs not yet finished");
       CLI::App* requeue =
           sub.add_subcommand("requeue",
                              "Write failed, cancelled or interrupted jobs again from "
                              "the start, on any machine");
       for (CLI::App* s : {cancel, requeue}) s->add_option("ID", a->ids, "Job ids")->required();
       CLI::App* confirm = sub.add_subcommand(
           "confirm",
           "A job that needs attention may go on, on its machine, from where it stopped");
       confirm->add_option("ID", a->id, "Job id")->required();
       CLI::App* pause = sub.add_subcommand("pause", "The machine takes no new job");
       CLI::App* unpause = sub.add_subcommand("unpause", "The machine takes jobs again");
       for (CLI::App* s : {pause, unpause})
         s->add_option("MACHINE", a->machine, "Machine name")->required();
       CLI::App* reap = sub.add_subcommand(
           "reap", "Show machines silent for --timeout offline; their unstarted jobs wait again");
       reap->add_option("--timeout", a->timeout_s, "Seconds without a heartbeat")
           ->capture_default_str()
           ->check(CLI::NonNegativeNumber);
       for (CLI::App* s : {add, list, cancel, requeue, confirm, pause, unpause, reap})
         add_url_option(*s, *a);
       return [a, add, list, cancel, requeue, confirm, pause, unpause]() -> int {
         if (add->parsed()) return run_add(*a);
         if (list->parsed()) return run_list(*a);
         if (cancel->parsed()) return for_each_id(*a, "cancelled", &fleet::Queue::cancel);
         if (requeue->parsed()) return for_each_id(*a, "requeued", &fleet::Queue::requeue);
         if (confirm->parsed()) {
           open(*a)->confirm(a->id);
           std::cout << "confirmed job " << a->id << ": its machine goes on with it\n";
           return 0;
         }
         if (pause->parsed() || unpause->parsed()) {
           auto q = open(*a);
           if (pause->parsed())
             q->pause(a->machine);
           else
             q->unpause(a->machine);
           std::cout << (pause->parsed() ? "paused " : "unpaused ") << a->machine << "\n";
           return 0;
         }
         return run_reap(*a);
       };
     }}};

}  // namespace
