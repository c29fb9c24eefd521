"""The RPC camera model: projection, localization, fitting, crop and scale.

Conventions (stated once, used everywhere):

* image coordinates are RPC native: ``col`` is the sample (x, to the right),
  ``row`` the line (y, down), and (0, 0) is the *centre* of the top-left pixel.
  GDAL's RPC transformer reports (0, 0) at the pixel's corner, i.e. RPC + 0.5;
* ground coordinates are WGS84 longitude, latitude (degrees) and ellipsoidal
  height (metres); all arithmetic is float64.

Every method accepts numpy arrays (any broadcastable shapes) and torch
tensors (CPU or CUDA, differentiable); the polynomial code is shared
(:mod:`.polynomial`).
"""
from __future__ import annotations

import copy
import dataclasses
import threading
import warnings
from typing import Any, Optional, Sequence

import numpy as np

from ..errors import RPCError
from . import fit as _fit
from .keys import COEF_KEYS, ERROR_KEYS, FLOAT_KEYS, IMAGE_SIZE, INVERSE_COEFF, SOURCE
from .polynomial import D_L, D_P, coefficient_matrix, is_torch, monomials

#: points per numpy batch: keeps the (20, n) monomial block in cache
CHUNK = 16384
#: Newton stopping threshold on the image residual, pixels
LOCALIZE_TOLERANCE_PX = 1e-9
LOCALIZE_MAX_ITERATIONS = 30
#: a Newton step longer than this (normalised units) is shortened to it: far outside the
#: normalised domain the cubic's Jacobian misleads, and a full step would diverge
MAX_STEP = 0.5
#: the fitted inverse's ground points: Newton from the scene centre to this residual (pixels)
FIT_GRID_TOLERANCE_PX = 1e-6
FIT_GRID_MAX_ITERATIONS = 60


#: serializes the fit of a model's inverse (:meth:`RPCModel.fitted_inverse`) between threads; re-entrant
_FIT_LOCK = threading.RLock()

@dataclasses.dataclass
class InverseRPC:
    """Image-to-ground rational polynomials (as in DIMAP and WHU-TLC files).

    The monomials take L = normalised col, P = normalised row, H = normalised
    height (DIMAP convention); the outputs are normalised longitude and latitude.
    Attributes ``coefs``: (4, 20) rows lon_num, lon_den, lat_num, lat_den.
    """

    coefs: np.ndarray
    samp_off: float
    samp_scale: float
    line_off: float
    line_scale: float
    height_off: float
    height_scale: float
    long_off: float
    long_scale: float
    lat_off: float
    lat_scale: float

    def evaluate_normalized(self, col: Any, row: Any, h: Any) -> tuple[Any, Any]:
        """Longitude, latitude of flat image points, *un*-normalised (degrees)."""
        x = (col - self.samp_off) / self.samp_scale
        y = (row - self.line_off) / self.line_scale
        z = (h - self.height_off) / self.height_scale
        v = coefficient_matrix(self.coefs, x) @ monomials(x, y, z)
        lon = v[0] / v[1] * self.long_scale + self.long_off
        lat = v[2] / v[3] * self.lat_scale + self.lat_off
        return lon, lat

    def shifted(self, dcol: float, drow: float) -> "InverseRPC":
        return dataclasses.replace(
            self, samp_off=self.samp_off - dcol, line_off=self.line_off - drow
        )

    def scaled(self, f: float) -> "InverseRPC":
        return dataclasses.replace(
            self,
            samp_off=f * self.samp_off + 0.5 * f - 0.5,
            samp_scale=f * self.samp_scale,
            line_off=f * self.line_off + 0.5 * f - 0.5,
            line_scale=f * self.line_scale,
        )


@dataclasses.dataclass
class FitReport:
    """Residuals of :meth:`RPCModel.fit`, in pixels (RPC minus given image points)."""

    n_points: int
    rms_col: float
    rms_row: float
    max_col: float
    max_row: float
    rms: float
    max: float
    inverse_rms_m: Optional[float] = None

    def as_dict(self) -> dict:
        return dataclasses.asdict(self)


def _as_float(x: Any) -> Any:
    if is_torch(x):
        import torch

        return x if x.dtype == torch.float64 else x.to(torch.float64)
    return np.asarray(x, dtype=np.float64)


def _broadcast(*xs: Any) -> list:
    xs = [_as_float(x) for x in xs]
    if any(is_torch(x) for x in xs):
        import torch

        ref = next(x for x in xs if is_torch(x))
        xs = [x if is_torch(x) else torch.as_tensor(x, device=ref.device) for x in xs]
        return list(torch.broadcast_tensors(*xs))
    return list(np.broadcast_arrays(*xs))


class RPCModel:
    """A rational polynomial camera (RPC00B) with optional inverse polynomials.

    Attributes are named after the standard: ``line_off``, ``samp_scale``, ...;
    ``line_num`` etc. are (20,) float64 coefficient vectors in RPC00B order
    (1, L, P, H, LP, LH, PH, L², P², H², PLH, L³, LP², LH², L²P, P³, PH², L²H,
    P²H, H³ with L = longitude, P = latitude, H = height, all normalised).
    ``image_size`` is (width, height) in pixels when known.
    """

    def __init__(
        self,
        *,
        line_off: float,
        samp_off: float,
        lat_off: float,
        long_off: float,
        height_off: float,
        line_scale: float,
        samp_scale: float,
        lat_scale: float,
        long_scale: float,
        height_scale: float,
        line_num: Sequence[float],
        line_den: Sequence[float],
        samp_num: Sequence[float],
        samp_den: Sequence[float],
        inverse: Optional[InverseRPC] = None,
        image_size: Optional[tuple[int, int]] = None,
        err_bias: Optional[float] = None,
        err_rand: Optional[float] = None,
        source: str = "<RPC>",
    ) -> None:
        self.source = source
        values = dict(
            LINE_OFF=line_off, SAMP_OFF=samp_off, LAT_OFF=lat_off, LONG_OFF=long_off,
            HEIGHT_OFF=height_off, LINE_SCALE=line_scale, SAMP_SCALE=samp_scale,
            LAT_SCALE=lat_scale, LONG_SCALE=long_scale, HEIGHT_SCALE=height_scale,
        )
        for key, value in values.items():
            try:
                value = float(value)
            except (TypeError, ValueError) as exc:
                raise RPCError(f"{source}: {key} is not a number ({value!r})") from exc
            if not np.isfinite(value):
                raise RPCError(f"{source}: {key} is not finite ({value})")
            if key.endswith("SCALE") and value == 0.0:
                raise RPCError(f"{source}: {key} is zero")
            setattr(self, key.lower(), value)
        coefs = []
        for key, vec in zip(COEF_KEYS, (line_num, line_den, samp_num, samp_den)):
            try:
                arr = np.asarray(vec, dtype=np.float64).reshape(-1)
            except (TypeError, ValueError) as exc:
                raise RPCError(f"{source}: {key} has a value that is not a number") from exc
            if arr.size != 20:
                raise RPCError(f"{source}: {key} has {arr.size} coefficients, expected 20")
            if not np.all(np.isfinite(arr)):
                raise RPCError(f"{source}: {key} has a non-finite coefficient")
            coefs.append(arr.copy())
        # GDAL reads a coefficient list of the wrong length as 20 zeros: an all-zero polynomial
        # (or a denominator without its constant term, 1 in every delivered RPC00B) would project
        # every ground point to one place, and the views would seem not to overlap
        for key, arr in zip(COEF_KEYS, coefs):
            if not np.any(arr):
                raise RPCError(f"{source}: {key} is identically zero (a malformed coefficient list: "
                               "GDAL reads one of the wrong length as zeros)")
        for key, arr in (("LINE_DEN_COEFF", coefs[1]), ("SAMP_DEN_COEFF", coefs[3])):
            if arr[0] == 0.0:
                raise RPCError(f"{source}: {key} has a zero constant term (it is 1 in an RPC00B model)")
        self.line_num, self.line_den, self.samp_num, self.samp_den = coefs
        self.inverse = inverse
        self.image_size = None if image_size is None else (int(image_size[0]), int(image_size[1]))
        self.err_bias = err_bias
        self.err_rand = err_rand
        self._fitted_inverse: Optional[InverseRPC] = None
        self._fitted_inverse_done = False
        self.fit_report: Optional[FitReport] = None
        self._update_matrices()

    # ------------------------------------------------------------------ basics
    def _update_matrices(self) -> None:
        # forward rows: samp_num, samp_den, line_num, line_den  (col first)
        c = np.stack([self.samp_num, self.samp_den, self.line_num, self.line_den])
        self._forward = np.ascontiguousarray(c)
        # values and partial derivatives in one product: d/dL (c·m) = (D_L c)·m
        self._jacobian = np.ascontiguousarray(np.concatenate([c, c @ D_L.T, c @ D_P.T]))

    def copy(self) -> "RPCModel":
        return copy.deepcopy(self)

    @property
    def height_range(self) -> tuple[float, float]:
        """(min, max) height of validity in metres: HEIGHT_OFF ± HEIGHT_SCALE."""
        return (self.height_off - abs(self.height_scale), self.height_off + abs(self.height_scale))

    def __repr__(self) -> str:
        size = f", image_size={self.image_size}" if self.image_size else ""
        return (
            f"RPCModel(source={self.source!r}, lon={self.long_off:.6f}±{self.long_scale:.6f}, "
            f"lat={self.lat_off:.6f}±{self.lat_scale:.6f}, h={self.height_off:.1f}±"
            f"{self.height_scale:.1f}{size}, inverse={'yes' if self.inverse else 'no'})"
        )

    # -------------------------------------------------------------- projection
    def project(self, lon: Any, lat: Any, h: Any) -> tuple[Any, Any]:
        """Ground to image.

        Args:
            lon, lat: degrees (WGS84); h: ellipsoidal height, metres. Numpy
                arrays or torch tensors of broadcastable shapes.
        Returns:
            (col, row): float64 pixels, RPC convention ((0, 0) = centre of the
            top-left pixel), of the broadcast shape.
        """
        lon, lat, h = _broadcast(lon, lat, h)
        shape = lon.shape
        l = ((lon - self.long_off) / self.long_scale).reshape(-1)
        p = ((lat - self.lat_off) / self.lat_scale).reshape(-1)
        z = ((h - self.height_off) / self.height_scale).reshape(-1)
        if is_torch(l):
            v = coefficient_matrix(self._forward, l) @ monomials(l, p, z)
            col, row = v[0] / v[1], v[2] / v[3]
        else:
            col = np.empty_like(l)
            row = np.empty_like(l)
            for s in range(0, l.shape[0], CHUNK):
                e = s + CHUNK
                v = self._forward @ monomials(l[s:e], p[s:e], z[s:e])
                np.divide(v[0], v[1], out=col[s:e])
                np.divide(v[2], v[3], out=row[s:e])
        col = col * self.samp_scale + self.samp_off
        row = row * self.line_scale + self.line_off
        return col.reshape(shape), row.reshape(shape)

    # ------------------------------------------------------------ localization
    def localize(
        self,
        col: Any,
        row: Any,
        h: Any,
        tolerance_px: float = LOCALIZE_TOLERANCE_PX,
        max_iterations: int = LOCALIZE_MAX_ITERATIONS,
    ) -> tuple[Any, Any]:
        """Image (plus height) to ground, by Newton's method on the forward model.

        Started from the inverse polynomials (read from the file, or fitted to
        the forward model once, lazily), iterated with the analytic 2 x 2
        Jacobian until the reprojection residual is below ``tolerance_px``.

        Args:
            col, row: pixels, RPC convention ((0, 0) = centre of the top-left
                pixel); h: ellipsoidal height in metres. Broadcastable numpy
                arrays or torch tensors.
        Returns:
            (lon, lat) in degrees, float64, of the broadcast shape. Points that
            do not converge are NaN (with a ``RuntimeWarning``).
        """
        col, row, h = _broadcast(col, row, h)
        shape = col.shape
        c, r, z = col.reshape(-1), row.reshape(-1), h.reshape(-1)
        if is_torch(c):
            lon, lat = self._localize_torch(c, r, z, tolerance_px, max_iterations)
        else:
            lon = np.empty_like(c)
            lat = np.empty_like(c)
            failed = 0
            for s in range(0, c.shape[0], CHUNK):
                e = s + CHUNK
                lon[s:e], lat[s:e], bad = self._localize_numpy(
                    c[s:e], r[s:e], z[s:e], tolerance_px, max_iterations
                )
                failed += bad
            if failed:
                warnings.warn(
                    f"{self.source}: localization did not converge for {failed} point(s); "
                    "they are NaN",
                    RuntimeWarning,
                    stacklevel=2,
                )
        return lon.reshape(shape), lat.reshape(shape)

    def _initial_guess(self, c: Any, r: Any, z: Any) -> tuple[Any, Any]:
        """Normalised (L, P) start for Newton from the inverse polynomials."""
        inverse = self.inverse or self.fitted_inverse()
        if inverse is None:
            zero = c * 0.0
            return zero, zero
        lon, lat = inverse.evaluate_normalized(c, r, z)
        return (lon - self.long_off) / self.long_scale, (lat - self.lat_off) / self.lat_scale

    def _newton_terms(self, l: Any, p: Any, z: Any, x: Any, y: Any, jac: Any):
        """Residual (normalised image units) and the Newton step at (l, p)."""
        v = jac @ monomials(l, p, z)
        sn, sd, ln, ld = v[0], v[1], v[2], v[3]
        fs, fl = sn / sd, ln / ld
        # quotient rule: d(n/d) = (n' d - n d') / d²
        a = (v[4] - fs * v[5]) / sd   # d fs / dL
        b = (v[8] - fs * v[9]) / sd   # d fs / dP
        cc = (v[6] - fl * v[7]) / ld  # d fl / dL
        d = (v[10] - fl * v[11]) / ld  # d fl / dP
        rs, rl = fs - x, fl - y
        det = a * d - b * cc
        dl = -(d * rs - b * rl) / det
        dp = -(a * rl - cc * rs) / det
        return rs, rl, dl, dp

    def _newton_numpy(self, l, p, zn, x, y, active, tol: float, max_iter: int) -> np.ndarray:
        """Newton iterations in place on the normalised ground (l, p) of the points ``active``
        (indices) until their image residual is below ``tol`` pixels; returns the bool mask of
        the converged points. Only the points not yet converged are evaluated each step."""
        converged = np.zeros(x.shape, dtype=bool)
        for _ in range(max_iter):
            if active.size == 0:
                break
            rs, rl, dl, dp = self._newton_terms(
                l[active], p[active], zn[active], x[active], y[active], self._jacobian
            )
            err = np.hypot(rs * self.samp_scale, rl * self.line_scale)
            done = err < tol
            converged[active[done]] = True
            step_ok = ~done & np.isfinite(dl) & np.isfinite(dp)
            norm = np.hypot(dl, dp)
            damp = np.where(norm > MAX_STEP, MAX_STEP / np.maximum(norm, 1e-300), 1.0)
            idx = active[step_ok]
            l[idx] += (dl * damp)[step_ok]
            p[idx] += (dp * damp)[step_ok]
            active = idx
        return converged

    def _localize_numpy(self, c, r, z, tol, max_iter):
        x = (c - self.samp_off) / self.samp_scale
        y = (r - self.line_off) / self.line_scale
        zn = (z - self.height_off) / self.height_scale
        l, p = self._initial_guess(c, r, z)
        l = np.array(l, dtype=np.float64)
        p = np.array(p, dtype=np.float64)
        finite = np.isfinite(x) & np.isfinite(y) & np.isfinite(zn)
        active = np.flatnonzero(finite)
        # a bad start (non-finite inverse value) restarts from the scene centre
        bad_start = ~(np.isfinite(l[active]) & np.isfinite(p[active]))
        l[active[bad_start]] = 0.0
        p[active[bad_start]] = 0.0
        converged = self._newton_numpy(l, p, zn, x, y, active, tol, max_iter)
        lon = np.where(converged, l * self.long_scale + self.long_off, np.nan)
        lat = np.where(converged, p * self.lat_scale + self.lat_off, np.nan)
        return lon, lat, int(np.count_nonzero(finite & ~converged))

    def _localize_torch(self, c, r, z, tol, max_iter):
        import torch

        jac = coefficient_matrix(self._jacobian, c)
        x = (c - self.samp_off) / self.samp_scale
        y = (r - self.line_off) / self.line_scale
        zn = (z - self.height_off) / self.height_scale
        with torch.no_grad():
            xd, yd, zd = x.detach(), y.detach(), zn.detach()
            l, p = self._initial_guess(c.detach(), r.detach(), z.detach())
            start_ok = torch.isfinite(l) & torch.isfinite(p)
            l = torch.where(start_ok, l, torch.zeros_like(l))
            p = torch.where(start_ok, p, torch.zeros_like(p))
            finite = torch.isfinite(xd) & torch.isfinite(yd) & torch.isfinite(zd)
            converged = torch.zeros_like(finite)
            for _ in range(max_iter):
                rs, rl, dl, dp = self._newton_terms(l, p, zd, xd, yd, jac)
                err = torch.hypot(rs * self.samp_scale, rl * self.line_scale)
                converged = converged | (err < tol)
                todo = finite & ~converged & torch.isfinite(dl) & torch.isfinite(dp)
                if not bool(todo.any()):
                    break
                norm = torch.hypot(dl, dp)
                damp = torch.where(norm > MAX_STEP, MAX_STEP / norm.clamp_min(1e-300), torch.ones_like(norm))
                l = torch.where(todo, l + dl * damp, l)
                p = torch.where(todo, p + dp * damp, p)
        # one Newton step with autograd on: zero change in value at the solution,
        # exact first derivatives (implicit function theorem)
        if x.requires_grad or y.requires_grad or zn.requires_grad:
            _, _, dl, dp = self._newton_terms(l, p, zn, x, y, jac)
            l, p = l + dl, p + dp
        nan = torch.full_like(l, float("nan"))
        lon = torch.where(converged, l * self.long_scale + self.long_off, nan)
        lat = torch.where(converged, p * self.lat_scale + self.lat_off, nan)
        failed = int((finite & ~converged).sum())
        if failed:
            warnings.warn(
                f"{self.source}: localization did not converge for {failed} point(s); they are NaN",
                RuntimeWarning,
                stacklevel=3,
            )
        return lon, lat

    # ------------------------------------------------------- inverse polynomial
    def image_domain(self) -> tuple[float, float, float, float]:
        """(col_min, col_max, row_min, row_max) of the image, RPC convention pixel centres.

        From ``image_size`` when known, else the RPC's nominal OFF ± SCALE.
        """
        if self.image_size:
            w, hgt = self.image_size
            return 0.0, w - 1.0, 0.0, hgt - 1.0
        return (
            self.samp_off - abs(self.samp_scale), self.samp_off + abs(self.samp_scale),
            self.line_off - abs(self.line_scale), self.line_off + abs(self.line_scale),
        )

    def _virtual_grid(self, n_xy: int = 21, n_h: int = 7, margin: float = 0.1):
        """Image grid (cols, rows, heights) over the image domain and the height range."""
        c0, c1, r0, r1 = self.image_domain()
        mc, mr = margin * (c1 - c0), margin * (r1 - r0)
        cols = np.linspace(c0 - mc, c1 + mc, n_xy)
        rows = np.linspace(r0 - mr, r1 + mr, n_xy)
        hs = np.linspace(*self.height_range, n_h)
        return [a.reshape(-1) for a in np.meshgrid(cols, rows, hs, indexing="ij")]

    def fitted_inverse(self) -> Optional[InverseRPC]:
        """Inverse polynomials fitted to this forward model (cached), or None.

        The fit uses ground points found by Newton iterations from the scene
        centre on a 21 x 21 x 7 grid over the image domain (10% margin) and
        the height range; its own normalisation is centred on that domain,
        which keeps the fit well conditioned also for crops whose pixels lie
        far from LINE_OFF / SAMP_OFF.
        """
        with _FIT_LOCK:  # threads of one process (tiles, fusion blocks) fit it once; the others wait
            if self._fitted_inverse_done:
                return self._fitted_inverse
            self._fitted_inverse_done = True  # the fit's own Newton start does not recurse into it
            return self._fit_inverse()

    def _fit_inverse(self) -> Optional[InverseRPC]:
        c, r, z = self._virtual_grid()
        x = (c - self.samp_off) / self.samp_scale
        y = (r - self.line_off) / self.line_scale
        zn = (z - self.height_off) / self.height_scale
        l = np.zeros_like(x)
        p = np.zeros_like(x)
        ok = self._newton_numpy(l, p, zn, x, y, np.arange(x.size), FIT_GRID_TOLERANCE_PX,
                                FIT_GRID_MAX_ITERATIONS)
        if ok.sum() < 100:
            return None
        lon = l[ok] * self.long_scale + self.long_off
        lat = p[ok] * self.lat_scale + self.lat_off
        self._fitted_inverse = fit_inverse(c[ok], r[ok], z[ok], lon, lat)
        return self._fitted_inverse

    def with_inverse(self, same_normalization: bool = True) -> "RPCModel":
        """A copy carrying inverse polynomials (fitted if absent).

        ``same_normalization`` forces the inverse to use this model's offsets
        and scales, as single-normalisation formats (WHU-TLC ``.rpc``) need.
        """
        out = self.copy()
        if out.inverse is not None and not same_normalization:
            return out
        if out.inverse is not None and _same_norm(out.inverse, out):
            return out
        c, r, z = self._virtual_grid(margin=0.0)
        lon, lat = self.localize(c, r, z)
        ok = np.isfinite(lon) & np.isfinite(lat)
        norm = dict(
            samp_off=self.samp_off, samp_scale=self.samp_scale,
            line_off=self.line_off, line_scale=self.line_scale,
            height_off=self.height_off, height_scale=self.height_scale,
            long_off=self.long_off, long_scale=self.long_scale,
            lat_off=self.lat_off, lat_scale=self.lat_scale,
        ) if same_normalization else None
        out.inverse = fit_inverse(c[ok], r[ok], z[ok], lon[ok], lat[ok], norm)
        return out

    # ------------------------------------------------------------------ fitting
    @classmethod
    def fit(
        cls,
        ground_points: Any,
        image_points: Any,
        regularization: float = _fit.DEFAULT_REGULARIZATION,
        image_size: Optional[tuple[int, int]] = None,
        with_inverse: bool = True,
        source: str = "<fitted RPC>",
    ) -> "RPCModel":
        """Fit an RPC to control points (terrain-independent, Tao & Hu 2001).

        Args:
            ground_points: (N, 3) lon, lat (degrees), h (metres), on several
                height layers.
            image_points: (N, 2) col, row, pixels, RPC convention.
            regularization: Tikhonov λ (normalised units).
            image_size: (width, height) to record, optional.
            with_inverse: also fit the inverse (image to ground) polynomials on
                the same points, with the same normalisation.
        Returns:
            the model; its ``fit_report`` (:class:`FitReport`) holds the
            residuals in pixels.
        """
        g = np.asarray(ground_points, dtype=np.float64)
        im = np.asarray(image_points, dtype=np.float64)
        if g.ndim != 2 or g.shape[1] != 3:
            raise RPCError(f"{source}: ground_points must be (N, 3) lon, lat, h; got {g.shape}")
        if im.shape != (g.shape[0], 2):
            raise RPCError(f"{source}: image_points must be (N, 2) col, row; got {im.shape}")
        if g.shape[0] < 39:
            raise RPCError(f"{source}: a cubic RPC needs at least 39 points, got {g.shape[0]}")
        if not (np.all(np.isfinite(g)) and np.all(np.isfinite(im))):
            raise RPCError(f"{source}: control points contain non-finite values")
        names = ("longitude", "latitude", "height", "col", "row")
        norms = [_fit.normalization(v) for v in (g[:, 0], g[:, 1], g[:, 2], im[:, 0], im[:, 1])]
        for name, (_, scale) in zip(names, norms):
            if scale == 0:
                hint = " (use several height layers)" if name == "height" else ""
                raise RPCError(f"{source}: control points do not vary in {name}{hint}")
        (lo, ls), (ao, as_), (ho, hs), (co, cs), (ro, rs) = norms
        l, p, z = (g[:, 0] - lo) / ls, (g[:, 1] - ao) / as_, (g[:, 2] - ho) / hs
        xn, yn = (im[:, 0] - co) / cs, (im[:, 1] - ro) / rs
        samp_num, samp_den = _fit.fit_rational(l, p, z, xn, regularization)
        line_num, line_den = _fit.fit_rational(l, p, z, yn, regularization)
        model = cls(
            line_off=ro, samp_off=co, lat_off=ao, long_off=lo, height_off=ho,
            line_scale=rs, samp_scale=cs, lat_scale=as_, long_scale=ls, height_scale=hs,
            line_num=line_num, line_den=line_den, samp_num=samp_num, samp_den=samp_den,
            image_size=image_size, source=source,
        )
        col, row = model.project(g[:, 0], g[:, 1], g[:, 2])
        dc, dr = col - im[:, 0], row - im[:, 1]
        d = np.hypot(dc, dr)
        report = FitReport(
            n_points=int(g.shape[0]),
            rms_col=float(np.sqrt(np.mean(dc**2))), rms_row=float(np.sqrt(np.mean(dr**2))),
            max_col=float(np.max(np.abs(dc))), max_row=float(np.max(np.abs(dr))),
            rms=float(np.sqrt(np.mean(d**2))), max=float(np.max(d)),
        )
        if with_inverse:
            norm = dict(
                samp_off=co, samp_scale=cs, line_off=ro, line_scale=rs, height_off=ho,
                height_scale=hs, long_off=lo, long_scale=ls, lat_off=ao, lat_scale=as_,
            )
            model.inverse = fit_inverse(im[:, 0], im[:, 1], g[:, 2], g[:, 0], g[:, 1], norm,
                                        regularization)
            ilon, ilat = model.inverse.evaluate_normalized(im[:, 0], im[:, 1], g[:, 2])
            metres = np.hypot((ilon - g[:, 0]) * np.cos(np.radians(g[:, 1])), ilat - g[:, 1])
            report.inverse_rms_m = float(np.sqrt(np.mean(metres**2)) * 111_319.49)
        model.fit_report = report
        return model

    # ----------------------------------------------------------- crop and scale
    def crop(self, col0: float, row0: float, width: Optional[int] = None,
             height: Optional[int] = None) -> "RPCModel":
        """RPC of the sub-window whose pixel (0, 0) is this image's (col0, row0).

        Exact: only the image offsets move (RPC convention on both sides).
        """
        out = self.copy()
        out.samp_off -= col0
        out.line_off -= row0
        if out.inverse is not None:
            out.inverse = out.inverse.shifted(col0, row0)
        if out._fitted_inverse is not None:
            out._fitted_inverse = out._fitted_inverse.shifted(col0, row0)
        out.image_size = (int(width), int(height)) if width and height else None
        out.source = f"{self.source} [crop {col0},{row0}]"
        return out

    def scale(self, f: float) -> "RPCModel":
        """RPC of the image resampled by ``f`` (0.25 = quarter resolution).

        Pixel corners scale by f; in the RPC centre convention
        c' + 0.5 = f (c + 0.5), so OFF' = f·OFF + 0.5 f − 0.5 and SCALE' = f·SCALE.
        """
        if not (f > 0 and np.isfinite(f)):
            raise RPCError(f"{self.source}: scale factor must be positive, got {f}")
        out = self.copy()
        out.samp_off = f * self.samp_off + 0.5 * f - 0.5
        out.line_off = f * self.line_off + 0.5 * f - 0.5
        out.samp_scale = f * self.samp_scale
        out.line_scale = f * self.line_scale
        if out.inverse is not None:
            out.inverse = out.inverse.scaled(f)
        if out._fitted_inverse is not None:
            out._fitted_inverse = out._fitted_inverse.scaled(f)
        if self.image_size:
            out.image_size = (int(round(self.image_size[0] * f)), int(round(self.image_size[1] * f)))
        out.source = f"{self.source} [scale {f:g}]"
        return out

    # ------------------------------------------------------------------- extras
    def footprint(self, h: Optional[float] = None, points_per_edge: int = 16) -> np.ndarray:
        """Image outline on the ground at height ``h`` (default HEIGHT_OFF).

        The outline runs along the outer pixel corners (RPC coordinates −0.5
        and size − 0.5), clockwise in the image from the top-left corner.
        Returns:
            (4 · points_per_edge + 1, 2) lon, lat in degrees, a closed ring.
        """
        h = self.height_off if h is None else float(h)
        c0, c1, r0, r1 = self.image_domain()
        c0, c1, r0, r1 = c0 - 0.5, c1 + 0.5, r0 - 0.5, r1 + 0.5
        t = np.linspace(0.0, 1.0, points_per_edge, endpoint=False)
        cols = np.concatenate([c0 + t * (c1 - c0), np.full_like(t, c1), c1 - t * (c1 - c0),
                               np.full_like(t, c0), [c0]])
        rows = np.concatenate([np.full_like(t, r0), r0 + t * (r1 - r0), np.full_like(t, r1),
                               r1 - t * (r1 - r0), [r0]])
        lon, lat = self.localize(cols, rows, np.full_like(cols, h))
        return np.stack([lon, lat], axis=1)

    def incidence_angles(self, lon: Any, lat: Any, h: Any) -> tuple[np.ndarray, np.ndarray]:
        """Viewing angles of ground points, in degrees.

        Returns:
            (zenith, azimuth): zenith angle of the line of sight (0 = nadir
            view) and the azimuth of the direction from the ground point
            towards the satellite, clockwise from north, in [0, 360).
        """
        from .geodesy import enu_vector

        lon, lat, h = (np.asarray(a, dtype=np.float64) for a in np.broadcast_arrays(lon, lat, h))
        col, row = self.project(lon, lat, h)
        dh = 100.0
        lon1, lat1 = self.localize(col, row, h + dh)
        e, n, u = enu_vector(lon, lat, h, lon1, lat1, h + dh)
        zenith = np.degrees(np.arctan2(np.hypot(e, n), u))
        azimuth = np.degrees(np.arctan2(e, n)) % 360.0
        return zenith, azimuth

    # ------------------------------------------------------------ records, GDAL metadata
    @classmethod
    def from_record(cls, record: dict, source: Optional[str] = None) -> "RPCModel":
        """From a reader's record (:mod:`.keys`: the RPC00B keys, ``INVERSE_COEFF``, ``IMAGE_SIZE``);
        ``source`` names it in messages (default the record's ``SOURCE``)."""
        source = record.get(SOURCE, "<RPC>") if source is None else source
        model = cls(**{k.lower(): record[k] for k in FLOAT_KEYS},
                    line_num=record["LINE_NUM_COEFF"], line_den=record["LINE_DEN_COEFF"],
                    samp_num=record["SAMP_NUM_COEFF"], samp_den=record["SAMP_DEN_COEFF"],
                    **{k.lower(): record.get(k) for k in ERROR_KEYS},
                    image_size=record.get(IMAGE_SIZE), source=source)
        inverse = record.get(INVERSE_COEFF)
        if inverse is not None:
            model.inverse = InverseRPC(
                coefs=np.asarray(inverse, dtype=np.float64), samp_off=model.samp_off,
                samp_scale=model.samp_scale, line_off=model.line_off, line_scale=model.line_scale,
                height_off=model.height_off, height_scale=model.height_scale,
                long_off=model.long_off, long_scale=model.long_scale,
                lat_off=model.lat_off, lat_scale=model.lat_scale,
            )
        return model

    @classmethod
    def from_gdal_metadata(cls, metadata: dict, source: str = "<GDAL metadata>",
                           image_size: Optional[tuple[int, int]] = None) -> "RPCModel":
        """From GDAL's ``RPC`` metadata domain (a dict of strings)."""
        from .readers import flat_dict_record

        return cls.from_record(flat_dict_record(metadata, source, image_size=image_size))

    def to_gdal_metadata(self) -> dict:
        """GDAL ``RPC`` domain dictionary (strings, full float64 precision)."""
        md = {key: repr(float(getattr(self, key.lower()))) for key in FLOAT_KEYS}
        for key, vec in zip(COEF_KEYS, (self.line_num, self.line_den, self.samp_num, self.samp_den)):
            md[key] = " ".join(repr(float(v)) for v in vec)
        if self.err_bias is not None:
            md["ERR_BIAS"] = repr(float(self.err_bias))
        if self.err_rand is not None:
            md["ERR_RAND"] = repr(float(self.err_rand))
        return md

    @classmethod
    def from_file(cls, path: str) -> "RPCModel":
        """Read an RPC from an image (any GDAL ``RPC`` domain) or a sidecar file.

        Sidecars read directly: DigitalGlobe ``.RPB``; ``KEY: value`` text
        (IKONOS ``_RPC.TXT``/``.rpc``, WHU-TLC ``.rpc`` with 90 or 170 values);
        Pléiades / SPOT 6-7 DIMAP ``RPC_*.XML``.
        """
        from .readers import read_record

        return cls.from_record(read_record(path))


def read_rpc(path: str) -> RPCModel:
    """The RPC of an image or sidecar file (:meth:`RPCModel.from_file`)."""
    return RPCModel.from_file(path)


def _same_norm(inv: InverseRPC, m: RPCModel) -> bool:
    keys = ("samp_off", "samp_scale", "line_off", "line_scale", "height_off", "height_scale",
            "long_off", "long_scale", "lat_off", "lat_scale")
    return all(getattr(inv, k) == getattr(m, k) for k in keys)


def fit_inverse(
    col: np.ndarray,
    row: np.ndarray,
    h: np.ndarray,
    lon: np.ndarray,
    lat: np.ndarray,
    normalization: Optional[dict] = None,
    regularization: float = _fit.DEFAULT_REGULARIZATION,
) -> InverseRPC:
    """Fit image-to-ground polynomials on matching points (all (N,) arrays).

    ``normalization`` gives the ten offsets and scales; by default they are
    the points' own mid-ranges and half-ranges.
    """
    if normalization is None:
        (co, cs), (ro, rs), (ho, hs) = (_fit.normalization(v) for v in (col, row, h))
        (lo, ls), (ao, as_) = (_fit.normalization(v) for v in (lon, lat))
        normalization = dict(samp_off=co, samp_scale=cs, line_off=ro, line_scale=rs,
                             height_off=ho, height_scale=hs or 1.0, long_off=lo,
                             long_scale=ls, lat_off=ao, lat_scale=as_)
    n = normalization
    x = (col - n["samp_off"]) / n["samp_scale"]
    y = (row - n["line_off"]) / n["line_scale"]
    z = (h - n["height_off"]) / n["height_scale"]
    lon_num, lon_den = _fit.fit_rational(x, y, z, (lon - n["long_off"]) / n["long_scale"],
                                         regularization)
    lat_num, lat_den = _fit.fit_rational(x, y, z, (lat - n["lat_off"]) / n["lat_scale"],
                                         regularization)
    return InverseRPC(coefs=np.stack([lon_num, lon_den, lat_num, lat_den]), **n)
