"""Moved to :mod:`utamp.examples.classic` (the planner holds no example domains); this name
stays importable."""

from ..examples.classic import (
    GENERATORS,
    blocksworld,
    domain_text,
    example,
    gripper,
    logistics,
    visitall,
)

__all__ = ["GENERATORS", "blocksworld", "domain_text", "example", "gripper", "logistics",
           "visitall"]
