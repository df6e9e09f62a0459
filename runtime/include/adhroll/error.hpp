// adhroll::Error: the one exception type of the library (README, "Error policy").
#pragma once
#include <stdexcept>
#include <string>

namespace adhroll {

/// What went wrong, so that callers (and the CLI's exit code) can tell bad input from a bad file.
enum class ErrorKind {
  bad_argument,   ///< a parameter or query is not finite, or outside its valid range
  out_of_domain,  ///< a query lies outside the table's domain (and no exact fallback was asked for)
  bad_table,      ///< a table file is missing, unreadable, corrupt or of another format
  internal        ///< a numerical check failed (e.g. a curve with more than one fold)
};

/// Raised for every precondition failure. The message names the offending value and the valid range.
class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, const std::string& what) : std::runtime_error(what), kind_(kind) {}
  ErrorKind kind() const noexcept { return kind_; }

 private:
  ErrorKind kind_;
};

}  // namespace adhroll
