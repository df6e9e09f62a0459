// Per-contact hysteresis (adhroll/contact.hpp), for the table and the exact model.
#include "adhroll/contact.hpp"

#include <cmath>
#include <type_traits>

#include "adhroll/asperity.hpp"
#include "adhroll/detail/check.hpp"
#include "adhroll/model.hpp"

namespace adhroll {
namespace {

void check_history(const ContactHistory& h) {
  if (!(h.attached == 0.0 || h.attached == 1.0))
    detail::fail(ErrorKind::bad_argument, "contact history: attached = " + detail::format_double(h.attached) +
                                              " is invalid: it must be 0 or 1 (all zero means never touched)");
  if (!(std::isfinite(h.detachments) && h.detachments >= 0.0))
    detail::fail(ErrorKind::bad_argument, "contact history: detachments = " + detail::format_double(h.detachments) +
                                              " is invalid: it must be finite and >= 0");
}

template <class Model>
AsperityState step_impl(const Model& m, ContactHistory& h, double c) {
  check_history(h);
  // The approach branch validates c (finite, <= max_c_over_rho) before anything changes.
  const AsperityState s = m.approach(c);
  if (c >= m.c_r()) {  // jump-in (or still attached): the one stable branch
    h.attached = 1.0;
    return s;
  }
  if (attached(h)) {
    if (c >= m.c_l()) return m.withdrawal(c);  // the hysteresis band [c^l, c^r): still attached
    h.attached = 0.0;                          // jump-out below c^l: one loop completed
    h.detachments += 1.0;
  }
  if constexpr (std::is_same_v<Model, LJAsperity>) {
    return s;  // outside the loop the Lennard-Jones law still attracts: its far-field path (the approach's)
  } else {
    AsperityState none;
    none.c_over_rho = c;
    return none;
  }
}

}  // namespace

const char* to_string(Branch d) noexcept { return d == Branch::approach ? "approach" : "withdrawal"; }

AsperityState step(const TableAsperity& model, ContactHistory& h, double c) { return step_impl(model, h, c); }
AsperityState step(const ExactAsperity& model, ContactHistory& h, double c) { return step_impl(model, h, c); }
AsperityState step(const CustomAsperity& model, ContactHistory& h, double c) { return step_impl(model, h, c); }
AsperityState step(const LJAsperity& model, ContactHistory& h, double c) { return step_impl(model, h, c); }

}  // namespace adhroll
