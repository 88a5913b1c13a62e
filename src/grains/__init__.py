"""grains: the numerical half of Lidon, Taberlet & Manneville, "Grains unchained".

Importing the package points numba's on-disk cache at a folder named by the hash of the
modules that hold compiled kernels, so that an edit to any kernel file gives a fresh cache
(numba does not see edits to functions defined in another file than the cached one).
"""

import os as _os

from grains._source import kernel_hash as _kernel_hash
from grains._source import source_hash as _source_hash

__version__ = "0.1.0"
SOURCE_HASH = _source_hash()

if "NUMBA_CACHE_DIR" not in _os.environ:
    _base = _os.environ.get("XDG_CACHE_HOME", _os.path.join(_os.path.expanduser("~"), ".cache"))
    _os.environ["NUMBA_CACHE_DIR"] = _os.path.join(_base, "grains-numba", _kernel_hash())
