"""Recognition: per-view masks lifted to world points, fused across views; uncertainty; looks combined."""
