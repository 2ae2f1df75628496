"""Layer 5: scoring against the ground truth (count metric, error breakdown, anytime scores).

Nothing in perception or decision may import this layer (an import-linter contract)."""
