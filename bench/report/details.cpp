// Sections "Query sets", "Methods", "Where the error sits", "Worst points" and "Reading it".
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "adhroll/material.hpp"
#include "report.hpp"

namespace adhroll::report {
namespace {

/// The methods of the whole set that the breakdown lists (all but the reference), with their answers.
std::vector<const MethodRun*> breakdown_runs(const Report& rp) {
  std::vector<const MethodRun*> runs;
  for (const auto& r : rp.groups[0].runs)
    if (!r->method->breakdown_name.empty()) runs.push_back(r.get());
  return runs;
}

}  // namespace

void md_query_sets(std::ostream& md, const Report& rp) {
  const QuerySet &qs = rp.q.all, &typ = rp.q.typical, &slice = rp.q.slice;
  // Points the default table answers with the exact solve instead of a lookup (TableAsperity::solved_exactly).
  const AsperityTable& dt = rp.tables.sets[rp.tables.default_index];
  const auto exact_share = [&](const QuerySet& q) {
    std::size_t n = 0;
    for (std::size_t m = 0; m + 1 < q.first.size(); ++m) {
      const TableAsperity a = dt.asperity(q.material[m].gamma_bar, q.material[m].p0_bar);
      for (std::size_t i = q.first[m]; i < q.first[m + 1]; ++i) n += a.solved_exactly(q.c_over_rho[i]) ? 1 : 0;
    }
    return static_cast<double>(n) / static_cast<double>(q.size());
  };
  md << "## Query sets\n\n"
     << "- **TableAsperity:** " << qs.material.size() << " materials × " << kPointsPerMaterial
     << " penetrations = " << qs.size()
     << " (γ̄, p̄0, c) points, c ∈ [c^l, 10 ρ] on the withdrawal branch (q^l, a^l), grouped by material (one bound scene "
        "answers "
        "its material's points; the batch call takes them in one call), shuffled within each material. Materials:\n";
  std::array<int, static_cast<int>(MaterialKind::count)> nk{};
  for (MaterialKind k : qs.material_kind) ++nk[static_cast<std::size_t>(k)];
  for (int k = 0; k < static_cast<int>(MaterialKind::count); ++k)
    md << "  - " << nk[static_cast<std::size_t>(k)] << " " << kMaterialKindName[k] << "\n";
  md << "  Per material:";
  for (int k = 0; k < static_cast<int>(PointKind::count); ++k)
    md << (k ? ";" : "") << " " << kPointsPerKind[static_cast<std::size_t>(k)] << " × " << kPointKindName[k];
  md << ". D is the material's Maugis penetration scale.\n"
     << "  The default table answers " << fixed(100 * exact_share(qs), 1)
     << " % of these points with the exact solve (format 2 "
        "tables have no exact zone: every state of the domain is a lookup).\n"
     << "- **Typical points:** the subset of the asperity set without the hard cases: the log-uniform materials' "
        "band-and-tail "
        "and uniform points, "
     << typ.size()
     << " points (the distribution of `adhroll-bench`'s BM_AsperityTable, over many "
        "materials). Same scenes, same interpolants; only the timing and error differ.\n"
     << "- **p̄0 = 0.1 slice:** the same construction with p̄0 pinned, " << slice.material.size() << " materials, "
     << slice.size() << " points: the naive bilinear table only exists for one p̄0.\n"
     << "- **Cylinder:** Fig. 4 (γ̄ = 0.01, p̄0 = 0.1, ρ/R = 0.01, N = 5000; λ = "
     << fixed(maugis_lambda(kPaperGammaBar, kPaperP0Bar), 4) << "). P(c) at " << rp.cs.c_over_R.size()
     << " c/R uniform in ±30 % around c0/R = " << sci(rp.cs.c0_over_R, 6)
     << " (P(c0) = 1.25e-4 on the exact model); the inverse for " << rp.cs.loads.size()
     << " loads, uniform in 1.25e-4 ± 30 %, every eighth negative (−1e-7..−1e-5, log-spread). "
        "Both the exact and the table cylinders use `BasicCylinder<Model>`.\n\n";
}

void md_methods(std::ostream& md, const Options& opt, const Report& rp) {
  const auto [bl_gamma, bl_c] = bilinear_nodes(opt.quick);
  md << "## Methods\n\n"
     << "- **exact:** `ExactAsperity::withdrawal`, the root solve of the Maugis–Dugdale curve (the reference; error 0 "
        "by "
        "definition).\n"
     << "- **adhroll table:** `AsperityTable::open(file).asperity(γ̄, p̄0)` then `withdrawal(c)` (scalar) and "
        "`withdrawal(c, n, q, a)` (batch): a bound material's own cells, 8 per octave of y = c/D − c_s/D, degree 5 in "
        "q and a, "
        "the cell from y's exponent and top mantissa bits (runtime/include/adhroll/detail/family.hpp). The family: per "
        "λ node "
        "and octave, degree-d polynomials; the λ nodes uniform in ξ = ln s + s, s = |ln(λ/λ₁)|, 8-point Lagrange. The "
        "resolutions vary the λ step and d. The generated tables keep every other key of the default spec and set "
        "verify_tolerance = 1 so that the generator writes the coarse ones; the default row is the shipped "
        "tables/default.h5.\n"
     << "- **adhroll table, no binding:** `AsperityTable::withdrawal(γ̄, p̄0, c)` on the default table: each call its "
        "own "
        "material "
        "(polydisperse DEM), the stencil's octave polynomials evaluated directly.\n";
  for (const TableCase& tc : rp.tables.cases)
    if (!tc.shipped)
      md << "  - " << tc.label << ": generated in " << fixed(tc.generate_s, 1)
         << " s; the generator's own check: " << tc.generator_note << "\n";
  md << "- **Boost.Math pchip:** `boost::math::interpolators::pchip` over " << kPchipNodes
     << " exact nodes per material (c^l, then c − c^l log-spaced from 1e-9 (1 ρ − c^l) to 1 ρ − c^l), one interpolant "
        "for q "
        "and one for a, so a call is two binary searches. What a user gets by sampling the exact model per material.\n"
     << "- **naive bilinear:** one rectangular grid over (log γ̄, c/ρ) at p̄0 = 0.1, " << bl_gamma << " γ̄ × " << bl_c
     << " c nodes (c uniform from the smallest c^l to 1 ρ, the state 0 below each node's c^l), computed index. It "
        "interpolates "
        "across the fold's jump and over the Hertz tail's curvature, which the table's design avoids.\n\n";
}

void md_breakdown(std::ostream& md, const Report& rp) {
  const QuerySet& qs = rp.q.all;
  const std::vector<const MethodRun*> runs = breakdown_runs(rp);
  std::vector<PointErrors> pe;
  for (const MethodRun* r : runs) pe.push_back(asperity_errors(qs, r->scalar_out));
  md << "## Where the error sits (asperity set, max error per class)\n\n| class | points |";
  for (const MethodRun* r : runs) md << " " << r->method->breakdown_name << " |";
  md << "\n|---|---|";
  for (std::size_t i = 0; i < runs.size(); ++i) md << "---|";
  md << "\n";
  const auto class_row = [&](const std::string& name, const std::function<bool(std::size_t)>& in) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < qs.size(); ++i) n += in(i) ? 1 : 0;
    md << "| " << name << " | " << n << " |";
    for (const PointErrors& p : pe) {
      double e = 0;
      for (std::size_t i = 0; i < qs.size(); ++i)
        if (in(i)) e = std::max(e, p.e[i]);
      md << " " << sci(e) << " |";
    }
    md << "\n";
  };
  for (int k = 0; k < static_cast<int>(PointKind::count); ++k)
    class_row(kPointKindName[k], [&](std::size_t i) { return qs.kind[i] == static_cast<PointKind>(k); });
  for (int k = 0; k < static_cast<int>(MaterialKind::count); ++k)
    class_row(kMaterialKindName[k],
              [&](std::size_t i) { return qs.material_kind[qs.owner[i]] == static_cast<MaterialKind>(k); });
  class_row("all", [](std::size_t) { return true; });
  md << "\nThe same, split into q and a (max e_q / max e_a):";
  for (std::size_t i = 0; i < runs.size(); ++i)
    md << (i ? ";" : "") << " " << runs[i]->method->breakdown_name << " "
       << sci(*std::max_element(pe[i].e_q.begin(), pe[i].e_q.end())) << " / "
       << sci(*std::max_element(pe[i].e_a.begin(), pe[i].e_a.end()));
  md << ".\n\n";
}

void md_worst(std::ostream& md, const Report& rp) {
  const QuerySet& qs = rp.q.all;
  md << "## Worst points\n\n| method | γ̄ | p̄0 | λ | c/ρ | (c − c^l)/D | class | q exact | q | a exact | a | err |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const MethodRun* r : breakdown_runs(rp)) {
    const PointErrors pe = asperity_errors(qs, r->scalar_out);
    const std::size_t i = static_cast<std::size_t>(std::max_element(pe.e.begin(), pe.e.end()) - pe.e.begin());
    const std::size_t m = qs.owner[i];
    const ExactAsperity& e = qs.exact[m];
    md << "| " << r->method->breakdown_name << " | " << sci(qs.material[m].gamma_bar, 6) << " | "
       << sci(qs.material[m].p0_bar, 6) << " | " << fixed(e.lambda(), 6) << " | " << sci(qs.c_over_rho[i], 10) << " | "
       << sci((qs.c_over_rho[i] - e.c_l()) / e.material().scales().D_over_rho, 3) << " | "
       << kPointKindName[static_cast<int>(qs.kind[i])] << " | " << sci(qs.q_ref[i], 8) << " | "
       << sci(r->scalar_out.q[i], 8) << " | " << sci(qs.a_ref[i], 8) << " | " << sci(r->scalar_out.a[i], 8) << " | "
       << sci(pe.e[i]) << " |\n";
  }
}

void md_reading(std::ostream& md, const Report& rp) {
  const QuerySet& qs = rp.q.all;
  const double pchip_bytes = rp.methods.back().scene_bytes;
  md << "\n## Reading it\n\n"
     << "- Times are medians on a shared 2-core machine; the load average above says how busy it was. Ratios between "
        "rows "
        "(measured side by side) are more robust than the absolute figures.\n"
     << "- The scalar figures on many materials are higher than `adhroll-bench`'s BM_AsperityTable (one scene, whose "
        "curve "
        "stays in L1): here "
     << qs.material.size()
     << " scenes of tens of kB each take turns, and a scene's first states miss the "
        "cache.\n"
     << "- pchip's nodes for the " << qs.material.size() << " materials take "
     << bytes_h(pchip_bytes * static_cast<double>(qs.material.size()))
     << ", beyond the caches: its binary searches (two per call, over " << kPchipNodes
     << " nodes) pay cache misses here that one hot material would not (its error does not depend on that).\n"
     << "- Binding is not in the per-call figures; see the setup column and `adhroll-bench`'s BM_SceneBind* (the same "
        "everywhere in the domain, the fold band included).\n"
     << "- Within y = (c − c_s)/D < 1e-10 of the piece start (the fold, onset, or both at λ₁ = 0.93795) the rounded "
        "position of "
        "the fold itself limits every method, the exact solve included, to the fold floor, 8 ulp(δ_s)·|d(q, a)/dδ| "
        "(about "
        "1e-8 at y ~ ulp for a square-root start, more where the fold and onset merge): the near c^l points sit "
        "there.\n";
}

}  // namespace adhroll::report
