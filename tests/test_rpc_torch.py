"""The same RPC code on torch tensors: values, gradients, CUDA."""
import numpy as np
import pytest
from helpers import image_grid, synthetic_rpc

torch = pytest.importorskip("torch")


def test_torch_project_and_localize_match_numpy():
    _, rpc = synthetic_rpc()
    c, r, h = image_grid(rpc, n=25)
    lon, lat = rpc.localize(c, r, h)
    tl, ta = rpc.localize(torch.from_numpy(c), torch.from_numpy(r), torch.from_numpy(h))
    assert isinstance(tl, torch.Tensor) and tl.dtype == torch.float64
    np.testing.assert_allclose(tl.numpy(), lon, rtol=0, atol=1e-11)
    np.testing.assert_allclose(ta.numpy(), lat, rtol=0, atol=1e-11)
    col, row = rpc.project(lon, lat, h)
    tc, tr = rpc.project(torch.from_numpy(lon), torch.from_numpy(lat), torch.from_numpy(h))
    np.testing.assert_allclose(tc.numpy(), col, rtol=0, atol=1e-9)
    np.testing.assert_allclose(tr.numpy(), row, rtol=0, atol=1e-9)


def test_torch_project_broadcast_with_numpy_scalar():
    _, rpc = synthetic_rpc()
    lon = torch.full((2, 3), rpc.long_off, dtype=torch.float64)
    col, row = rpc.project(lon, rpc.lat_off, 100.0)
    assert col.shape == (2, 3)


def test_gradients_are_analytic():
    _, rpc = synthetic_rpc()
    lon, lat = rpc.localize(np.array([300.0, 800.0]), np.array([200.0, 700.0]), 400.0)
    args = tuple(torch.tensor(v, dtype=torch.float64, requires_grad=True)
                 for v in (lon, lat, np.array([400.0, 410.0])))
    assert torch.autograd.gradcheck(lambda *a: rpc.project(*a), args, eps=1e-7, atol=1e-4)
    pix = tuple(torch.tensor(v, dtype=torch.float64, requires_grad=True)
                for v in (np.array([300.0, 800.0]), np.array([200.0, 700.0]), np.array([400.0, 410.0])))
    assert torch.autograd.gradcheck(lambda *a: rpc.localize(*a), pix, eps=1e-3, atol=1e-7)


@pytest.mark.skipif(not torch.cuda.is_available(), reason="no CUDA device on this machine")
def test_cuda_matches_cpu():
    _, rpc = synthetic_rpc()
    c, r, h = image_grid(rpc, n=25)
    lon, lat = rpc.localize(c, r, h)
    dev = [torch.from_numpy(v).cuda() for v in (c, r, h)]
    tl, ta = rpc.localize(*dev)
    assert tl.is_cuda
    np.testing.assert_allclose(tl.cpu().numpy(), lon, rtol=0, atol=1e-11)
    col, row = rpc.project(*(torch.from_numpy(v).cuda() for v in (lon, lat, h)))
    np.testing.assert_allclose(col.cpu().numpy(), c, rtol=0, atol=1e-6)
