"""mlei.MapElites: MAP-Elites as ask/tell, for a simulator written in Python."""
from __future__ import annotations

import os
import time
from typing import Callable

from . import _mlei


class MapElites(_mlei.MapElites):
    """MAP-Elites over an mlei.Archive (grid or CVT), as ask/tell (the pyribs scheduler shape).

        me = mlei.MapElites(mlei.Archive.grid(bins=[50, 50], genome_size=5), seed=1)
        genomes = me.ask()                       # (n, genome_size), genes in [0, 1]
        me.tell(genomes, rewards, descriptors)   # (n,), (n, dims); alive=(n,) bools optional

    The first batch has `initial` random genomes, the later ones `batch` offspring from the
    emitters: by default mutants of uniformly chosen elites (mutation "grid", the paper's code, or
    "polynomial"); emitters="iso-line", "cma-me:15", "cma-mae:15" or a list of dicts such as
    [{"kind": "cma-mae", "count": 15, "sigma0": 0.05}] give the modern operators (docs/map-elites.md).
    CMA-MAE's archive_learning_rate defaults to 0.01, with threshold_min (the threshold of an
    empty cell) a lower bound of the reward. A run depends only on its
    seed and options. Alive results with a NaN reward or descriptor are counted as failed, dead
    ones (alive=False) are counted, neither enters the archive. me.save(path) writes a checkpoint;
    MapElites.load(path) continues it.
    """

    def run(self, evaluate: Callable, evaluations: int, checkpoint: str | os.PathLike | None = None,
            checkpoint_every: int = 10):
        """ask / evaluate(genomes) -> (rewards, descriptors[, alive]) / tell until `evaluations`
        results were told (counting those of a loaded checkpoint); a checkpoint every
        `checkpoint_every` batches and at the end. Ctrl-C stops between batches, after a checkpoint."""
        start = time.monotonic()
        done = self.counters["evaluations"]
        try:
            while done < evaluations:
                genomes = self.ask(max_size=evaluations - done)
                out = evaluate(genomes)
                if not isinstance(out, tuple) or len(out) not in (2, 3):
                    raise ValueError("run: evaluate must return (rewards, descriptors) or (rewards, descriptors, alive)")
                self.tell(genomes, *out)
                done = self.counters["evaluations"]
                if checkpoint is not None and self.batches % checkpoint_every == 0:
                    self.save(checkpoint, elapsed_seconds=time.monotonic() - start)
        finally:
            if checkpoint is not None and not self.pending:
                self.save(checkpoint, elapsed_seconds=time.monotonic() - start)
        return self.archive

    @classmethod
    def load(cls, path: str | os.PathLike, task: str = "") -> "MapElites":
        """Continues the run saved in a checkpoint (refused if it is of another task, when given)."""
        return cls(checkpoint=path, task=task)
