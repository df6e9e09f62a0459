// Eigen overloads of adhroll::TableAsperity's batch calls (include this header only where Eigen is used).
#pragma once
#include <Eigen/Core>

#include <string>

#include "adhroll/asperity.hpp"
#include "adhroll/error.hpp"

namespace adhroll {

namespace detail {
inline void check_batch_sizes(Eigen::Index c, Eigen::Index q, Eigen::Index a) {
  if (q != c || a != c)
    throw Error(ErrorKind::bad_argument, "batch call: c, q and a must have the same size (" + std::to_string(c) + ", " +
                                             std::to_string(q) + ", " + std::to_string(a) + ")");
}
}  // namespace detail

/// q^l and a^l at every c/rho of `c` (sizes must match). Same validation and results as the pointer call.
inline void withdrawal(const TableAsperity& m, const Eigen::Ref<const Eigen::ArrayXd>& c, Eigen::Ref<Eigen::ArrayXd> q,
                       Eigen::Ref<Eigen::ArrayXd> a) {
  detail::check_batch_sizes(c.size(), q.size(), a.size());
  m.withdrawal(c.data(), static_cast<std::size_t>(c.size()), q.data(), a.data());
}

/// q^r and a^r at every c/rho of `c`.
inline void approach(const TableAsperity& m, const Eigen::Ref<const Eigen::ArrayXd>& c, Eigen::Ref<Eigen::ArrayXd> q,
                     Eigen::Ref<Eigen::ArrayXd> a) {
  detail::check_batch_sizes(c.size(), q.size(), a.size());
  m.approach(c.data(), static_cast<std::size_t>(c.size()), q.data(), a.data());
}

}  // namespace adhroll
