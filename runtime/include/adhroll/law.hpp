// adhroll::AdhesionLaw: the interaction between an asperity and the half-space (docs/model.md §15).
//
// maugis_dugdale is the step law of the paper (a constant tension p0 over a range h0); lennard_jones is the
// self-consistent Derjaguin 3-9 law it approximates, with the same work of adhesion and peak tension. A bound
// model (adhroll/model.hpp) carries its law; every rough body works with either.
#pragma once
#include <string>

namespace adhroll {

enum class AdhesionLaw {
  maugis_dugdale,  ///< the step law (the default)
  lennard_jones    ///< the self-consistent Lennard-Jones law
};

/// "md" or "lj".
const char* to_string(AdhesionLaw law) noexcept;
/// The law named "md" or "lj"; adhroll::Error (bad_argument) naming any other text and the two names.
AdhesionLaw parse_adhesion_law(const std::string& name);

}  // namespace adhroll
