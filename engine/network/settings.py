"""The network's inference settings as one frozen object, beside GCCC's :class:`..matching.GCCCParams`.

Read without torch. Why each default is what it is: ``docs/network.md`` (the selection scene,
seed 1910, which no training or test uses).
"""
from __future__ import annotations

import dataclasses
import numbers
from typing import Optional

from ..errors import PipelineError

#: where stage 2's centres may come from besides stage 1
PROPOSALS = (None, "gccc")


@dataclasses.dataclass(frozen=True)
class NetworkSettings:
    """How the TC-SatMVS network matches a tile.

    Attributes:
        min_confidence: probability mass near the estimate (in [0, 1]) below which a pixel has no
            height: the fusion's photometric threshold for the network's maps.
        stage2_planes: planes sampling the stage-2 range at inference (the network is trained with
            the paper's 8; None = the weights' configuration).
        local_expectation: the stage-2 height from the planes within this many of the most
            probable one (None = Eq. 7, the expectation over all planes, as trained).
        probe_range: search the heights a reduced-resolution GCCC finds in the tile
            (:mod:`..pipeline.height_probe`) instead of a much wider given range: the network is
            trained on its scenes' ranges.
        proposal: None (the paper's two stages) or "gccc": the classical matcher's heights of the
            tile are stage 2's centres where it finds one (the network refines them within the
            narrowest range it is trained on), stage 1's elsewhere.
        proposal_weight: in [0, 1], the proposal's share of the height where the network refines
            one: h = w · h_proposal + (1 − w) · h_network (0 = the network's alone). The two
            estimates' errors are partly independent (GCCC's follow its correlation window, the
            network's its learned features), so their mean is less noisy than either.
        network_weight: with a proposal, the share of a third estimate, the plain network's (the
            shipped two-stage weights, searching the same range without the proposal):
            h = w · h_proposal + w_n · h_plain + (1 − w − w_n) · h_network, the weights
            renormalized over the estimates a pixel has (the network's always; 0 = none).
        network_from_gsd_m: the third estimate only for reference windows of at least this
            ground sampling distance (m, at the window's centre); None = at every GSD.
    """

    min_confidence: float = 0.3
    stage2_planes: Optional[int] = 16
    local_expectation: Optional[int] = None
    probe_range: bool = True
    proposal: Optional[str] = None
    proposal_weight: float = 0.0
    network_weight: float = 0.0
    network_from_gsd_m: Optional[float] = None

    def __post_init__(self) -> None:
        if self.network_from_gsd_m is not None and not (isinstance(self.network_from_gsd_m, numbers.Real)
                                                        and self.network_from_gsd_m >= 0):
            raise PipelineError(f"network_from_gsd_m must be None or a number of metres ≥ 0, "
                                f"got {self.network_from_gsd_m!r}")
        if not (isinstance(self.min_confidence, numbers.Real) and 0.0 <= self.min_confidence <= 1.0):
            raise PipelineError(f"min_confidence must lie in [0, 1], got {self.min_confidence!r}")
        if not (isinstance(self.proposal_weight, numbers.Real) and 0.0 <= self.proposal_weight <= 1.0):
            raise PipelineError(f"proposal_weight must lie in [0, 1], got {self.proposal_weight!r}")
        if not (isinstance(self.network_weight, numbers.Real) and 0.0 <= self.network_weight <= 1.0
                and self.proposal_weight + self.network_weight <= 1.0 + 1e-9):
            raise PipelineError(f"network_weight must lie in [0, 1 − proposal_weight], got {self.network_weight!r}")
        if (self.proposal_weight or self.network_weight) and self.proposal is None:
            raise PipelineError("proposal_weight (or network_weight) needs a proposal (proposal='gccc')")
        if self.proposal not in PROPOSALS:
            raise PipelineError(f"proposal must be one of {', '.join(map(str, PROPOSALS))}; got {self.proposal!r}")
        for name, lowest in (("stage2_planes", 2), ("local_expectation", 0)):
            value = getattr(self, name)
            if value is not None and (isinstance(value, bool) or not isinstance(value, numbers.Integral)
                                      or value < lowest):
                raise PipelineError(f"{name} must be None or a whole number ≥ {lowest}, got {value!r}")
