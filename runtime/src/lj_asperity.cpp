// The Lennard-Jones law as the rough bodies take it (adhroll/lj_asperity.hpp), and the law's names
// (adhroll/law.hpp).
#include "adhroll/lj_asperity.hpp"

#include <cmath>
#include <string>

#include "adhroll/detail/check.hpp"
#include "adhroll/law.hpp"

namespace adhroll {

const char* to_string(AdhesionLaw law) noexcept { return law == AdhesionLaw::lennard_jones ? "lj" : "md"; }

AdhesionLaw parse_adhesion_law(const std::string& name) {
  if (name == "md") return AdhesionLaw::maugis_dugdale;
  if (name == "lj") return AdhesionLaw::lennard_jones;
  detail::fail(ErrorKind::bad_argument,
               "law = '" + name + "' is invalid: it must be md (Maugis-Dugdale) or lj (Lennard-Jones)");
}

LJAsperity::LJAsperity(LJTableAsperity m, ModelSource source)
    : m_(std::move(m)), source_(source), material_(std::get<LJTableAsperity>(m_).material()) {
  init();
}

LJAsperity::LJAsperity(ExactLJAsperity m, ModelSource source)
    : m_(std::move(m)), source_(source), material_(std::get<ExactLJAsperity>(m_).material()) {
  init();
}

void LJAsperity::init() {
  std::visit(
      [this](const auto& m) {
        mu_ = m.mu();
        c_max_ = m.c_max_over_rho();
        jump_in_c_ = m.c_r();
        jump_out_c_ = m.c_l();
        dw_ = m.dw();
        pull_off_ = m.pull_off();
        if (jump_in_c_ && jump_out_c_) {
          c_r_ = *jump_in_c_;
          c_l_ = *jump_out_c_;
        } else {
          // Single-valued: the whole curve from the tail's cut, with a band of 1e-9 |c_cut| between the two
          // thresholds (the rough bodies need c_l < c_r; the tail's force there is 1e-5 pi w rho).
          c_l_ = m.c_cut();
          c_r_ = c_l_ + 1e-9 * std::fabs(c_l_);
          jump_in_c_.reset();
          jump_out_c_.reset();
        }
        const auto in = m.jump_in_state();
        landing_ = in ? *in : m.approach(c_r_);
        landing_.c_over_rho = c_r_;
        const auto out = m.jump_out_state();
        jump_out_ = out ? *out : m.withdrawal(c_l_);
        jump_out_.c_over_rho = c_l_;
      },
      m_);
}

AsperityState LJAsperity::approach(double c) const {
  return std::visit([c](const auto& m) { return m.approach(c); }, m_);
}

AsperityState LJAsperity::withdrawal(double c) const {
  // At and above c_r the two paths are on the one stable branch: the approach's state, so that they agree bit
  // for bit (the table evaluates the two paths' cells separately).
  if (c >= c_r_) return approach(c);
  return std::visit([c](const auto& m) { return m.withdrawal(c); }, m_);
}

}  // namespace adhroll
