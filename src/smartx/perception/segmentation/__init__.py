"""Per-view instance segmentation: the Segmenter protocol, the shipped networks and the oracle."""
