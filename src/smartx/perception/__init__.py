"""Layer 3: what the cameras show, never the ground truth: segmentation, then recognition."""
