#include "fleet/sql_queue.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "fleet/schema.h"

namespace fleet {
namespace {

using sql::Row;
using sql::Rows;
using sql::Tx;
using sql::Value;

const char* const kJobColumns =
    "id, batch_id, title, document, seed, state, machine, moves_done, moves_total, resume_point,"
    " error, created_ms, updated_ms, claimed_ms, started_ms, finished_ms";

int64_t as_int(const std::optional<std::string>& s) {
  return s ? std::stoll(*s) : 0;
}

Job to_job(const Row& r) {
  Job j;
  j.id = as_int(r.at(0));
  j.batch = as_int(r.at(1));
  j.title = r.at(2).value_or("");
  j.document = r.at(3).value_or("");
  j.seed = as_int(r.at(4));
  j.state = job_state_from_string(r.at(5).value_or(""));
  j.machine = r.at(6).value_or("");
  j.moves_done = as_int(r.at(7));
  j.moves_total = as_int(r.at(8));
  j.resume_point = r.at(9).value_or("");
  j.error = r.at(10).value_or("");
  j.created_ms = as_int(r.at(11));
  j.updated_ms = as_int(r.at(12));
  j.claimed_ms = as_int(r.at(13));
  j.started_ms = as_int(r.at(14));
  j.finished_ms = as_int(r.at(15));
  return j;
}

Value text_or_null(const std::string& s) {
  if (s.empty()) return nullptr;
  return s;
}

void check_machine_name(const std::string& m) {
  if (m.empty()) throw QueueError("queue: a machine needs a name");
  if (m.size() > 100) throw QueueError("queue: machine name longer than 100 characters");
  for (unsigned char c : m)
    if (c < 0x20 || c == 0x7f) throw QueueError("queue: machine name with a control character");
}

void check_json(const std::string& what, const std::string& text) {
  try {
    const nlohmann::json parsed = nlohmann::json::parse(text);
    (void)parsed;
  } catch (const nlohmann::json::exception& e) {
    throw QueueError("queue: " + what + " is not valid JSON (" + e.what() + ")");
  }
}

class SqlQueue : public Queue {
 public:
  explicit SqlQueue(std::unique_ptr<sql::Db> db) : db_(std::move(db)) {
    migrate(*db_);
    now_ = db_->dialect().now_ms;
  }

  std::vector<int64_t> add_batch(const std::vector<NewJob>& jobs) override {
    if (jobs.empty()) throw QueueError("queue: a batch needs at least one document");
    for (size_t i = 0; i < jobs.size(); ++i)
      check_json("document " + std::to_string(i + 1) + " of " + std::to_string(jobs.size()) +
                     (jobs[i].title.empty() ? "" : " (" + jobs[i].title + ")"),
                 jobs[i].document);
    std::vector<int64_t> ids;
    write([&](Tx& tx) {
      ids.clear();
      const int64_t batch = as_int(
          tx.exec("INSERT INTO queue_batches (created_ms) VALUES (" + now_ + ") RETURNING id")
              .at(0)
              .at(0));
      for (const NewJob& j : jobs) {
        const Rows r = tx.exec(
            "INSERT INTO queue_jobs (batch_id, title, document, seed, state, created_ms,"
            " updated_ms) VALUES ($1, $2, $3, $4, 'waiting', " +
                now_ + ", " + now_ + ") RETURNING id",
            {batch, j.title, j.document, j.seed});
        ids.push_back(as_int(r.at(0).at(0)));
      }
    });
    return ids;
  }

  std::optional<Job> claim(const std::string& machine) override {
    check_machine_name(machine);
    std::optional<Job> got;
    write([&](Tx& tx) {
      got.reset();
      beat(tx, machine);
      if (as_int(
              tx.exec("SELECT paused FROM queue_machines WHERE name = $1", {machine}).at(0).at(0)))
        return;
      const Rows held = tx.exec(
          "SELECT id, state FROM queue_jobs WHERE machine = $1 AND state IN ('claimed',"
          " 'writing', 'needs_attention') ORDER BY id LIMIT 1",
          {machine});
      if (!held.empty()) {
        const int64_t id = as_int(held[0][0]);
        const std::string state = held[0][1].value_or("");
        if (state == "writing")
          throw QueueError("queue: machine " + machine + " is still writing job " +
                           std::to_string(id) + "; report it done, failed or interrupted first");
        if (state == "claimed") got = load(tx, id);
        return;  // needs_attention: its paper is in the machine, a person decides first
      }
      const Rows taken =
          tx.exec("UPDATE queue_jobs SET state = 'claimed', machine = $1, claimed_ms = " + now_ +
                      ", updated_ms = " + now_ +
                      " WHERE id = (SELECT id FROM queue_jobs WHERE state = 'waiting' AND"
                      " (machine IS NULL OR machine = $1)"
                      " ORDER BY CASE WHEN machine IS NULL THEN 1 ELSE 0 END, id LIMIT 1" +
                      db_->dialect().skip_locked + ") RETURNING id",
                  {machine});
      if (!taken.empty()) got = load(tx, as_int(taken[0][0]));
    });
    return got;
  }

  void start(int64_t id, const std::string& machine) override {
    change(id, "start", "state = 'writing', started_ms = " + now_,
           "machine = $2 AND state = 'claimed'", {id, machine}, machine);
  }

  bool progress(int64_t id, const std::string& machine, int64_t moves_done, int64_t moves_total,
                const std::string& resume_point) override {
    if (moves_done < 0 || moves_total < 0 || moves_done > moves_total)
      throw QueueError("queue: progress " + std::to_string(moves_done) + " of " +
                       std::to_string(moves_total) + " moves is not a progress");
    if (!resume_point.empty()) check_json("the resume point", resume_point);
    bool wanted = true;
    write([&](Tx& tx) {
      wanted = true;
      const Rows r = tx.exec(
          "UPDATE queue_jobs SET moves_done = $3, moves_total = $4,"
          " resume_point = COALESCE($5, resume_point), updated_ms = " +
              now_ + " WHERE id = $1 AND machine = $2 AND state = 'writing' RETURNING id",
          {id, machine, moves_done, moves_total, text_or_null(resume_point)});
      if (!r.empty()) return;
      const std::optional<Job> j = find(tx, id);
      if (j && j->state == JobState::cancelled && j->machine == machine) {
        wanted = false;
        return;
      }
      refuse(j, id, "report progress on", machine);
    });
    return wanted;
  }

  void finish(int64_t id, const std::string& machine) override {
    change(id, "finish",
           "state = 'done', moves_done = moves_total, error = NULL, finished_ms = " + now_,
           "machine = $2 AND state = 'writing'", {id, machine}, machine);
  }

  void fail(int64_t id, const std::string& machine, const std::string& error) override {
    change(id, "fail", "state = 'failed', error = $3, finished_ms = " + now_,
           "machine = $2 AND state IN ('claimed', 'writing')", {id, machine, error}, machine);
  }

  void needs_attention(int64_t id, const std::string& machine, const std::string& resume_point,
                       const std::string& error) override {
    if (!resume_point.empty()) check_json("the resume point", resume_point);
    change(id, "interrupt",
           "state = 'needs_attention', resume_point = COALESCE($3, resume_point), error = $4",
           "machine = $2 AND state IN ('claimed', 'writing')",
           {id, machine, text_or_null(resume_point), error}, machine);
  }

  void confirm(int64_t id) override {
    change(id, "confirm", "state = 'waiting', claimed_ms = NULL", "state = 'needs_attention'", {id},
           "", "; only a job that needs attention is confirmed");
  }

  void cancel(int64_t id) override {
    change(id, "cancel", "state = 'cancelled', finished_ms = " + now_,
           "state IN ('waiting', 'claimed', 'writing', 'needs_attention')", {id}, "");
  }

  void requeue(int64_t id) override {
    change(id, "requeue",
           "state = 'waiting', machine = NULL, moves_done = 0, resume_point = NULL, error = NULL,"
           " claimed_ms = NULL, started_ms = NULL, finished_ms = NULL",
           "state IN ('failed', 'cancelled', 'needs_attention')", {id}, "",
           "; a failed, cancelled or interrupted job is requeued");
  }

  void pause(const std::string& machine) override { set_paused(machine, 1); }
  void unpause(const std::string& machine) override { set_paused(machine, 0); }

  MachineState heartbeat(const std::string& machine) override {
    check_machine_name(machine);
    MachineState state = MachineState::idle;
    write([&](Tx& tx) {
      beat(tx, machine);
      state = list_machines(tx, machine).at(0).state;
    });
    return state;
  }

  Reaped reap(int64_t timeout_ms) override {
    if (timeout_ms < 0) throw QueueError("queue: a negative heartbeat timeout");
    Reaped out;
    write([&](Tx& tx) {
      out = Reaped{};
      // One UPDATE that tests the heartbeat again on the row it changes, so a machine that
      // claimed a moment ago (its heartbeat fresh, committed after this began) is not marked.
      const Rows silent = tx.exec(
          "UPDATE queue_machines SET offline = 1 WHERE offline = 0 AND last_heartbeat_ms <= " +
              now_ + " - CAST($1 AS BIGINT) RETURNING name",
          {timeout_ms});
      for (const Row& r : silent) out.machines.push_back(r.at(0).value_or(""));
      std::sort(out.machines.begin(), out.machines.end());
      for (const std::string& name : out.machines) {
        for (const Row& j :
             tx.exec("UPDATE queue_jobs SET state = 'waiting', machine = NULL,"
                     " claimed_ms = NULL, updated_ms = " +
                         now_ + " WHERE machine = $1 AND state = 'claimed' RETURNING id",
                     {name}))
          out.returned.push_back(as_int(j.at(0)));
        for (const Row& j :
             tx.exec("UPDATE queue_jobs SET state = 'needs_attention', error = $2, updated_ms = " +
                         now_ + " WHERE machine = $1 AND state = 'writing' RETURNING id",
                     {name, "machine " + name + " stopped sending heartbeats while writing"}))
          out.need_attention.push_back(as_int(j.at(0)));
      }
    });
    return out;
  }

  Job job(int64_t id) override {
    std::optional<Job> j;
    read([&](Tx& tx) { j = find(tx, id); });
    if (!j) throw QueueError("queue: no job " + std::to_string(id));
    return *j;
  }

  std::vector<Job> jobs() override {
    std::vector<Job> out;
    read([&](Tx& tx) {
      out.clear();
      for (const Row& r :
           tx.exec(std::string("SELECT ") + kJobColumns + " FROM queue_jobs ORDER BY id"))
        out.push_back(to_job(r));
    });
    return out;
  }

  std::vector<Machine> machines() override {
    std::vector<Machine> out;
    read([&](Tx& tx) { out = list_machines(tx, ""); });
    return out;
  }

  int64_t now_ms() override {
    int64_t t = 0;
    read([&](Tx& tx) { t = as_int(tx.exec("SELECT " + now_).at(0).at(0)); });
    return t;
  }

 private:
  void write(const std::function<void(Tx&)>& fn) { db_->transact(true, fn); }
  void read(const std::function<void(Tx&)>& fn) { db_->transact(false, fn); }

  void beat(Tx& tx, const std::string& machine) {
    tx.exec("INSERT INTO queue_machines (name, last_heartbeat_ms) VALUES ($1, " + now_ +
                ") ON CONFLICT (name) DO UPDATE SET"
                " last_heartbeat_ms = excluded.last_heartbeat_ms, offline = 0",
            {machine});
  }

  std::optional<Job> find(Tx& tx, int64_t id) {
    const Rows r =
        tx.exec(std::string("SELECT ") + kJobColumns + " FROM queue_jobs WHERE id = $1", {id});
    if (r.empty()) return std::nullopt;
    return to_job(r[0]);
  }
  Job load(Tx& tx, int64_t id) { return find(tx, id).value(); }

  // Sets `set` on job $1 where `where` holds; otherwise explains why not. `params` start with the
  // id.
  void change(int64_t id, const std::string& verb, const std::string& set, const std::string& where,
              const std::vector<Value>& params, const std::string& machine,
              const std::string& rule = "") {
    if (!machine.empty()) check_machine_name(machine);
    write([&](Tx& tx) {
      const Rows r = tx.exec("UPDATE queue_jobs SET " + set + ", updated_ms = " + now_ +
                                 " WHERE id = $1 AND " + where + " RETURNING id",
                             params);
      if (r.empty()) refuse(find(tx, id), id, verb, machine, rule);
    });
  }

  [[noreturn]] static void refuse(const std::optional<Job>& j, int64_t id, const std::string& verb,
                                  const std::string& machine, const std::string& rule = "") {
    if (!j) throw QueueError("queue: no job " + std::to_string(id));
    std::string why = "queue: cannot " + verb + " job " + std::to_string(id);
    if (!machine.empty()) why += " from machine " + machine;
    why += ": it is " + to_string(j->state);
    if (!j->machine.empty()) why += " (machine " + j->machine + ")";
    throw QueueError(why + rule);
  }

  void set_paused(const std::string& machine, int paused) {
    check_machine_name(machine);
    write([&](Tx& tx) {
      const Rows r = tx.exec("UPDATE queue_machines SET paused = $2 WHERE name = $1 RETURNING name",
                             {machine, int64_t{paused}});
      if (!r.empty()) return;
      std::string known;
      for (const Row& m : tx.exec("SELECT name FROM queue_machines ORDER BY name"))
        known += (known.empty() ? "" : ", ") + m.at(0).value_or("");
      throw QueueError(
          "queue: no machine " + machine +
          (known.empty() ? " (no machine has connected yet)" : " (machines: " + known + ")"));
    });
  }

  // All machines, or only `only`.
  std::vector<Machine> list_machines(Tx& tx, const std::string& only) {
    std::vector<Machine> out;
    const Rows rows = tx.exec(
        "SELECT m.name, m.paused, m.offline, m.last_heartbeat_ms,"
        " (SELECT j.id FROM queue_jobs j WHERE j.machine = m.name AND j.state IN ('claimed',"
        "  'writing', 'needs_attention', 'waiting') ORDER BY j.id LIMIT 1),"
        " (SELECT COUNT(*) FROM queue_jobs j WHERE j.machine = m.name AND j.state = 'writing')"
        " FROM queue_machines m WHERE $1 = '' OR m.name = $1 ORDER BY m.name",
        {only});
    for (const Row& r : rows) {
      Machine m;
      m.name = r.at(0).value_or("");
      m.last_heartbeat_ms = as_int(r.at(3));
      if (r.at(4)) m.current_job = as_int(r.at(4));
      if (as_int(r.at(2)))
        m.state = MachineState::offline;
      else if (as_int(r.at(1)))
        m.state = MachineState::paused;
      else if (as_int(r.at(5)))
        m.state = MachineState::writing;
      else
        m.state = MachineState::idle;
      out.push_back(m);
    }
    return out;
  }

  std::unique_ptr<sql::Db> db_;
  std::string now_;
};

}  // namespace

std::unique_ptr<Queue> make_sql_queue(std::unique_ptr<sql::Db> db) {
  return std::make_unique<SqlQueue>(std::move(db));
}

}  // namespace fleet
