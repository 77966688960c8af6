#include "solvers/conic/settings.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace isac::conic {

namespace {

void require(bool ok, const char* field, double value, const char* rule) {
  if (ok) return;
  std::ostringstream message;
  message << "settings." << field << " = " << value << " is invalid: must be " << rule;
  throw std::invalid_argument(message.str());
}

}  // namespace

void Settings::validate() const {
  require(std::isfinite(eps_abs) && eps_abs >= 0.0, "eps_abs", eps_abs, ">= 0");
  require(std::isfinite(eps_rel) && eps_rel >= 0.0, "eps_rel", eps_rel, ">= 0");
  require(eps_abs > 0.0 || eps_rel > 0.0, "eps_abs", eps_abs, "> 0 when eps_rel is 0");
  require(std::isfinite(eps_infeas) && eps_infeas > 0.0, "eps_infeas", eps_infeas, "> 0");
  require(max_iters >= 1, "max_iters", max_iters, ">= 1");
  require(std::isfinite(time_limit_s) && time_limit_s >= 0.0, "time_limit_s", time_limit_s, ">= 0");
  require(alpha > 0.0 && alpha < 2.0, "alpha", alpha, "in (0, 2)");
  require(std::isfinite(rho_x) && rho_x > 0.0, "rho_x", rho_x, "> 0");
  require(std::isfinite(scale) && scale > 0.0, "scale", scale, "> 0");
  require(normalize_passes >= 0, "normalize_passes", normalize_passes, ">= 0");
  require(acceleration_memory >= 0 && acceleration_memory <= 100, "acceleration_memory",
          acceleration_memory, "in [0, 100]");
  require(acceleration_type == 1 || acceleration_type == 2, "acceleration_type", acceleration_type,
          "1 or 2");
  require(std::isfinite(acceleration_regularization) && acceleration_regularization >= 0.0,
          "acceleration_regularization", acceleration_regularization, ">= 0");
  require(std::isfinite(acceleration_safeguard) && acceleration_safeguard > 0.0,
          "acceleration_safeguard", acceleration_safeguard, "> 0");
  require(check_interval >= 1, "check_interval", check_interval, ">= 1");
  require(refine_steps >= 0, "refine_steps", refine_steps, ">= 0");
  require(refine_max_block_rows >= 1, "refine_max_block_rows", refine_max_block_rows, ">= 1");
  require(std::isfinite(refine_trigger) && refine_trigger >= 1.0, "refine_trigger", refine_trigger,
          ">= 1");
  require(refine_gain > 0.0 && refine_gain < 1.0, "refine_gain", refine_gain, "in (0, 1)");
}

}  // namespace isac::conic
