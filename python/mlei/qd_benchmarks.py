"""mlei.qd_benchmarks: the standard quality-diversity benchmarks, for mlei.MapElites.

    task = mlei.qd_benchmarks.LinearProjection("sphere")   # 100-D, 100 x 100 cells
    sigma = 0.5 / task.genome_scale                         # pyribs' sigma 0.5, in genome units
    me = mlei.MapElites(task.archive(), seed=1, initial=0, batch=540,
                        emitters=[{"kind": "cma-mae", "count": 15, "sigma0": sigma}])
    me.run(task.evaluate, 540_000)
"""
from __future__ import annotations

from ._mlei.qd_benchmarks import LinearProjection

__all__ = ["LinearProjection"]
