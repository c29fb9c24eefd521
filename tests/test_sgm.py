"""Semi-global aggregation: the recurrence as Hirschmüller writes it, and what it buys."""
import numpy as np
import pytest

torch = pytest.importorskip("torch")

from tcsatmvs.engine.matching.sgm import _aggregate_columns, sgm, sgm_by_direction  # noqa: E402


def _reference_path(cost: np.ndarray, p1: float, p2: float) -> np.ndarray:
    """L_r along +columns by the textbook formula, pixel by pixel (K, H, W)."""
    K, H, W = cost.shape
    out = np.empty_like(cost)
    for y in range(H):
        out[:, y, 0] = cost[:, y, 0]
        for x in range(1, W):
            prev = out[:, y, x - 1]
            m = prev.min()
            for k in range(K):
                cands = [prev[k], m + p2]
                if k > 0:
                    cands.append(prev[k - 1] + p1)
                if k < K - 1:
                    cands.append(prev[k + 1] + p1)
                out[k, y, x] = cost[k, y, x] + min(cands) - m
    return out


def test_the_recurrence_is_hirschmullers():
    rng = np.random.default_rng(0)
    cost = rng.random((6, 3, 9)).astype(np.float32)
    got = _aggregate_columns(torch.as_tensor(cost), 0.1, 0.4, 0).numpy()
    np.testing.assert_allclose(got, _reference_path(cost, 0.1, 0.4), rtol=1e-5, atol=1e-6)


def test_a_noisy_surface_comes_back_smooth_and_its_step_stays():
    """A ramp with a step, its true plane's cost low but noisy: the aggregated argmin finds the
    true plane far more often than the raw one, and the step between the halves survives."""
    rng = np.random.default_rng(1)
    K, H, W = 16, 48, 64
    truth = np.tile(np.round(np.linspace(2, 6, W)).astype(int), (H, 1))
    truth[:, W // 2:] += 8
    cost = rng.random((K, H, W)).astype(np.float32)
    np.put_along_axis(cost, truth[None], (0.25 * rng.random((1, H, W))).astype(np.float32), 0)
    raw = cost.argmin(0)
    agg = sgm(torch.as_tensor(cost), 0.1, 0.6).argmin(0).numpy()
    assert (agg == truth).mean() > 0.85 > 0.3 > (raw == truth).mean()   # when written: 0.89, 0.24
    assert (agg[:, W // 2] - agg[:, W // 2 - 1] >= 7).mean() > 0.95


def test_the_directions_aggregated_together_are_those_one_by_one():
    """The six column scans and the two row scans batched (one Python loop each) give the values
    of the eight directions aggregated one after the other, to the bit, holes included."""
    g = torch.Generator().manual_seed(3)
    for shape in ((8, 40, 57), (4, 3, 5), (6, 33, 2)):
        cost = torch.rand(*shape, generator=g)
        cost[:, 1, 1] = float("nan")
        a, b = sgm(cost, 0.1, 0.6), sgm_by_direction(cost, 0.1, 0.6)
        assert torch.equal(torch.isnan(a), torch.isnan(b))
        assert torch.equal(torch.nan_to_num(a), torch.nan_to_num(b)), shape
