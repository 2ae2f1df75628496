"""Layer 4: what to do next: push proposals, strategies, and gym-style policies as strategies."""
