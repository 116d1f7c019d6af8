"""utamp: unified task and motion planning with object-centric abstractions.

The classical planner lives in :mod:`utamp.search`; geometry in :mod:`utamp.geometry`; the
scene pipeline's entry points are here: ``utamp.load_scene(path)``, ``utamp.open_scene(name)``,
``utamp.solve_scene(scene, method=...)`` and ``utamp.execute(scene, solution, ...)``. They
are imported on first use, so ``import utamp`` costs nothing.
"""

__version__ = "0.1.0"

_LAZY = {"load_scene": "utamp.scene", "open_scene": "utamp.scene",
         "solve_scene": "utamp.run", "execute": "utamp.run"}

__all__ = ["__version__", *_LAZY]


def __getattr__(name: str):
    if name in _LAZY:
        import importlib
        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module 'utamp' has no attribute {name!r}")
