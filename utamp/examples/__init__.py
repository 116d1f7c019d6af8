"""utamp.examples: classic planning domains (blocksworld, gripper, logistics, visitall) with
seeded problem generators, for tests, benchmarks and ``utamp demo``. Not part of the planner:
:mod:`utamp.search` knows nothing of them."""
