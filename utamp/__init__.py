"""utamp: unified task and motion planning with object-centric abstractions.

The classical planner lives in :mod:`utamp.search`; geometry in :mod:`utamp.geometry`.
"""

__version__ = "0.1.0"
