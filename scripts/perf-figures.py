#!/usr/bin/python3
"""Every performance figure in the docs, rendered from bench/results (stdlib only).

    scripts/perf-figures.py           check: exit 1 naming every line that is wrong, 0 when all agree
    scripts/perf-figures.py --fix     rewrite every marked figure from bench/results, then check
    scripts/perf-figures.py --root R [--files F ...]   another tree, other files (the checker's own test)

The rules:
1. A figure is marked: `<!-- perf:NAME -->TEXT<!-- /perf -->`, on one line or over several (a block).
   TEXT must be exactly what NAME renders from bench/results; `--fix` writes it. NAME is one of FIGURES
   below, or `bm:BENCHMARK` (one adhroll-bench figure: its CPU-time median per item and its ratio to
   BM_Floor, or to BM_FloorBatch for a per-point batch benchmark, with the CPU and the date of the run),
   or `time:BENCHMARK` (the same without the ratio, for what is not a hot path), or `file:PATH` (a results
   file shown whole, as a fenced block: PATH under bench/results/ or lammps/bench/results/, a text output that
   names its CPU itself, such as the LAMMPS benchmarks' wall.txt and pair.txt).
   Every rendered figure names its source, the CPU and the date of the run (blocks in full, inline
   figures in short). A marker written in backticks (`<!-- perf:NAME -->`) is text about markers, not one.
2. Outside the markers, the checked files (DOCS) carry no performance-looking figure: a number followed
   by a time unit (ns, µs, us, ms, s, seconds, minutes), a memory size (B, kB, KB, MB, GB, bytes), or a
   ratio (a number directly followed by ×, unless a number follows: 48×13 is a shape; or a number followed
   by "× / x / times" and "BM_Floor", "the floor", "faster", "slower" or "the cost"). Write such a figure
   as a marker (add its renderer here if none fits), or drop it. Fenced code blocks are checked too.
3. The sources, all in bench/results/ (and, for `file:`, lammps/bench/results/): adhroll-bench.json (Google Benchmark's JSON of a full
   `adhroll-bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true` run; its context names
   the CPU), REPORT.md (adhroll-report; its header names the CPU and the date) and lammps.json (the LAMMPS
   benchmark, bench/README.md). Re-run those, then `--fix`, to update every figure at once.
"""
import argparse
import json
import pathlib
import re
import sys

DOCS = ["README.md", "lammps/README.md", "bench/README.md", "tables/README.md"]
FIX_HINT = "scripts/perf-figures.py --fix"

MARK = re.compile(r"(?<!`)<!-- perf:([A-Za-z0-9_:/.-]+) -->(.*?)<!-- /perf -->", re.S)
NUM = r"(?<![\w.])\d[\d,]*(?:\.\d+)?(?:e[+-]?\d+)?"
PERF_LIKE = re.compile(
    NUM + r"(?:"
    r"\s?(?:ns|µs|us|ms|s|seconds?|minutes?)(?![\w/²³])"  # a time
    r"|\s?(?:B|kB|KB|MB|GB|bytes)(?![\w/])"  # a memory size
    r"|×(?!\s*\d)"  # a ratio, 2.1×; not a shape, 48×13
    r"|\s?(?:×|x|times)\s+(?:BM_Floor|the floor|faster|slower|the cost)"  # a ratio in words
    r")")


class Results:
    """The machine-readable outputs in bench/results, read once."""

    def __init__(self, root):
        self.dir = root / "bench" / "results"
        self._bench = self._report = self._lammps = None

    # --- adhroll-bench.json -------------------------------------------------------------------------
    def bench(self):
        if self._bench is None:
            try:
                data = json.loads((self.dir / "adhroll-bench.json").read_text())
            except ValueError as e:
                raise ValueError(f"bench/results/adhroll-bench.json is not Google Benchmark's JSON: {e}") from e
            medians = {}
            for b in data["benchmarks"]:
                if b.get("aggregate_name") == "median":
                    medians[b["run_name"]] = b
            self._bench = (data["context"], medians)
        return self._bench

    def bm(self, name):
        """(ns per item, the median's record) of one benchmark: CPU time over its items."""
        _, medians = self.bench()
        if name not in medians:
            raise KeyError(f"benchmark '{name}' is not in bench/results/adhroll-bench.json (a median)")
        b = medians[name]
        if "items_per_second" in b:
            return 1e9 / b["items_per_second"], b
        scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[b["time_unit"]]
        return b["cpu_time"] * scale, b

    def floor_of(self, name):
        return "BM_FloorBatch" if "Batch" in name else "BM_Floor"

    def ratio(self, name):
        return self.bm(name)[0] / self.bm(self.floor_of(name))[0]

    def counter(self, name, key):
        return self.bm(name)[1][key]

    def bench_cpu(self):
        return self.bench()[0].get("cpu_model", "an unnamed CPU")

    def bench_date(self):
        return self.bench()[0]["date"][:10]

    # --- REPORT.md ----------------------------------------------------------------------------------
    def report(self):
        if self._report is None:
            text = (self.dir / "REPORT.md").read_text()
            m = re.search(r"on (\d{4}-\d\d-\d\dT[\d:]+Z) in (\d+) s\.", text)
            if not m:
                raise KeyError("bench/results/REPORT.md has no 'Written ... on DATE in N s.' line")
            rows = []
            header = None
            for line in text.splitlines():
                if not line.startswith("|"):
                    header = None
                    continue
                cells = [c.strip() for c in line.strip().strip("|").split("|")]
                if header is None:
                    header = cells
                elif not set(line) <= set("|- "):
                    rows.append(dict(zip(header, cells)))
            info = dict(re.findall(r"^\| ([^|]+?) \| ([^|]+?) \|$", text, re.M))  # the header's two-column table
            if "CPU" not in info:
                raise KeyError("bench/results/REPORT.md's header names no CPU ('| CPU | ... |')")
            self._report = {"text": text, "date": m.group(1)[:10], "seconds": int(m.group(2)), "rows": rows,
                            "cpu": info["CPU"], "compiler": info.get("compiler", "")}
        return self._report

    def row(self, query, method, resolution=None):
        for r in self.report()["rows"]:
            if "max err" in r and r.get("query") == query and r.get("method", "").startswith(method) and (
                    resolution is None or r.get("resolution (λ step in ξ, octave degree)") == resolution):
                return r
        raise KeyError(f"bench/results/REPORT.md has no row '{query} | {method} | {resolution}'")

    def report_match(self, pattern, what):
        m = re.search(pattern, self.report()["text"])
        if not m:
            raise KeyError(f"bench/results/REPORT.md does not say {what} (pattern {pattern!r})")
        return m

    # --- lammps.json --------------------------------------------------------------------------------
    def lammps(self):
        if self._lammps is None:
            self._lammps = json.loads((self.dir / "lammps.json").read_text())
        return self._lammps


# --- formatting ---------------------------------------------------------------------------------------
def sig(x, n=3):
    """x to n significant digits, plain notation (thousands with a comma)."""
    if x == 0:
        return "0"
    s = f"{x:.{n}g}"
    if "e" in s:
        s = f"{float(s):.0f}"
    if "." not in s and abs(float(s)) >= 1000:
        s = f"{int(float(s)):,}"
    return s


def t(ns):
    """A time in ns, in the unit that keeps it between 1 and 1000."""
    for unit, scale in (("s", 1e9), ("ms", 1e6), ("µs", 1e3)):
        if ns >= scale:
            return f"{sig(ns / scale)} {unit}"
    return f"{sig(ns)} ns"


def x(r):
    return f"{sig(r)}×"


def cell_time(cell):
    """A REPORT.md 'ns (× floor)' cell, '837 (276×)', as (ns, ratio)."""
    m = re.fullmatch(r"([\d.]+) \(([\d.]+)×\)", cell)
    if not m:
        raise KeyError(f"bench/results/REPORT.md cell {cell!r} is not 'ns (ratio×)'")
    return float(m.group(1)), float(m.group(2))


def size(cell):
    """A REPORT.md size cell, '54.9 kB', kept as written."""
    return cell


def bench_source(R):
    return f"adhroll-bench, {R.bench_cpu()}, {R.bench_date()}"


def report_source(R):
    rep = R.report()
    return f"adhroll-report, {rep['cpu'].split(' (')[0]}, {rep['date']}"


def bm(R, name):
    ns = R.bm(name)[0]
    return f"{t(ns)}, {x(R.ratio(name))} {R.floor_of(name)} ({bench_source(R)})"


# --- the figures --------------------------------------------------------------------------------------
def readme_performance(R):
    rep = R.report()
    ctx = R.bench()[0]
    floor, floor_batch = R.bm("BM_Floor")[0], R.bm("BM_FloorBatch")[0]
    default = "step 0.12, degree 12 (default)"
    typ = R.row("asperity, typical points", "adhroll table", default)
    hard = R.row("asperity, all points", "adhroll table", default)
    unb = R.row("asperity, all points", "adhroll table, no binding", default)
    ex_typ = R.row("asperity, typical points", "exact root solve")
    pchip = R.row("asperity, typical points", "Boost.Math `pchip`")
    cyl_ex, cyl_tab = R.row("cylinder P(c)", "exact model"), R.row("cylinder P(c)", "adhroll table", default)
    inv_ex, inv_tab = R.row("cylinder inverse", "exact model"), R.row("cylinder inverse", "adhroll table", default)
    rep_floor = R.row("reference", "bare cubic Hermite lookup")
    emb = {r["points per call"]: r for r in rep["rows"] if "points per call" in r}
    py_scalar = float(R.report_match(r"`BM_EmbedPythonScalar` ([\d.]+)", "BM_EmbedPythonScalar's time").group(1))
    num = r"([\d.]+e[+-]\d+)"
    lj_max = R.report_match(r"\| table vs exact, max normalised error \(q, a\) \| " + num, "the LJ table's max error").group(1)
    lj_p99 = R.report_match(r"\| table vs exact, 99th percentile \| " + num, "the LJ table's p99 error").group(1)
    lj_conv = R.report_match(r"\| exact vs its converged reference[^|]*\| " + num, "the exact LJ model's convergence").group(1)

    def b(name):
        return f"{t(R.bm(name)[0])} ({x(R.ratio(name))})"

    def rt(row, col="ns scalar (× floor)"):
        ns, ratio = cell_time(row[col])
        return f"{t(ns)} ({x(ratio)})"

    lines = [
        f"Two runs, each on its own CPU and date. Times marked † are `build/release/adhroll-bench` "
        f"(bench/results/adhroll-bench.json, {ctx['date'][:10]}, {R.bench_cpu()}, "
        f"{ctx.get('num_cpus', '?')} cores shared with other builds; `hot_path_isa` {ctx.get('hot_path_isa', '?')}; "
        f"{ctx.get('compiler', '')} `{ctx.get('cxx_flags', '')}`): CPU-time medians of "
        f"{R.bm('BM_Floor')[1].get('repetitions', 3)} repetitions, one scene at the Fig. 4 operating point, each also "
        f"as a multiple of the floor timed in the same run, a bare cubic Hermite lookup (`BM_Floor`, {t(floor)}; "
        f"`BM_FloorBatch`, {t(floor_batch)} per point). The others are from bench/results/REPORT.md "
        f"(`build/release/adhroll-report --out bench/results`, {rep['date']}, {rep['cpu']}, its run {rep['seconds']} s; "
        f"400 materials, and c or P drawn around the operating point), each as a multiple of that run's own floor "
        f"({t(cell_time(rep_floor['ns scalar (× floor)'])[0])}). Errors are against the exact model, normalized "
        f"(q by max(|q|, F), a by max(a, L)).",
        "",
        "| query | method | max error | p99 error | time (× the floor) |",
        "|---|---|---|---|---|",
        f"| one asperity state, typical points | exact root solve | 0 | 0 | {rt(ex_typ)} |",
        f"| one asperity state, one material | adhroll table (default, {typ['table bytes']}) | {typ['max err']} | "
        f"{typ['p99 err']} | {b('BM_AsperityTable')} scalar, {b('BM_AsperityTableBatch')} per point in a batch † |",
        f"| one asperity state, hard points over-represented, c to 10 ρ, 400 materials | adhroll table | "
        f"{hard['max err']} | {hard['p99 err']} | {rt(hard)} scalar, {rt(hard, 'ns batch (× floor)')} batch |",
        f"| one asperity state of its own material (no binding) | adhroll table, "
        f"`AsperityTable::withdrawal(γ̄, p̄0, c)` | {unb['max err']} | {unb['p99 err']} | "
        f"{b('BM_AsperityUnbound')} polydisperse, {b('BM_AsperityUnboundDomain')} over the domain † |",
        f"| one asperity state, typical points | Boost `pchip` over 2000 c nodes per material | {pchip['max err']} | "
        f"{pchip['p99 err']} | {rt(pchip)} |",
        f"| Fig. 4 cylinder P(c), {R.counter('BM_CylinderLoad', 'asperities_per_call'):.0f} asperities | "
        f"exact / table | 0 / {cyl_tab['max err']} | — | {rt(cyl_ex)} / {rt(cyl_tab)}; {b('BM_CylinderLoad')} † |",
        f"| Fig. 4 cylinder, all roots of P(c) = P | exact / table | 0 / {inv_tab['max err']} (Δc/D) | — | "
        f"{rt(inv_ex)} / {rt(inv_tab)}; {b('BM_CylinderInverse')}, "
        f"{R.counter('BM_CylinderInverse', 'model_calls_per_call'):.0f} model calls † |",
        f"| Fig. 4 cylinder P(c), Gaussian heights σ = 1e-5 R / phase-averaged | table | quadrature to 1e-10 of "
        f"∫\\|integrand\\|, tails cut at 8σ | — | {b('BM_CylinderLoadGaussian')} / {b('BM_CylinderLoadPhaseAverage')} † |",
        f"| Fig. 4 cylinder, how much it bobs over the phase (`phase_range`) | table | — | — | "
        f"{t(R.bm('BM_CylinderPhaseRange')[0])}, {R.counter('BM_CylinderPhaseRange', 'solves'):.0f} load solves † |",
        f"| bind a material: over the domain / in the fold band | table | exact scalars | — | "
        f"{b('BM_SceneBind')} / {b('BM_SceneBindFoldBand')} † (REPORT.md's setup column, one wall-clock pass over its "
        f"400 materials, hard cases included, is a mean of {t(float(typ['setup µs']) * 1e3)}) |",
        f"| moment, single level / Gaussian | — | exact | — | {b('BM_Moment')} / {b('BM_MomentGaussian')} † |",
        f"| rough sphere, a rolling state P, M, S_r, N / all roots of P(c) = P (docs/model.md §12) | table | "
        f"2.6e-12 normalised, against the exact model's integrals (tests/test_sphere.cpp, [accuracy]) | — | "
        f"{b('BM_SphereState')} / {b('BM_SphereInverse')} † |",
        f"| one asperity state under the Lennard-Jones law (docs/model.md §15), one material | Lennard-Jones table "
        f"(default) / exact model | {lj_max} / {lj_conv} (the exact model against its converged reference) | "
        f"{lj_p99} / — | {b('BM_LJTable')}, {sig(R.bm('BM_LJTable')[0] / R.bm('BM_AsperityTable')[0], 2)} times "
        f"BM_AsperityTable / {t(R.bm('BM_LJExact/iterations:8')[0])} † |",
        f"| load and validate the default table (XXH3 checksums verified) | file / embedded image | — | — | "
        f"{t(R.bm('BM_TableLoad/file')[0])} / {t(R.bm('BM_TableLoad/embedded')[0])} † |",
        f"| one state per point from C / Python, 4096 points per call | `adhroll_asperity_eval` / `asp.q(array)` | "
        f"as the table | — | {emb['4096']['C batch']} / {emb['4096']['Python array']} ns per point (C++ batch "
        f"{emb['4096']['C++ batch']}); a Python scalar call {t(py_scalar)} (`adhroll-bench-embed`, in REPORT.md) |",
    ]
    return "\n" + "\n".join(lines) + "\n"


def resolutions(R):
    rows = [r for r in R.report()["rows"]
            if r.get("query") == "asperity, all points" and r.get("method") == "adhroll table" and "max err" in r]
    parts = []
    for r in rows:
        m = re.match(r"step ([\d.]+), degree (\d+)( \(default\))?", r["resolution (λ step in ξ, octave degree)"])
        parts.append(f"{m.group(1)}/{m.group(2)}{' (default)' if m.group(3) else ''} gives {r['max err']} in "
                     f"{r['table bytes']}")
    return ", ".join(parts) + f" ({report_source(R)})"


def resolutions_table(R):
    rows = [r for r in R.report()["rows"]
            if r.get("query") == "asperity, all points" and r.get("method") == "adhroll table" and "max err" in r]
    lines = [f"From bench/results/REPORT.md ({report_source(R)}):", "", "| λ step, octave degree | max error | table |",
             "|---|---|---|"]
    for r in rows:
        m = re.match(r"step ([\d.]+), degree (\d+)( \(default\))?", r["resolution (λ step in ξ, octave degree)"])
        bold = "**" if m.group(3) else ""
        label = f"{m.group(1)}, {m.group(2)}{' (default)' if m.group(3) else ''}"
        lines.append(f"| {bold}{label}{bold} | {bold}{r['max err']}{bold} | {bold}{r['table bytes']}{bold} |")
    return "\n" + "\n".join(lines) + "\n"


def default_table_size(R):
    r = R.row("asperity, all points", "adhroll table", "step 0.12, degree 12 (default)")
    return f"{r['table bytes']} ({report_source(R)})"


def report_runtime(R):
    rep = R.report()
    return f"its last run took {rep['seconds']} s ({report_source(R)})"


def generator_times(R):
    times = re.findall(r"(step [\d.]+, degree \d+): generated in ([\d.]+) s", R.report()["text"])
    if not times:
        raise KeyError("bench/results/REPORT.md gives no 'generated in N s' for its tables")
    return ("`adhroll-report` times it on the other resolutions: " +
            ", ".join(f"{s} s for {label}" for label, s in times) + f" ({report_source(R)})")


def lammps_runs(R):
    lj = R.lammps()
    runs = [r for r in lj["runs"] if r["start"] == "resting"]
    by = {r["model"]: r for r in runs}
    base = by["reflect"]["ns_per_atom_step"]

    def own(model):
        r = by[model]
        return (r["ns_per_atom_step"] - base) * lj["atoms"] / r["contacts_per_step"]

    return lj, own


def lammps_wall(R):
    lj, own = lammps_runs(R)
    table = own("adhroll_table")
    date = lj.get("date", "its date not recorded")
    return (f"{sig(table)} ns per contact per step from the default table: {sig(table / own('jkr'), 2)} times the cost "
            f"of this LAMMPS's own JKR wall (`fix wall/gran granular jkr`) and {sig(table / own('dmt'), 2)} times "
            f"its DMT wall ({lj['atoms']} spheres of distinct radii, one rank; bench/results/lammps.json, "
            f"`{lj['command']}`, {lj['machine']}, {lj['lammps']}, {date})")


def lammps_cache(R):
    tab = R.row("asperity, all points", "adhroll table", "step 0.12, degree 12 (default)")
    exact = R.row("asperity, all points", "exact root solve")
    m = re.fullmatch(r"([\d.]+) kB", tab["bytes per scene"])
    if not m:
        raise KeyError(f"bench/results/REPORT.md: bytes per scene {tab['bytes per scene']!r} is not in kB")
    full = float(m.group(1)) * 1e3 * 4096
    return (f"{tab['bytes per scene']} for the default table (`memory_bytes()`, the mean over REPORT.md's 400 "
            f"materials); an exact one {exact['bytes per scene']}. The cache holds "
            f"at most `cache N` radii (default 4096, about {sig(full / 1e6)} MB with the default table; "
            f"bound-scene sizes from {report_source(R)})")


def lammps_bind(R):
    return (f"{t(R.bm('BM_SceneBind')[0])} from the table (`BM_SceneBind`, the CPU-time median over materials "
            f"log-uniform over the domain; {bench_source(R)})")


def time_only(R, name):
    return f"{t(R.bm(name)[0])} ({bench_source(R)})"


RESULT_DIRS = ("bench/results/", "lammps/bench/results/")


def whole_file(R, rel):
    if not rel.startswith(RESULT_DIRS) or ".." in rel:
        raise KeyError(f"file:{rel} is not under {' or '.join(RESULT_DIRS)}")
    path = R.dir.parent.parent / rel
    if not path.is_file():
        raise KeyError(f"{rel} does not exist")
    return "\n```\n" + path.read_text().rstrip("\n") + "\n```\n"


def lj_generation(R):
    path = R.dir / "lj_generation.txt"
    text = path.read_text()
    m = re.search(r"; ([\d.]+) s on (\d+) threads", text)
    machine = re.search(r"^machine: ([^(\n]+)", text, re.M)
    date = re.search(r"^date: (\S+)", text, re.M)
    if not (m and machine and date):
        raise KeyError("bench/results/lj_generation.txt lacks the generator's 'N s on T threads', machine: or date:")
    return (f"{sig(float(m.group(1)))} s on {m.group(2)} threads (adhroll-generate, {machine.group(1).strip()}, "
            f"{date.group(1)})")


def floor_now(R):
    return f"{t(R.bm('BM_Floor')[0])} ({bench_source(R)})"


FIGURES = {
    "readme-performance": readme_performance,
    "resolutions": resolutions,
    "resolutions-table": resolutions_table,
    "default-table-size": default_table_size,
    "report-runtime": report_runtime,
    "generator-times": generator_times,
    "lammps-wall": lammps_wall,
    "lammps-cache": lammps_cache,
    "lammps-bind": lammps_bind,
    "floor": floor_now,
    "lj-generation": lj_generation,
}


def render(R, name):
    if name.startswith("bm:"):
        return bm(R, name[3:])
    if name.startswith("time:"):
        return time_only(R, name[5:])
    if name.startswith("file:"):
        return whole_file(R, name[5:])
    if name not in FIGURES:
        raise KeyError(f"unknown figure '{name}' (known: {', '.join(sorted(FIGURES))}, bm:BENCHMARK, time:BENCHMARK, file:PATH)")
    return FIGURES[name](R)


def line_of(text, pos):
    return text.count("\n", 0, pos) + 1


def process(root, rel, R, fix):
    """The problems in one file, as 'FILE:LINE: ...' strings; with fix, the file is rewritten first."""
    path = root / rel
    text = path.read_text()
    problems = []

    def replace(m):
        name = m.group(1)
        try:
            want = render(R, name)
        except (KeyError, ValueError, OSError) as e:
            why = e.args[0] if isinstance(e, KeyError) and e.args else e
            problems.append(f"{rel}:{line_of(text, m.start())}: figure '{name}' cannot be rendered: {why}")
            return m.group(0)
        if m.group(2) != want:
            if fix:
                return f"<!-- perf:{name} -->{want}<!-- /perf -->"
            problems.append(f"{rel}:{line_of(text, m.start())}: figure '{name}' reads {m.group(2).strip()[:120]!r}, "
                            f"but bench/results gives {want.strip()[:120]!r}; run {FIX_HINT}")
        return m.group(0)

    new = MARK.sub(replace, text)
    if fix and new != text:
        path.write_text(new)
        text = new
    # Blank out the marked figures (keeping the line count), then look for figures outside them.
    bare = MARK.sub(lambda m: re.sub(r"[^\n]", " ", m.group(0)), text)
    for stray in re.finditer(r"(?<!`)<!-- /?perf", bare):
        problems.append(f"{rel}:{line_of(bare, stray.start())}: an unmatched perf marker "
                        "(each '<!-- perf:NAME -->' needs its '<!-- /perf -->')")
    for n, line in enumerate(bare.splitlines(), 1):
        for m in PERF_LIKE.finditer(line):
            problems.append(f"{rel}:{n}: '{m.group(0)}' looks like a performance figure outside a marker: "
                            f"wrap it as <!-- perf:NAME -->…<!-- /perf --> (names in scripts/perf-figures.py, "
                            f"then {FIX_HINT}) or drop it")
    return problems


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fix", action="store_true", help="rewrite the marked figures from bench/results")
    ap.add_argument("--root", type=pathlib.Path, default=pathlib.Path(__file__).resolve().parent.parent)
    ap.add_argument("--files", nargs="+", default=DOCS, help="files to check, relative to --root")
    args = ap.parse_args()
    R = Results(args.root)
    problems = []
    for rel in args.files:
        problems += process(args.root, rel, R, args.fix)
    for p in problems:
        print(p, file=sys.stderr)
    if problems:
        print(f"perf-figures: {len(problems)} problem(s); every performance figure comes from bench/results "
              f"(rules: the header of scripts/perf-figures.py)", file=sys.stderr)
        return 1
    print(f"perf-figures: every marked figure in {', '.join(args.files)} matches bench/results")
    return 0


if __name__ == "__main__":
    sys.exit(main())
