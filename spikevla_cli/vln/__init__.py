"""VLN-CE evaluation. Layers, imports pointing down only:

* ``benchmark``, ``plots``: load a benchmark and build its backend; figures (they know every backend).
* ``embedded/`` (procedural houses, simulators) and ``habitat/`` (habitat-lab adapter): the backends.
* ``dataset``, ``metrics``, ``evaluator``, ``frames``, ``actions``: the VLN-CE core, shared by all of them.

Nothing here imports ``stages/`` or ``models/``: the stage builds agents and locomotion controllers.
"""
