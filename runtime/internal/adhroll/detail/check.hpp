// Argument checks that raise adhroll::Error with the value and the valid range in the message.
#pragma once
#include <charconv>
#include <cmath>
#include <string>

#include "adhroll/error.hpp"

namespace adhroll::detail {

/// The shortest text that reads back as the same double ("0.1", "1e-12", "nan", "-inf").
inline std::string format_double(double v) {
  char buf[32];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

[[noreturn]] inline void fail(ErrorKind kind, const std::string& what) { throw Error(kind, what); }

/// name must be finite and > 0.
inline void require_positive(const char* name, double v) {
  if (!(std::isfinite(v) && v > 0.0))
    fail(ErrorKind::bad_argument,
         std::string(name) + " = " + format_double(v) + " is invalid: it must be finite and > 0");
}

/// name must be finite.
inline void require_finite(const char* name, double v) {
  if (!std::isfinite(v))
    fail(ErrorKind::bad_argument, std::string(name) + " = " + format_double(v) + " is invalid: it must be finite");
}

/// The words of an out_of_domain error for a material the exact model cannot serve either (outside
/// ModelDomain): with_hint then appends no hint to use it.
inline constexpr char kExactCannotServe[] = "outside the model's range, so the exact model cannot serve it either";
/// The end of such a message (src/material.cpp): " and <kExactCannotServe>: ..., the model's range".
std::string outside_the_model(double gamma_over_p0rho, double p0_over_Estar);

/// name must be finite and lie in [lo, hi].
inline void require_in(const char* name, double v, double lo, double hi) {
  if (!(std::isfinite(v) && v >= lo && v <= hi))
    fail(ErrorKind::bad_argument, std::string(name) + " = " + format_double(v) + " is outside the valid range [" +
                                      format_double(lo) + ", " + format_double(hi) + "]");
}

}  // namespace adhroll::detail
