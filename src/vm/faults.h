// Fault injection for the virtual machine: a flaky cable, resets, an unplugged port, a switch that
// closes by itself, a motor that slips. Spelled in one way, parsed in one place:
//   drop=0.01,corrupt=0.01,dup=0.005,reset-at=30,close-at=60,switch-at=x@12.5,skip=0.001,seed=7
//   reset-after-move=120,close-after-move=300
// Byte faults apply to every byte in both directions; times are seconds of simulated time; a key
// that takes a time or a move number may be repeated. A fault placed by move number strikes as the
// firmware finishes its N-th motion command (MOVE or HOME, counted from the machine's start),
// before it reports it: the same place in the job however late the host is, where a time moves
// with a host that falls behind the machine.
#pragma once
#include <stdint.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace vm {

struct FaultSpecError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

struct SwitchFault {
  int axis = 0;         // 0 = x, 1 = y, 2 = z
  double at_s = 0;      // when it closes by itself
  double for_s = 0.05;  // and for how long
};

struct FaultSpec {
  double drop = 0;                 // probability that a byte is lost
  double corrupt = 0;              // probability that a byte has one bit flipped
  double dup = 0;                  // probability that a byte arrives twice
  double skip = 0;                 // probability that a motor half-step slips a whole cycle
  std::vector<double> reset_at_s;  // the firmware resets (banner again, position lost)
  std::vector<double> close_at_s;  // the port goes away (cable pulled: link closed, power lost)
  std::vector<SwitchFault> switch_at;
  std::vector<uint64_t> reset_after_move;  // the firmware resets as it finishes motion N
  std::vector<uint64_t> close_after_move;  // the port goes away as it finishes motion N
  uint64_t seed = 1;                       // the same seed gives the same faults

  bool any() const;
};

// Parses the spelling above; "" is no faults. Throws FaultSpecError naming the bad part.
FaultSpec parse_faults(const std::string& text);
// The canonical spelling of `spec` (parse_faults(to_string(s)) == s).
std::string to_string(const FaultSpec& spec);

}  // namespace vm
