# Benchmarks (Google Benchmark); results are recorded in docs/performance.md.
