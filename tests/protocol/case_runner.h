// The step interpreter of the shared protocol cases (cases.json; the steps are in README.md), for
// every C++ machine that speaks the protocol: the firmware core on its fake HAL and the virtual
// machine each implement MachineUnderTest, so both read the cases the same way. (The RP2040
// emulator's runner is JavaScript: tests/rp2040/protocol.test.mjs.)
#pragma once
#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

namespace protocol_cases {

// One machine, powered on with the case's start positions, as the steps see it. Times are machine
// time in milliseconds; a simulated clock runs them as fast as it likes.
class MachineUnderTest {
 public:
  virtual ~MachineUnderTest() = default;
  virtual void send_raw(const std::string& bytes) = 0;
  // The next complete line (without its LF), waiting up to timeout_ms; "" if none came.
  virtual std::string next_line(uint64_t timeout_ms) = 0;
  virtual void run_for_ms(uint64_t ms) = 0;
  // Whatever has come and not been read (a line or part of one); "" if nothing.
  virtual std::string unread() = 0;
  virtual void force_switch(int axis, int state) = 0;  // -1 back to the counter, 0 open, 1 closed
  virtual bool coils_on(int axis) = 0;                 // any of the four outputs on
  virtual void place(int axis, int64_t physical) = 0;  // the carriage moved by hand
  virtual int64_t physical(int axis) = 0;              // the README's physical counter p
  // After the steps: what went wrong in the mechanism (illegal coil patterns), "" if nothing.
  virtual std::string fault() = 0;
};

// The file's contents (tests/protocol/cases.json); throws std::runtime_error if it cannot be read.
nlohmann::json load_cases(const std::string& path);

// "x", "y", "z" -> 0, 1, 2; throws std::runtime_error for anything else.
int axis_index(const std::string& name);

// A JSON string whose code points are 0..255, one byte each (so "\u00ff" is the byte 0xFF).
std::string bytes_of(const std::string& utf8);

// The physical counters at power-on: the case's `start`, else the file's `defaults.start`, else 30.
std::array<int64_t, 3> start_of(const nlohmann::json& test_case, const nlohmann::json& defaults);

// Runs the case's steps on a machine powered on at start_of(...); "" if it passed, else which
// step failed and how.
std::string run_steps(const nlohmann::json& test_case, MachineUnderTest& machine);

}  // namespace protocol_cases
