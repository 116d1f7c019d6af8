"""utamp.scene: the scene model, its TOML loader and validator, the shipped scenes."""

from __future__ import annotations

from importlib import resources
from pathlib import Path

from .load import SceneError, load_scene
from .model import Goal, Item, Scene, Task


def shipped_scenes() -> list[str]:
    """Names of the scenes that ship with utamp (``utamp solve NAME``)."""
    d = resources.files("utamp.scene").joinpath("scenes")
    return sorted(p.name[:-5] for p in d.iterdir() if p.name.endswith(".toml"))


def scene_path(name_or_path: str) -> Path:
    """A shipped scene's file by name, or the path itself when it is a file."""
    p = Path(name_or_path)
    try:
        if p.suffix == ".toml" or p.exists():
            return p
    except OSError as exc:         # a name too long for the file system, say
        raise SceneError(name_or_path, "", f"cannot read scene file: {exc.strerror}") from None
    if name_or_path in shipped_scenes():
        return Path(str(resources.files("utamp.scene").joinpath("scenes",
                                                                 f"{name_or_path}.toml")))
    raise SceneError(name_or_path, "", f"no such scene file, and no shipped scene of that "
                                       f"name (shipped: {', '.join(shipped_scenes())})")


__all__ = ["Goal", "Item", "Scene", "SceneError", "Task", "load_scene", "scene_path",
           "shipped_scenes"]
