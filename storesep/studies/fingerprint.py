"""What a case's result depends on, as one hash: its full inputs, the content of the models it
flies (every XML and TOML file of the aircraft's and the store's folders), the grid database it
flies (its two files' bytes, and whether it is reflected for the station) and the storesep
version. A resumed sweep reuses a row only when this matches, so a changed case of the same name,
an edited model or another or edited grid database is flown again. Nothing in it depends on where
the files are (a checkout and an installed wheel give the same fingerprints)."""

from __future__ import annotations

import hashlib
import json
from functools import lru_cache

from pathlib import Path

from storesep import __version__
from storesep.models.library import model_dir


@lru_cache(maxsize=None)
def model_folder_sha256(folder: str) -> str:
    """Content hash of every .xml and .toml file under a model folder (names relative to it, and bytes)."""
    h = hashlib.sha256()
    folder = Path(folder)
    for path in sorted(p for p in folder.rglob("*") if p.suffix in (".xml", ".toml") and p.is_file()):
        h.update(path.relative_to(folder).as_posix().encode() + b"\0")
        h.update(path.read_bytes())
    return h.hexdigest()


def case_fingerprint(case: dict, models: tuple[str, ...], grid: dict | None = None) -> str:
    """16 hex digits over the case's every key and value, the named models' content (as found on
    the model search path), the grid database's identity (storesep.grid.select.GridChoice.identity)
    and the storesep version."""
    doc = {"case": case, "models": {m: model_folder_sha256(str(model_dir(m))) for m in sorted(set(models))},
           "storesep": __version__}
    if grid is not None:
        doc["grid"] = grid
    return hashlib.sha256(json.dumps(doc, sort_keys=True, default=str).encode()).hexdigest()[:16]
