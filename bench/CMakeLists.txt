# adhroll-bench: added with the benchmarks.
