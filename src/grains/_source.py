"""Content hashes of the package source, recorded in every output and used to key numba's cache."""

import ast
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


def module_path(module: str) -> Path:
    """The source file of a module of the package (``"grains.dem.forces"`` -> .../dem/forces.py)."""
    parts = module.split(".")[1:]
    base = PACKAGE_DIR.joinpath(*parts)
    return base / "__init__.py" if base.is_dir() else base.with_suffix(".py")


def _is_module(module: str) -> bool:
    return module_path(module).exists()


def imports_of(source: str, module: str) -> set[str]:
    """Modules of the package that ``source`` (the text of ``module``) imports, anywhere in it: at the
    top, inside functions (lazy imports) or under ``if``. ``from grains.analysis import fluidized``
    names the module grains.analysis.fluidized; ``from grains.io import plain`` names grains.io."""
    found = set()
    package = module if module_path(module).name == "__init__.py" else module.rpartition(".")[0]
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            found.update(a.name for a in node.names if a.name.split(".")[0] == "grains")
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                where = ".".join(base + ([node.module] if node.module else []))
            else:
                where = node.module or ""
            if where.split(".")[0] != "grains":
                continue
            for alias in node.names:
                sub = f"{where}.{alias.name}"
                found.add(sub if _is_module(sub) else where)
    found.discard(module)
    return found


def package_imports(module: str) -> set[str]:
    """Modules of the package that ``module`` imports (:func:`imports_of` on its source file)."""
    return imports_of(module_path(module).read_text(), module)


def import_closure(module: str) -> set[str]:
    """``module``, every module of the package it imports directly or through others, and the
    ``__init__`` of every package on the way (run when a submodule is imported)."""
    seen, todo = set(), [module]
    while todo:
        mod = todo.pop()
        if mod in seen:
            continue
        seen.add(mod)
        parts = mod.split(".")
        todo += [".".join(parts[:k]) for k in range(1, len(parts))]
        todo += sorted(package_imports(mod))
    return seen


def function_imports(module: str, function: str) -> set[str]:
    """Modules of the package that ``module`` imports at its top level and inside ``function``
    (not inside its other functions)."""
    tree = ast.parse(module_path(module).read_text())
    top = [n for n in tree.body if isinstance(n, (ast.Import, ast.ImportFrom))]
    body = [n for n in tree.body if isinstance(n, ast.FunctionDef) and n.name == function]
    if not body:
        raise ValueError(f"{module} defines no function {function!r}")
    return imports_of(ast.unparse(ast.Module(body=top + body, type_ignores=[])), module)


def function_hash(module: str, function: str, *modules: str, shared: tuple[str, ...] = ()) -> str:
    """sha256 (first 16 hex digits) of ``module``'s top-level imports and the source of ``function`` (and
    of the module's functions named in ``shared``), of the import closure of what they import, and of
    ``modules``: the code a stage of a table runs when the table (grains.stages) holds every stage's
    adapter but each adapter imports only its own. The rest of ``module`` (the other adapters, the
    table's entries, whose parameters Snakemake compares as params) is left out, so that adding or
    editing one stage reruns no other; comments and blank lines in ``function`` do not count."""
    tree = ast.parse(module_path(module).read_text())
    names = (function, *shared)
    own = [n for n in tree.body if isinstance(n, (ast.Import, ast.ImportFrom))
           or (isinstance(n, ast.FunctionDef) and n.name in names)]
    missing = set(names) - {n.name for n in own if isinstance(n, ast.FunctionDef)}
    if missing:
        raise ValueError(f"{module} defines no function {sorted(missing)}")
    files = set()
    for mod in function_imports(module, function) | set(modules):
        files |= {module_path(m) for m in import_closure(mod)}
    files.discard(module_path(module))
    h = hashlib.sha256(ast.unparse(ast.Module(body=own, type_ignores=[])).encode())
    h.update(_digest(files).encode())
    return h.hexdigest()[:16]
