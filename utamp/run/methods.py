"""Planning methods as a registry: a name, the function that turns a scene into a
:class:`~utamp.execution.Solution`, and whether it can continue from an executed state.

``solve_scene(scene, method=...)`` dispatches here. A new method is one module (a function
``(scene, *, time_limit, progress, ...) -> Solution``) and one entry below; the CLI names
the same choices in ``utamp.cli.METHOD_CHOICES`` without importing this module (so that
``utamp --help`` starts light), and a test keeps the two equal.
"""

from __future__ import annotations

import inspect
from collections.abc import Callable
from dataclasses import dataclass

from ..baselines.agnostic import solve_agnostic
from ..execution import Solution
from ..execution import solve_scene as solve_utamp
from ..scene.model import Scene


@dataclass(frozen=True)
class Method:
    name: str
    solve: Callable[..., Solution]
    continues: bool          # continues from an executed state (the closed loop replans)
    summary: str


METHODS: dict[str, Method] = {m.name: m for m in (
    Method("utamp", solve_utamp, True,
           "the paper's method: one search over object-centric motion constraints"),
    Method("agnostic", solve_agnostic, False,
           "the constraint-agnostic baseline: plan without motion constraints, refine in "
           "the simulator"),
)}


def solve_scene(scene: Scene, *, method: str = "utamp", time_limit: float | None = None,
                progress: bool = False, **kwargs) -> Solution:
    """Plan ``scene`` with ``method`` (a key of :data:`METHODS`). ``kwargs`` go to the
    method: for "utamp" those of :func:`utamp.execution.solve_scene`. A method that does
    not continue from an executed state is refused any argument it does not take (the
    closed loop's continuation: goal atoms, hand, held object, ...) unless it is unset."""
    m = METHODS.get(method)
    if m is None:
        raise ValueError(f"unknown method {method!r}: choose one of {', '.join(METHODS)}")
    takes = inspect.signature(m.solve).parameters
    other = [k for k in kwargs if k not in takes]
    given = [k for k in other if kwargs[k] not in (None, ())]
    if given:
        raise ValueError(f"method={method!r} plans from the scene's own start only "
                         f"(given {', '.join(given)})")
    kwargs = {k: v for k, v in kwargs.items() if k in takes}
    return m.solve(scene, time_limit=time_limit, progress=progress, **kwargs)
