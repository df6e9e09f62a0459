// adhroll-report's Lennard-Jones section (bench/report/lennard_jones.cpp).
#pragma once
#include <cstdint>
#include <ostream>

namespace adhroll::bench {

/// Appends REPORT.md's "Lennard-Jones law" section: the default Lennard-Jones table against the exact model, the
/// exact model against its converged reference, and the cost of a state beside the Maugis-Dugdale table's.
void md_lennard_jones(std::ostream& md, bool quick, std::uint64_t seed);

}  // namespace adhroll::bench
