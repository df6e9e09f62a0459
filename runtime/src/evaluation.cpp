// The evaluation choice (adhroll/evaluation.hpp): its rules and messages, once.
#include "adhroll/evaluation.hpp"

#include <cmath>
#include <string>

#include "adhroll/detail/check.hpp"
#include "adhroll/detail/cylinder_engine.hpp"

namespace adhroll {

void validate(const Evaluation& e) {
  using detail::fail;
  using detail::format_double;
  const std::string sigma = "sigma/R = " + format_double(e.sigma_over_R);
  if (!(std::isfinite(e.sigma_over_R) && e.sigma_over_R >= 0.0))
    fail(ErrorKind::bad_argument, sigma + " is invalid: it must be finite and >= 0 (0: single-level heights)");
  if (e.heights == Heights::gaussian && e.sigma_over_R == 0.0)
    fail(ErrorKind::bad_argument, "Gaussian heights need their r.m.s. sigma/R > 0 (got " + sigma + ")");
  if (e.n1 == GaussianN1::paper && e.sigma_over_R == 0.0)
    fail(ErrorKind::bad_argument,
         "the paper's N1 = N Phi(c/sigma) needs Gaussian heights of r.m.s. sigma/R > 0 (got " + sigma + ")");
  detail::validate_phase(e.phase);
  if (e.phase_average && e.phase != 0.0)
    fail(ErrorKind::bad_argument,
         "the phase average covers every lattice phase: it cannot be combined with lattice phase = " +
             format_double(e.phase) + " (pass one of them)");
}

const char* to_string(Heights h) noexcept { return h == Heights::gaussian ? "gaussian" : "single"; }

}  // namespace adhroll
