"""The geometry's one error type: a value that cannot describe a real box or pose."""

from __future__ import annotations


class GeometryError(ValueError):
    """Bad geometric input (size <= 0, NaN, unknown part, non-rotation matrix, ...)."""
