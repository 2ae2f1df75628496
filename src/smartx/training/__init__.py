"""Layer 8 (beside evaluation): segmenter datasets, training and mask-AP evaluation."""
