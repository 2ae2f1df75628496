"""Layer 8: many episodes: resumable sweeps, results files, reports, benchmarks."""
