"""Content hashes of the package source, recorded in every output and used to key numba's cache."""

import hashlib
from pathlib import Path

PACKAGE_DIR = Path(__file__).resolve().parent


def _digest(files) -> str:
    h = hashlib.sha256()
    for f in sorted(files):
        h.update(f.relative_to(PACKAGE_DIR).as_posix().encode())
        h.update(f.read_bytes())
    return h.hexdigest()[:16]


def source_hash(subpackages: tuple[str, ...] = ()) -> str:
    """sha256 (first 16 hex digits) of the .py files of the package, or of the named subpackages
    or modules (e.g. ``("dem", "io.py")``). Files are hashed in sorted order with their relative
    paths, so the hash depends on content only."""
    files = []
    for root in [PACKAGE_DIR / s for s in subpackages] or [PACKAGE_DIR]:
        files += sorted(root.rglob("*.py")) if root.is_dir() else [root]
    return _digest(files)


def kernel_hash() -> str:
    """Hash of the modules that define compiled kernels (``@njit``): the only files whose edits
    can leave a stale entry in numba's cache."""
    return _digest(f for f in PACKAGE_DIR.rglob("*.py") if "@njit" in f.read_text())
