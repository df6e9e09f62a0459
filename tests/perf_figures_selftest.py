#!/usr/bin/python3
"""The checker of the docs' performance figures (scripts/perf-figures.py), run on a small tree of its own:
a wrong marked figure and an unmarked one must fail, naming their lines; --fix must write the figure that
the results give; a shape (48×13), a backticked marker and a figure inside a marker must pass."""
import json
import pathlib
import subprocess
import sys
import tempfile

SCRIPT = pathlib.Path(__file__).resolve().parent.parent / "scripts" / "perf-figures.py"

# Two benchmarks: the floor at 4 ns and a lookup at 10 ns per item (2.5 times the floor), as Google
# Benchmark's JSON gives aggregates (items_per_second is per CPU second).
BENCH = {
    "context": {"date": "2031-05-06T07:08:09+00:00", "cpu_model": "Test CPU 9000", "num_cpus": 2},
    "benchmarks": [
        {"run_name": "BM_Floor", "aggregate_name": "median", "cpu_time": 4.0, "time_unit": "ns",
         "items_per_second": 2.5e8, "repetitions": 3},
        {"run_name": "BM_Lookup", "aggregate_name": "median", "cpu_time": 10.0, "time_unit": "ns",
         "items_per_second": 1e8, "repetitions": 3},
        {"run_name": "BM_Lookup", "aggregate_name": "mean", "cpu_time": 99.0, "time_unit": "ns",
         "items_per_second": 1e7, "repetitions": 3},
    ],
}
RIGHT = "10 ns, 2.5× BM_Floor (adhroll-bench, Test CPU 9000, 2031-05-06)"


def run(root, *extra):
    p = subprocess.run([sys.executable, str(SCRIPT), "--root", str(root), "--files", "doc.md", *extra],
                       capture_output=True, text=True)
    return p.returncode, p.stderr


def expect(cond, what, detail=""):
    if not cond:
        print(f"FAIL: {what}\n{detail}", file=sys.stderr)
        sys.exit(1)


def main():
    with tempfile.TemporaryDirectory() as d:
        root = pathlib.Path(d)
        (root / "bench" / "results").mkdir(parents=True)
        (root / "bench" / "results" / "adhroll-bench.json").write_text(json.dumps(BENCH))
        doc = root / "doc.md"

        # A wrong figure in a marker, on line 3: refused, naming the line, the figure and the fix.
        doc.write_text("# t\n\nA lookup costs <!-- perf:bm:BM_Lookup -->9 ns<!-- /perf -->.\n")
        rc, err = run(root)
        expect(rc == 1, "a wrong marked figure must fail", err)
        expect("doc.md:3: figure 'bm:BM_Lookup' reads '9 ns'" in err and RIGHT in err and "--fix" in err,
               "the message names the line, the figure, what bench/results gives and the fix", err)

        # --fix writes the figure the results give (the median, not the mean), and the check then passes.
        rc, err = run(root, "--fix")
        expect(rc == 0, "--fix must leave a passing file", err)
        expect(doc.read_text() == f"# t\n\nA lookup costs <!-- perf:bm:BM_Lookup -->{RIGHT}<!-- /perf -->.\n",
               "--fix rewrites the marked text", doc.read_text())

        # An unmarked figure, on line 2 (a time; then a ratio to the floor), fails naming it.
        for stray in ("about 3.5 ns per state", "4.2× the floor", "a 22 KB cache"):
            doc.write_text(f"# t\nThe table: {stray}.\n")
            rc, err = run(root)
            expect(rc == 1 and "doc.md:2: '" in err and "outside a marker" in err,
                   f"an unmarked figure ({stray}) must fail, naming its line", err)

        # What is not a performance figure passes: shapes, sizes in nodes, units of other quantities,
        # and a marker written in backticks (text about markers).
        doc.write_text("A 48×13 map; 413 nodes × 81 octaves; 9.81 m/s²; 8 ulps; write `<!-- perf:NAME -->` and "
                       "`<!-- /perf -->`.\n")
        rc, err = run(root)
        expect(rc == 0, "shapes, counts and backticked markers are not figures", err)

        # A marker that names no figure, or a benchmark the results lack, fails naming it.
        doc.write_text("x\n<!-- perf:bm:BM_Missing -->1 ns<!-- /perf -->\n<!-- perf:nonesuch --><!-- /perf -->\n")
        rc, err = run(root)
        expect(rc == 1 and "doc.md:2: figure 'bm:BM_Missing' cannot be rendered" in err and
               "doc.md:3: figure 'nonesuch' cannot be rendered: unknown figure" in err,
               "unknown figures and benchmarks are named", err)

        # A results file shown whole: --fix copies it in as a fenced block; a path outside the results is refused.
        (root / "lammps" / "bench" / "results").mkdir(parents=True)
        (root / "lammps" / "bench" / "results" / "wall.txt").write_text("CPU: Test CPU 9000\nwall 13.19 ns\n")
        doc.write_text("x\n<!-- perf:file:lammps/bench/results/wall.txt --><!-- /perf -->\n")
        rc, err = run(root, "--fix")
        expect(rc == 0 and doc.read_text() == "x\n<!-- perf:file:lammps/bench/results/wall.txt -->\n```\n"
               "CPU: Test CPU 9000\nwall 13.19 ns\n```\n<!-- /perf -->\n", "file: shows the results file", doc.read_text())
        doc.write_text("x\n<!-- perf:file:README.md -->y<!-- /perf -->\n")
        rc, err = run(root)
        expect(rc == 1 and "is not under bench/results/" in err, "file: reads only results", err)

        # An opening marker without its closing one fails.
        doc.write_text("x\n<!-- perf:bm:BM_Lookup -->10 ns\n")
        rc, err = run(root)
        expect(rc == 1 and "doc.md:2: an unmatched perf marker" in err, "an unmatched marker must fail", err)
    print("perf-figures checker: all cases behave")


if __name__ == "__main__":
    main()
