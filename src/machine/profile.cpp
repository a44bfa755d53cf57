#include "profile.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "paths/data_dir.h"

namespace machine {

using nlohmann::json;

int32_t AxisProfile::max_steps() const {
  return static_cast<int32_t>(std::floor(travel_mm * steps_per_mm()));
}

double ZCompensation::offset_at(double x_mm, double y_mm) const {
  const double dx = std::fabs(x_mm - screw_x_mm), dy = std::fabs(y_mm - screw_y_mm);
  return kx * std::max(0.0, dx - dx0_mm) + ky * std::max(0.0, dy - dy0_mm);
}

fw::Config Profile::firmware_config() const {
  fw::Config c;
  for (int a = 0; a < 3; ++a) {
    const AxisProfile& p = axes[a];
    c.axis[a].max_position = p.max_steps();
    c.axis[a].max_rate = static_cast<uint32_t>(std::lround(p.max_rate));
    c.axis[a].accel = static_cast<uint32_t>(std::lround(p.accel));
    c.axis[a].home_rate = static_cast<uint32_t>(std::lround(p.home_rate));
    c.axis[a].home_backoff = p.home_backoff_steps;
    c.axis[a].backlash =
        firmware.compensate_backlash ? static_cast<int32_t>(std::lround(p.backlash_steps())) : 0;
    c.axis[a].jerk = static_cast<uint32_t>(std::lround(p.jerk));
  }
  c.planner = firmware.planner;
  c.junction = firmware.junction;
  c.junction_deviation =
      static_cast<float>(firmware.junction_deviation_mm * axes[0].steps_per_mm());
  c.rest_at_paper = firmware.rest_at_paper;
  c.coil_idle_off_ms = static_cast<uint32_t>(firmware.coil_idle_off_ms);
  return c;
}

namespace {

// Reads an optional number, checking its type and range so a typo cannot slip through silently.
double number(const json& obj, const char* key, double fallback, double lo, double hi,
              const std::string& where) {
  if (!obj.contains(key)) return fallback;
  const json& v = obj.at(key);
  if (!v.is_number()) throw ProfileError(where + "." + key + " must be a number");
  double d = v.get<double>();
  if (!std::isfinite(d) || d < lo || d > hi) {
    std::ostringstream msg;
    msg << where << "." << key << " = " << d << " is outside " << lo << ".." << hi;
    throw ProfileError(msg.str());
  }
  return d;
}

const json& object(const json& obj, const char* key, const std::string& where) {
  static const json empty = json::object();
  if (!obj.contains(key)) return empty;
  if (!obj.at(key).is_object()) throw ProfileError(where + "." + key + " must be an object");
  return obj.at(key);
}

const char* junction_rule_name(fw::JunctionRule r) {
  switch (r) {
    case fw::JunctionRule::kDeviation:
      return "deviation";
    case fw::JunctionRule::kJerk:
      return "jerk";
    default:
      return "both";
  }
}

}  // namespace

Profile parse_profile(const std::string& json_text) {
  json doc = json::parse(json_text, nullptr, false);
  if (doc.is_discarded() || !doc.is_object()) throw ProfileError("profile: not a JSON object");
  Profile p;
  if (doc.contains("name")) {
    if (!doc["name"].is_string()) throw ProfileError("profile.name must be a string");
    p.name = doc["name"];
  }
  if (doc.contains("description") && doc["description"].is_string())
    p.description = doc["description"];
  const json& axes = object(doc, "axes", "profile");
  const char* names[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    const std::string where = std::string("profile.axes.") + names[a];
    const json& ax = object(axes, names[a], "profile.axes");
    AxisProfile& ap = p.axes[a];
    ap.steps_per_rev = number(ax, "steps_per_rev", ap.steps_per_rev, 1, 1e6, where);
    ap.lead_mm = number(ax, "lead_mm", ap.lead_mm, 0.01, 1000, where);
    ap.travel_mm = number(ax, "travel_mm", ap.travel_mm, 0.1, 5000, where);
    ap.max_rate = number(ax, "max_rate", ap.max_rate, 1, 100000, where);
    ap.accel = number(ax, "accel", ap.accel, 1, 1e7, where);
    ap.home_rate = number(ax, "home_rate", ap.home_rate, 1, 100000, where);
    ap.home_backoff_steps =
        static_cast<int>(number(ax, "home_backoff_steps", ap.home_backoff_steps, 0, 1e6, where));
    ap.backlash_mm = number(ax, "backlash_mm", ap.backlash_mm, 0, 10, where);
    ap.jerk = number(ax, "jerk", ap.jerk, 0, 100000, where);
    if (ap.max_steps() > 2000000000 / 2) throw ProfileError(where + ": travel in steps too large");
  }
  const json& pen = object(doc, "pen", "profile");
  p.pen.contact_z_mm = number(pen, "contact_z_mm", p.pen.contact_z_mm, 0, 1000, "profile.pen");
  p.pen.down_z_mm = number(pen, "down_z_mm", p.pen.down_z_mm, 0, 1000, "profile.pen");
  p.pen.up_z_mm = number(pen, "up_z_mm", p.pen.up_z_mm, 0, 1000, "profile.pen");
  if (p.pen.up_z_mm >= p.pen.contact_z_mm) {
    throw ProfileError("profile.pen.up_z_mm must be above (less than) contact_z_mm");
  }
  p.pen.lift_clearance_mm =
      number(pen, "lift_clearance_mm", p.pen.lift_clearance_mm, 0, 1000, "profile.pen");
  if (p.pen.down_z_mm > p.axes[2].travel_mm) {
    throw ProfileError("profile.pen.down_z_mm is beyond the Z travel");
  }
  const json& zc = object(doc, "z_compensation", "profile");
  const std::string zw = "profile.z_compensation";
  ZCompensation& z = p.z_compensation;
  z.screw_x_mm = number(zc, "screw_x_mm", z.screw_x_mm, -5000, 5000, zw);
  z.screw_y_mm = number(zc, "screw_y_mm", z.screw_y_mm, -5000, 5000, zw);
  z.kx = number(zc, "kx", z.kx, -1, 1, zw);
  z.dx0_mm = number(zc, "dx0_mm", z.dx0_mm, 0, 5000, zw);
  z.ky = number(zc, "ky", z.ky, -1, 1, zw);
  z.dy0_mm = number(zc, "dy0_mm", z.dy0_mm, 0, 5000, zw);
  if (doc.contains("page_offset_mm")) {
    const json& off = doc["page_offset_mm"];
    if (!off.is_array() || off.size() != 2 || !off[0].is_number() || !off[1].is_number()) {
      throw ProfileError("profile.page_offset_mm must be [x, y]");
    }
    p.page_offset_x_mm = off[0];
    p.page_offset_y_mm = off[1];
  }
  const json& fwj = object(doc, "firmware", "profile");
  p.firmware.queue =
      static_cast<int>(number(fwj, "queue", p.firmware.queue, 2, 1024, "profile.firmware"));
  if (fwj.contains("planner")) {
    const json& pl = fwj["planner"];
    if (pl == "lookahead") {
      p.firmware.planner = fw::PlannerMode::kLookAhead;
    } else if (pl == "stop-and-go") {
      p.firmware.planner = fw::PlannerMode::kStopAndGo;
    } else {
      throw ProfileError("profile.firmware.planner must be \"lookahead\" or \"stop-and-go\"");
    }
  }
  if (fwj.contains("junction")) {
    const json& rule = fwj["junction"];
    if (rule == "deviation") {
      p.firmware.junction = fw::JunctionRule::kDeviation;
    } else if (rule == "jerk") {
      p.firmware.junction = fw::JunctionRule::kJerk;
    } else if (rule == "both") {
      p.firmware.junction = fw::JunctionRule::kBoth;
    } else {
      throw ProfileError("profile.firmware.junction must be \"deviation\", \"jerk\" or \"both\"");
    }
  }
  p.firmware.junction_deviation_mm = number(
      fwj, "junction_deviation_mm", p.firmware.junction_deviation_mm, 0, 10, "profile.firmware");
  if (fwj.contains("rest_at_paper")) {
    if (!fwj["rest_at_paper"].is_boolean()) {
      throw ProfileError("profile.firmware.rest_at_paper must be true or false");
    }
    p.firmware.rest_at_paper = fwj["rest_at_paper"].get<bool>();
  }
  if (fwj.contains("compensate_backlash")) {
    if (!fwj["compensate_backlash"].is_boolean()) {
      throw ProfileError("profile.firmware.compensate_backlash must be true or false");
    }
    p.firmware.compensate_backlash = fwj["compensate_backlash"].get<bool>();
  }
  p.firmware.coil_idle_off_ms = static_cast<int>(
      number(fwj, "coil_idle_off_ms", p.firmware.coil_idle_off_ms, 0, 3600000, "profile.firmware"));
  return p;
}

Profile load_profile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ProfileError("cannot read profile " + path);
  std::ostringstream buf;
  buf << in.rdbuf();
  try {
    return parse_profile(buf.str());
  } catch (const ProfileError& e) {
    throw ProfileError(path + ": " + e.what());
  }
}

std::string profile_to_json(const Profile& p) {
  json axes;
  const char* names[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    const AxisProfile& ap = p.axes[a];
    axes[names[a]] = {{"steps_per_rev", ap.steps_per_rev},
                      {"lead_mm", ap.lead_mm},
                      {"travel_mm", ap.travel_mm},
                      {"max_rate", ap.max_rate},
                      {"accel", ap.accel},
                      {"home_rate", ap.home_rate},
                      {"home_backoff_steps", ap.home_backoff_steps},
                      {"backlash_mm", ap.backlash_mm},
                      {"jerk", ap.jerk}};
  }
  const ZCompensation& z = p.z_compensation;
  json doc = {{"name", p.name},
              {"description", p.description},
              {"axes", axes},
              {"pen",
               {{"contact_z_mm", p.pen.contact_z_mm},
                {"down_z_mm", p.pen.down_z_mm},
                {"up_z_mm", p.pen.up_z_mm},
                {"lift_clearance_mm", p.pen.lift_clearance_mm}}},
              {"z_compensation",
               {{"screw_x_mm", z.screw_x_mm},
                {"screw_y_mm", z.screw_y_mm},
                {"kx", z.kx},
                {"dx0_mm", z.dx0_mm},
                {"ky", z.ky},
                {"dy0_mm", z.dy0_mm}}},
              {"page_offset_mm", {p.page_offset_x_mm, p.page_offset_y_mm}},
              {"firmware",
               {{"queue", p.firmware.queue},
                {"planner",
                 p.firmware.planner == fw::PlannerMode::kLookAhead ? "lookahead" : "stop-and-go"},
                {"junction", junction_rule_name(p.firmware.junction)},
                {"junction_deviation_mm", p.firmware.junction_deviation_mm},
                {"rest_at_paper", p.firmware.rest_at_paper},
                {"compensate_backlash", p.firmware.compensate_backlash},
                {"coil_idle_off_ms", p.firmware.coil_idle_off_ms}}}};
  return doc.dump(2);
}

Profile default_profile() {
  return load_profile(paths::data_dir() + "/profiles/default.json");
}

}  // namespace machine
