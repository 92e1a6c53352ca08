"""On-disk cache of the checked fluid cards and a case's property tables (fluids.py, property_tables.py),
so that a repeated case starts without CoolProp, whose import alone takes 2 s and 70 MB.

An entry is keyed by the request (fluid, gas, pressure, table options), the bytes of every card in
the package's properties/, the source of the modules that build the tables, and the CoolProp version:
a changed card, code or library is a miss, never a stale table. Entries are pickles written atomically under
``$DROPWALL_CACHE_DIR`` (default ``~/.cache/dropwall``), in ``property-tables/``;
``DROPWALL_CACHE_DIR=off`` turns the cache off. An unreadable entry is rebuilt.
"""
import hashlib
import os
import pickle
import tempfile
from importlib.metadata import version
from pathlib import Path

from .paths import PACKAGE, PROPERTIES

CACHE_ENV = "DROPWALL_CACHE_DIR"
_BUILDERS = ("property_tables.py", "fluids.py", "table_cache.py")


def cache_dir():
    """The directory of the table entries, or None when the cache is off."""
    root = os.environ.get(CACHE_ENV, "")
    if root == "off":
        return None
    return Path(root or Path.home() / ".cache" / "dropwall") / "property-tables"


def cache_key(*request):
    """Hex digest of the request, the cards, the builders' source and the CoolProp version."""
    digest = hashlib.sha256(repr(request).encode())
    for name, card in _cards(PROPERTIES):
        digest.update(name.encode())
        digest.update(card)
    for name in _BUILDERS:
        digest.update((PACKAGE / name).read_bytes())
    digest.update(version("CoolProp").encode())
    return digest.hexdigest()


def _cards(directory, prefix=""):
    """(path below PROPERTIES, bytes) of every YAML card under ``directory``, in path order (none if it is
    missing: the card readers then say so)."""
    if not directory.is_dir():
        return
    for entry in sorted(directory.iterdir(), key=lambda e: e.name):
        if entry.is_dir():
            yield from _cards(entry, f"{prefix}{entry.name}/")
        elif entry.name.endswith(".yaml"):
            yield prefix + entry.name, entry.read_bytes()


def load(key):
    """The cached object for ``key``, or None (no entry, cache off, or an unreadable entry)."""
    directory = cache_dir()
    if directory is None:
        return None
    try:
        return pickle.loads((directory / f"{key}.pickle").read_bytes())
    except FileNotFoundError:
        return None
    except (pickle.UnpicklingError, EOFError, AttributeError, ImportError, IndexError, TypeError, ValueError):
        return None


def store(key, value):
    """Write ``value`` for ``key`` atomically (a reader never sees half an entry); no-op when off."""
    directory = cache_dir()
    if directory is None:
        return
    directory.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=directory, suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as handle:
            pickle.dump(value, handle, protocol=pickle.HIGHEST_PROTOCOL)
        os.replace(tmp, directory / f"{key}.pickle")
    except BaseException:
        os.unlink(tmp)
        raise


def cached(request, build):
    """(value, True) from the cache for ``request`` (a tuple of plain values), else (build(), False)
    after storing it. Errors raised by ``build`` are not cached."""
    key = cache_key(*request)
    value = load(key)
    if value is not None:
        return value, True
    value = build()
    store(key, value)
    return value, False
