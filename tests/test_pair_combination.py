"""GCCC's combination of the views' NCC (engine/matching/sweep.py): the mean (SNCC) and the soft
one, where the view that sees the surface leads and one that does not (occluded) is outvoted."""
import numpy as np
import pytest
import torch

from tcsatmvs.engine.matching.sweep import sweep


class _Shift:
    """A warp that samples its source at (col + h, row): h pixels of parallax across the columns."""

    def __init__(self, rows: int, cols: int) -> None:
        self.r, self.c = torch.meshgrid(torch.arange(rows, dtype=torch.float32),
                                        torch.arange(cols, dtype=torch.float32), indexing="ij")

    def torch(self, h):
        return self.c[None] + h, self.r[None].expand_as(h)


def _scene(rows=40, cols=56, true_shift=2):
    rng = np.random.default_rng(3)
    ref = rng.normal(size=(rows, cols)).astype(np.float32)
    seen = np.roll(ref, true_shift, axis=1)          # sampled at col + 2 it is the reference
    occluded = rng.normal(size=(rows, cols)).astype(np.float32)  # sees something else
    heights = torch.arange(5, dtype=torch.float32)[:, None, None].expand(5, rows, cols).contiguous()
    return torch.from_numpy(ref), [torch.from_numpy(seen), torch.from_numpy(occluded)], heights


def test_the_soft_combination_follows_the_view_that_sees():
    ref, sources, heights = _scene()
    warps = [_Shift(*ref.shape)] * 2
    inner = (slice(5, -5), slice(5, -8))
    mean = sweep(ref, sources, warps, heights, 5)
    soft = sweep(ref, sources, warps, heights, 5, combine="soft")
    # both peak at the true parallax; the mean is pulled half-way to the occluded view's NCC, the soft one is not
    assert (mean.argmax(0)[inner] == 2).float().mean() > 0.95 and (soft.argmax(0)[inner] == 2).float().mean() > 0.95
    assert 0.35 < float(mean[2][inner].median()) < 0.65
    assert float(soft[2][inner].median()) > 0.95
    # the margin of the true height over the others grows
    others = torch.cat([soft[:2], soft[3:]]).max(0).values
    others_mean = torch.cat([mean[:2], mean[3:]]).max(0).values
    assert float((soft[2] - others)[inner].median()) > float((mean[2] - others_mean)[inner].median())


def test_one_view_or_agreeing_views_give_the_mean():
    ref, sources, heights = _scene()
    warps = [_Shift(*ref.shape)]
    one_mean = sweep(ref, sources[:1], warps, heights, 5)
    torch.testing.assert_close(sweep(ref, sources[:1], warps, heights, 5, combine="soft"), one_mean)
    twice = sweep(ref, [sources[0], sources[0]], warps * 2, heights, 5, combine="soft")
    torch.testing.assert_close(twice, one_mean, atol=1e-5, rtol=0)
    # nothing sees a hypothesis: −1 either way
    far = heights + 1000.0
    assert float(sweep(ref, sources, warps * 2, far, 5, combine="soft").max()) == -1.0
    with pytest.raises(ValueError, match="one of mean, soft; got 'max'"):
        sweep(ref, sources, warps * 2, heights, 5, combine="max")


def test_gccc_names_a_bad_combination():
    from tcsatmvs.engine.matching import GCCCParams
    from tcsatmvs.engine.matching.gccc import gccc_height_map

    assert GCCCParams().pair_combination is None  # GCCC's own heights: the mean (SNCC)
    with pytest.raises(ValueError, match="pair_combination must be one of mean, soft; got 'best'"):
        gccc_height_map(np.zeros((8, 8), np.float32), None, [], [], (0.0, 10.0), GCCCParams(pair_combination="best"))


def test_gccc_keeps_the_mean_and_proposals_combine_softly():
    """Unset, a proposal's views are combined softly; a run that sets a combination keeps it in
    its proposals."""
    from tcsatmvs.engine.matching import GCCCParams
    from tcsatmvs.engine.pipeline.proposals import proposal_params

    assert proposal_params().pair_combination == "soft"
    assert proposal_params(GCCCParams(pair_combination="mean")).pair_combination == "mean"
    assert proposal_params(GCCCParams(pair_combination="soft")).pair_combination == "soft"
