"""``smartx assets build``: the embedded subset (all 27 classes, manifest, attribution) from a ``google_16k`` tree."""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path

from smartx.catalogue.classes import classes, load_classes_csv
from smartx.catalogue.ycb_subset import (
    ATTRIBUTION,
    ATTRIBUTION_TEXT,
    DERIVE_VERSION,
    MANIFEST,
    OBJECT_FILES,
    RAW_FILES,
    VISUAL_FACES,
    derive_object,
)
from smartx.core.errors import SmartxError
from smartx.core.files import file_sha256, write_atomic


def build_subset(root: Path, out: Path, on_class: Callable[[str], None] | None = None) -> Path:
    """Derive every class from the ``google_16k`` tree ``root`` into ``out``; returns the manifest.

    Class folders are replaced one by one (each atomically); the manifest is written
    last, so a folder whose manifest matches its files is complete.
    """
    root = Path(root)
    missing = [c.folder for c in classes() if not (root / c.folder / "google_16k" / "textured.obj").exists()]
    if missing:
        raise SmartxError(
            f"--from {root}: no google_16k/textured.obj for {len(missing)} classes, e.g. {missing[0]}"
        )
    out = Path(out)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise SmartxError(f"--out {out}: cannot create the folder ({e.strerror})") from None
    sources: dict[str, str] = {}
    source_bytes: dict[str, int] = {}  # what assets fetch unpacks of each archive, at most
    for c in classes():
        src = root / c.folder / "google_16k"
        derive_object(src, out / c.folder)
        for name in RAW_FILES:
            if (src / name).exists():
                sources[f"{c.folder}/google_16k/{name}"] = file_sha256(src / name)
                source_bytes[f"{c.folder}/google_16k/{name}"] = (src / name).stat().st_size
        if on_class:
            on_class(c.name)
    csv_src = load_classes_csv()
    if csv_src.resolve() != (out / "classes.csv").resolve():
        write_atomic(out / "classes.csv", csv_src.read_bytes())
    write_atomic(out / ATTRIBUTION, ATTRIBUTION_TEXT.format(faces=VISUAL_FACES))
    files = ["classes.csv", ATTRIBUTION] + [
        f"{c.folder}/{n}" for c in classes() for n in OBJECT_FILES if (out / c.folder / n).exists()
    ]
    manifest = {
        "derive_version": DERIVE_VERSION,
        "visual_faces": VISUAL_FACES,
        "licence": "CC-BY-4.0 (YCB Object and Model Set; see ATTRIBUTION.md)",
        "files": {f: {"sha256": file_sha256(out / f), "bytes": (out / f).stat().st_size} for f in files},
        "sources": sources,
        "source_bytes": source_bytes,
    }
    write_atomic(out / MANIFEST, json.dumps(manifest, indent=1, sort_keys=True) + "\n")
    return out / MANIFEST
