// The LAMMPS headers adhroll's styles use, included through this one file.
//
// Debian 12's liblammps-dev (20220106) headers call fmt::make_args_checked in their formatting templates
// (Error::all(file, line, format, args...), utils::logmesg(lmp, format, args...)), but Debian's libfmt-dev 9
// no longer has it, and the library itself was built against its own bundled fmt (namespace fmt::v7_lmp),
// so those templates could not link against it anyway. When ADHROLL_LAMMPS_FMT_COMPAT is defined (our
// CMakeLists does so for an installed LAMMPS), a declaration lets the headers parse. It is deliberately never
// defined: a call to a formatting overload fails at link time. adhroll's styles call only the string overloads
// (Error::all(file, line, std::string), Error::one, Error::warning, utils::logmesg(lmp, std::string)).
// Inside a LAMMPS source tree (with its bundled fmt) nothing is declared.
#pragma once

#ifdef ADHROLL_LAMMPS_FMT_COMPAT
#include <fmt/format.h>
namespace fmt {
template <typename... Args, typename S>
int make_args_checked(const S& format, const Args&... args);  // never defined: see above
}  // namespace fmt
#endif

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "input.h"
#include "lammps.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "update.h"
#include "utils.h"
