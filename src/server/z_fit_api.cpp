// The Calibrate page's API: touch points in, a fit of the paper's Z compensation out (z_fit.h),
// and the fit saved into the machine profile.
#include <algorithm>
#include <cmath>

#include "api_error.h"
#include "http_json.h"
#include "session_impl.h"
#include "z_fit.h"

namespace server {

using nlohmann::json;

json Session::fit_z(const json& request) {
  if (!request.contains("points") || !request["points"].is_array()) {
    throw ApiError(400, "send {\"points\": [{\"x\":..,\"y\":..,\"z\":..}, ...]}");
  }
  if (request["points"].size() > 1000) throw ApiError(413, "at most 1000 touch points");
  std::vector<TouchPoint> points;
  for (const json& p : request["points"]) {
    if (!p.is_object()) throw ApiError(400, "each point is {\"x\":..,\"y\":..,\"z\":..}");
    points.push_back({number(p, "x", NAN, -1e4, 1e4), number(p, "y", NAN, -1e4, 1e4),
                      number(p, "z", NAN, -1e4, 1e4)});
    if (std::isnan(points.back().x_mm) || std::isnan(points.back().y_mm) ||
        std::isnan(points.back().z_mm))
      throw ApiError(400, "each point needs x, y and z");
  }
  const machine::Profile p = impl_->profile_copy();
  ZFit fit;
  try {
    fit = fit_z_compensation(points, p.z_compensation, p.axes[0].travel_mm, p.axes[1].travel_mm);
  } catch (const std::invalid_argument& e) {
    throw ApiError(400, e.what());
  }
  const machine::ZCompensation& c = fit.compensation;
  return {{"contact_z_mm", fit.contact_z_mm},
          {"compensation",
           {{"screw_x_mm", c.screw_x_mm},
            {"screw_y_mm", c.screw_y_mm},
            {"kx", c.kx},
            {"dx0_mm", c.dx0_mm},
            {"ky", c.ky},
            {"dy0_mm", c.dy0_mm}}},
          {"rms_residual_mm", fit.rms_residual_mm},
          {"max_residual_mm", fit.max_residual_mm}};
}

json Session::save_z(const json& request) {
  Impl& d = *impl_;
  if (!request.contains("compensation") || !request["compensation"].is_object()) {
    throw ApiError(400, "send the fit: {\"contact_z_mm\":.., \"compensation\": {...}}");
  }
  const json& c = request["compensation"];
  std::lock_guard<std::mutex> lock(d.mu);
  if (d.busy) throw ApiError(409, "the machine is busy with a job");
  machine::Profile p = d.profile;
  const double z_max = p.axes[2].travel_mm;
  const double contact = number(request, "contact_z_mm", p.pen.contact_z_mm, 0, z_max);
  // Keep how far below the contact the pen presses and how far above it travels.
  const double shift = contact - p.pen.contact_z_mm;
  p.pen.contact_z_mm = contact;
  p.pen.down_z_mm = std::min(z_max, p.pen.down_z_mm + shift);
  p.pen.up_z_mm = std::max(0.0, p.pen.up_z_mm + shift);
  machine::ZCompensation& z = p.z_compensation;
  z.kx = number(c, "kx", z.kx, -1, 1);
  z.dx0_mm = number(c, "dx0_mm", z.dx0_mm, 0, 1e4);
  z.ky = number(c, "ky", z.ky, -1, 1);
  z.dy0_mm = number(c, "dy0_mm", z.dy0_mm, 0, 1e4);
  const std::string text = machine::profile_to_json(p);
  machine::parse_profile(text);  // what is saved must load again
  d.profile = p;
  d.store.set_setting("profile", text);
  return {{"saved", true}, {"profile", json::parse(text)}};
}

}  // namespace server
