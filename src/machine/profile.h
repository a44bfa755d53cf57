// The machine profile: the machine's geometry and limits in millimetres (profiles/*.json,
// documented in docs/machine-profile.md), and the firmware's view of it in steps.
#pragma once
#include <array>
#include <stdexcept>
#include <string>

#include "firmware/core/host_contract.h"

namespace machine {

struct ProfileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct AxisProfile {
  double steps_per_rev = 4075.7728;  // half-steps per output revolution (28BYJ-48: 63.68:1 gears)
  double lead_mm = 12.0;             // travel per revolution of the lead screw
  double travel_mm = 100.0;          // usable travel from the origin
  double max_rate = 1150;            // half-steps per second
  double accel = 3400;               // half-steps per second squared
  double home_rate = 600;            // half-steps per second while homing
  int home_backoff_steps = 200;
  double backlash_mm = 0.0;
  // The largest instantaneous change of the axis's rate at a junction (half-steps per second)
  // under the jerk junction rule; half the 28BYJ-48's pull-in rate of about 600 Hz.
  double jerk = 300;

  double steps_per_mm() const { return steps_per_rev / lead_mm; }
  double backlash_steps() const { return backlash_mm * steps_per_mm(); }
  int32_t max_steps() const;  // travel in whole steps
};

struct PenProfile {
  double contact_z_mm = 10.0;  // Z (downward from home) where the tip touches the paper
  double down_z_mm = 10.4;     // Z while writing
  double up_z_mm = 8.0;        // Z while travelling
  // A lift takes the pen straight up only this far above the paper (and a drop starts this far
  // above it); the travel between climbs to up_z_mm and back on the way, at a slope that never
  // makes Z the longest axis, so it costs no travel time (transform.h). 0: lifts go to up_z_mm.
  double lift_clearance_mm = 0.5;
};

// The paper's flex correction: extra Z (mm, downward) as a ReLU of the distance from the Z screws.
struct ZCompensation {
  double screw_x_mm = 0, screw_y_mm = 0;
  double kx = 0, dx0_mm = 0;
  double ky = 0, dy0_mm = 0;
  double offset_at(double x_mm, double y_mm) const;
};

struct FirmwareProfile {
  int queue = 32;
  fw::PlannerMode planner = fw::PlannerMode::kLookAhead;
  fw::JunctionRule junction = fw::JunctionRule::kJerk;
  double junction_deviation_mm = 0.01;
  bool rest_at_paper = false;  // fw::Config::rest_at_paper
  // The firmware takes up each axis's backlash_mm on reversals (fw::AxisConfig::backlash).
  bool compensate_backlash = false;
  int coil_idle_off_ms = 2000;
};

struct Profile {
  std::string name = "penscript-56";
  std::string description;
  std::array<AxisProfile, 3> axes;  // x, y, z
  PenProfile pen;
  ZCompensation z_compensation;
  double page_offset_x_mm = 0, page_offset_y_mm = 0;
  FirmwareProfile firmware;

  // The firmware's settings in steps, as the host sets them at every connect
  // (link/machine_settings.h). Backlash compensation only with firmware.compensate_backlash.
  fw::Config firmware_config() const;
};

Profile parse_profile(const std::string& json_text);  // throws ProfileError naming the bad key
Profile load_profile(const std::string& path);        // throws ProfileError
std::string profile_to_json(const Profile& profile);
// The shipped default: profiles/default.json, found through paths::data_dir().
Profile default_profile();

}  // namespace machine
