"""mlei.arm: the planar arm of the paper's first experiment, and the arm repertoire task of MAP-Elites."""
from __future__ import annotations

from ._mlei.arm import ArmRepertoire, PlanarArm, bo_options, paper_prior_targets

__all__ = ["ArmRepertoire", "PlanarArm", "bo_options", "paper_prior_targets"]
