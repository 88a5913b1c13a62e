"""Content hash of the package source, recorded in every output and used to key numba's cache."""

import hashlib
from pathlib import Path

PACKAGE_DIR = Path(__file__).resolve().parent


def source_hash(subpackages: tuple[str, ...] = ()) -> str:
    """sha256 (first 16 hex digits) of the .py files of the package, or of the named subpackages.

    Files are hashed in sorted order with their relative paths, so the hash depends on content only.
    """
    h = hashlib.sha256()
    roots = [PACKAGE_DIR / s for s in subpackages] if subpackages else [PACKAGE_DIR]
    for root in roots:
        files = sorted(root.rglob("*.py")) if root.is_dir() else [root.with_suffix(".py")]
        for f in files:
            h.update(f.relative_to(PACKAGE_DIR).as_posix().encode())
            h.update(f.read_bytes())
    return h.hexdigest()[:16]
