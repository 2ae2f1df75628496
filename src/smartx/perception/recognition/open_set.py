"""The open-set rule's calibrated thresholds (``RecognitionConfig.open_set`` and
``open_set_other``, ``fusion.is_unknown``).

Calibrated for the shipped segmenter on rendered YCB clutters with procedural distractors,
clean and with a real camera's faults (``research/open_set.py``, seeds 100-111): of the rules
that turn at most 5 % of the objects recognised on catalogue objects into ``unknown``, the
one that keeps the fewest objects on anything else; measured on other seeds in
docs/guides/real-camera.md. Kept apart from ``fusion.py`` so the CLI can name them without
loading the recogniser.
"""

OPEN_SET = 0.21  # agreement (fused probability of the voted class) under this: unknown
OPEN_SET_OTHER = 0.12  # fused probability of "other" at least this: unknown (a segmenter with "other")
