"""The open-set rule's calibrated threshold (``RecognitionConfig.open_set``, ``fusion.is_unknown``).

Calibrated on rendered YCB clutters with procedural distractors (``research/open_set.py``):
the highest agreement threshold at which at most 5 % of the objects recognised on catalogue
objects become ``unknown``; measured on other seeds in docs/guides/real-camera.md. Kept apart
from ``fusion.py`` so the CLI can name it without loading the recogniser.
"""

OPEN_SET = (
    0.41  # research/open_set.py fit on seeds 100-111: 2.8 % unknown on catalogue objects (test seeds 200-211)
)
