// The states' names, as stored in the database and shown by `penscript queue list`.
#include "fleet/queue.h"

namespace fleet {

std::string to_string(JobState s) {
  switch (s) {
    case JobState::waiting:
      return "waiting";
    case JobState::claimed:
      return "claimed";
    case JobState::writing:
      return "writing";
    case JobState::done:
      return "done";
    case JobState::failed:
      return "failed";
    case JobState::needs_attention:
      return "needs_attention";
    case JobState::cancelled:
      return "cancelled";
  }
  return "unknown";
}

std::string to_string(MachineState s) {
  switch (s) {
    case MachineState::idle:
      return "idle";
    case MachineState::writing:
      return "writing";
    case MachineState::paused:
      return "paused";
    case MachineState::offline:
      return "offline";
  }
  return "unknown";
}

JobState job_state_from_string(const std::string& s) {
  for (JobState st : {JobState::waiting, JobState::claimed, JobState::writing, JobState::done,
                      JobState::failed, JobState::needs_attention, JobState::cancelled})
    if (to_string(st) == s) return st;
  throw QueueError("queue: unknown job state '" + s + "' in the database");
}

}  // namespace fleet
