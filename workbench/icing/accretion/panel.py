"""2-D Hess-Smith panel method (constant source per panel + one vortex per body) with compressibility.

Source
------
Hess & Smith (1967), Prog. Aero. Sci. 8, in the form written out and checked in
``shared/reference/lewice/THEORY.md`` §2 (LEWICE uses the Douglas Hess-Smith code S24Y, NASA CR-198355):

* tangency:  sum_j A^n_ij q_j + gamma sum_j B^n_ij + sin(alpha - theta_i) = 0,
* Kutta:     V_t,1 + V_t,N = 0 (equal speed on the two trailing-edge panels),
* V_t,i = sum_j A^t_ij q_j + gamma sum_j B^t_ij + cos(alpha - theta_i),  Cp = 1 - V_t^2,
* off-body velocity from the same singularities (source u_xi = -L/2pi, u_eta = beta/2pi; clockwise vortex
  u_xi = beta/2pi, u_eta = L/2pi in each panel frame).

Velocities are normalised by V_inf; lengths are whatever the caller uses (here: chord units).
Compressibility: Karman-Tsien velocity correction and isentropic edge state at the free-stream total
conditions (THEORY.md §2, "Compressibility"; which correction LEWICE's vedge.f applies is not verified [R]).
Valid for attached, subsonic flow: free-stream Mach < ~0.7 and no local supersonic flow (a local Mach above 1
raises a warning through ``edge_state``).

Geometry convention: closed single body, nodes ordered TE -> lower -> LE -> upper -> TE (clockwise),
first node repeated at the end.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numba
import numpy as np
from numpy.typing import NDArray

TWO_PI = 2.0 * np.pi
GAMMA_AIR = 1.4
FAR_FIELD = 6.0  # panels farther than FAR_FIELD panel lengths are treated as point singularities


@dataclass(frozen=True)
class PanelSolution:
    """Solution of the panel problem on one closed body.

    Attributes
    ----------
    x, y : node coordinates (N+1, closed).
    xm, ym : panel midpoints (N).
    theta : panel angles (N), rad.
    length : panel lengths (N).
    q : source strength per panel (N), per unit V_inf.
    gamma : vortex strength (clockwise positive), per unit V_inf.
    vt : tangential velocity / V_inf at the midpoints, positive along the node order.
    cp : incompressible pressure coefficient at the midpoints.
    alpha_rad : free-stream angle in the body frame.
    cl : lift coefficient 2 gamma perimeter / chord (chord = x extent).
    """

    x: NDArray[np.float64]
    y: NDArray[np.float64]
    xm: NDArray[np.float64]
    ym: NDArray[np.float64]
    theta: NDArray[np.float64]
    length: NDArray[np.float64]
    q: NDArray[np.float64]
    gamma: float
    vt: NDArray[np.float64]
    cp: NDArray[np.float64]
    alpha_rad: float
    cl: float


def _influence(x: NDArray, y: NDArray) -> tuple[NDArray, NDArray, NDArray, NDArray, NDArray, NDArray]:
    """Geometry terms L_ij, beta_ij and panel angles (THEORY.md §2)."""
    xm = 0.5 * (x[:-1] + x[1:])
    ym = 0.5 * (y[:-1] + y[1:])
    theta = np.arctan2(np.diff(y), np.diff(x))
    dxa = xm[:, None] - x[None, :-1]
    dya = ym[:, None] - y[None, :-1]
    dxb = xm[:, None] - x[None, 1:]
    dyb = ym[:, None] - y[None, 1:]
    ra = np.hypot(dxa, dya)
    rb = np.hypot(dxb, dyb)
    lij = np.log(rb / ra)
    bij = np.arctan2(dxa * dyb - dya * dxb, dxa * dxb + dya * dyb)
    n = len(xm)
    idx = np.arange(n)
    lij[idx, idx] = 0.0
    bij[idx, idx] = np.pi
    return xm, ym, theta, lij, bij, np.hypot(np.diff(x), np.diff(y))


def solve_panels(x: NDArray[np.float64], y: NDArray[np.float64], alpha_rad: float = 0.0) -> PanelSolution:
    """Solve the Hess-Smith problem on a closed body (THEORY.md §2).

    Parameters
    ----------
    x, y : closed node coordinates (first == last), clockwise (TE -> lower -> LE -> upper -> TE).
    alpha_rad : free-stream direction in the body frame.

    Returns
    -------
    PanelSolution
    """
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    if x.shape != y.shape or x.ndim != 1 or len(x) < 5:
        raise ValueError("panel geometry needs matching 1-D x, y with at least 5 nodes")
    if np.hypot(x[0] - x[-1], y[0] - y[-1]) > 1e-9 * max(np.ptp(x), 1.0):
        raise ValueError("panel geometry is not closed (first node != last node)")
    xm, ym, theta, lij, bij, length = _influence(x, y)
    n = len(xm)
    dth = theta[:, None] - theta[None, :]
    s = np.sin(dth)
    c = np.cos(dth)
    an = (s * lij + c * bij) / TWO_PI
    bn = (c * lij - s * bij) / TWO_PI
    at = (s * bij - c * lij) / TWO_PI
    bt = (s * lij + c * bij) / TWO_PI
    a = np.zeros((n + 1, n + 1))
    rhs = np.zeros(n + 1)
    a[:n, :n] = an
    a[:n, n] = bn.sum(axis=1)
    rhs[:n] = -np.sin(alpha_rad - theta)
    # Kutta: Vt_1 + Vt_N = 0
    a[n, :n] = at[0] + at[-1]
    a[n, n] = bt[0].sum() + bt[-1].sum()
    rhs[n] = -(np.cos(alpha_rad - theta[0]) + np.cos(alpha_rad - theta[-1]))
    sol = np.linalg.solve(a, rhs)
    q, gam = sol[:n], float(sol[n])
    vt = at @ q + gam * bt.sum(axis=1) + np.cos(alpha_rad - theta)
    chord = float(np.ptp(x))
    return PanelSolution(x, y, xm, ym, theta, length, q, gam, vt, 1.0 - vt**2, alpha_rad,
                         2.0 * gam * float(length.sum()) / chord)


@dataclass(frozen=True)
class FieldPanels:
    """Per-panel constants of the off-body velocity (computed once per solution, used per field point).

    ``tx, ty`` unit tangents, ``ln`` lengths, ``lfar2`` = (FAR_FIELD ln)^2, ``xm, ym`` midpoints,
    ``qn`` = q / 2 pi per panel, ``gn`` = gamma / 2 pi.
    """

    x: NDArray[np.float64]
    y: NDArray[np.float64]
    tx: NDArray[np.float64]
    ty: NDArray[np.float64]
    ln: NDArray[np.float64]
    lfar2: NDArray[np.float64]
    xm: NDArray[np.float64]
    ym: NDArray[np.float64]
    qn: NDArray[np.float64]
    gn: float

    @classmethod
    def of(cls, sol: PanelSolution) -> "FieldPanels":
        ln = sol.length
        return cls(np.ascontiguousarray(sol.x, dtype=float), np.ascontiguousarray(sol.y, dtype=float),
                   np.diff(sol.x) / ln, np.diff(sol.y) / ln, ln, (FAR_FIELD * ln) ** 2, sol.xm, sol.ym,
                   np.asarray(sol.q, dtype=float) / TWO_PI, sol.gamma / TWO_PI)

    def args(self) -> tuple:
        """Positional arguments of :func:`vel_point` after the field point."""
        return (self.x, self.y, self.tx, self.ty, self.ln, self.lfar2, self.xm, self.ym, self.qn, self.gn)


@numba.njit(cache=True, fastmath=True)
def vel_point(px, py, x, y, tx, ty, ln, lfar2, xm, ym, qn, gn):  # pragma: no cover - numba
    """Velocity (free stream excluded) at one field point and its distance to the nearest node.

    Arguments after the point are :meth:`FieldPanels.args`; see :func:`velocity`.
    """
    n = x.shape[0] - 1
    uu = 0.0
    vv = 0.0
    dm = 1e300
    for j in range(n):
        ax = px - x[j]
        ay = py - y[j]
        bx = px - x[j + 1]
        by = py - y[j + 1]
        ra2 = ax * ax + ay * ay
        rb2 = bx * bx + by * by
        if ra2 < dm:
            dm = ra2
        if ra2 > lfar2[j] and rb2 > lfar2[j]:
            # far field: point source and point vortex at the panel midpoint (error O((l/r)^2))
            mx = px - xm[j]
            my = py - ym[j]
            c = ln[j] / (mx * mx + my * my)
            cq = qn[j] * c
            cg = gn * c
            uu += cq * mx + cg * my
            vv += cq * my - cg * mx
            continue
        lg = 0.5 * np.log(rb2 / ra2)
        be = np.arctan2(ax * by - ay * bx, ax * bx + ay * by)
        uxi = -qn[j] * lg + gn * be
        ueta = qn[j] * be + gn * lg
        uu += uxi * tx[j] - ueta * ty[j]
        vv += uxi * ty[j] + ueta * tx[j]
    return uu, vv, np.sqrt(dm)


@numba.njit(cache=True, fastmath=True)
def _velocity_kernel(px, py, cosa, sina, x, y, tx, ty, ln, lfar2, xm, ym, qn, gn):  # pragma: no cover - numba
    m = px.shape[0]
    u = np.empty(m)
    v = np.empty(m)
    dmin = np.empty(m)
    for k in range(m):
        uk, vk, dmin[k] = vel_point(px[k], py[k], x, y, tx, ty, ln, lfar2, xm, ym, qn, gn)
        u[k] = cosa + uk
        v[k] = sina + vk
    return u, v, dmin


def velocity(sol: PanelSolution, px: NDArray[np.float64], py: NDArray[np.float64]
             ) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Incompressible off-body velocity / V_inf at field points (THEORY.md §2, off-body velocity).

    Panels farther than ``FAR_FIELD`` panel lengths from the point are replaced by point singularities of the
    same total strength at their midpoints (relative error of that panel's contribution ~ (l/r)^2/12).

    Returns
    -------
    u, v : velocity components; dmin : distance to the nearest body node (for step control).
    """
    return _velocity_kernel(np.ascontiguousarray(px, dtype=float), np.ascontiguousarray(py, dtype=float),
                            np.cos(sol.alpha_rad), np.sin(sol.alpha_rad), *FieldPanels.of(sol).args())


@dataclass(frozen=True)
class EdgeState:
    """Compressible boundary-layer edge state along the surface (per panel midpoint).

    ``ve`` = |V_e|/V_inf, ``te`` = T_e/T_inf, ``pe`` = p_e/p_inf, ``rhoe`` = rho_e/rho_inf, ``me`` = local Mach.
    """

    cp: NDArray[np.float64]
    ve: NDArray[np.float64]
    te: NDArray[np.float64]
    pe: NDArray[np.float64]
    rhoe: NDArray[np.float64]
    me: NDArray[np.float64]


def karman_tsien(cp0: NDArray[np.float64], mach: float) -> NDArray[np.float64]:
    """Karman-Tsien rule Cp = Cp0 / [b + M^2/(1+b) Cp0/2], b = sqrt(1-M^2) (THEORY.md §2)."""
    if not 0.0 <= mach < 1.0:
        raise ValueError(f"Karman-Tsien correction needs 0 <= Mach < 1, got {mach}")
    b = np.sqrt(1.0 - mach**2)
    return cp0 / (b + mach**2 / (1.0 + b) * cp0 / 2.0)


def edge_state(vt: NDArray[np.float64], mach: float) -> EdgeState:
    """Edge velocity, temperature, pressure and density from the incompressible panel speed.

    Karman-Tsien velocity rule (as used in XFOIL): V_e/V = (V_i/V)(1 - lam) / (1 - lam (V_i/V)^2),
    lam = M^2 / (1 + sqrt(1 - M^2))^2, then adiabatic/isentropic edge state at the free-stream total
    conditions: T_e/T = 1 + (g-1)/2 M^2 (1 - (V_e/V)^2), p_e/p = (T_e/T)^(g/(g-1)). At a stagnation point
    V_e = 0, T_e = T0, p_e = p0; at M -> 0 it reduces to V_e = |V_i|.
    """
    if not 0.0 <= mach < 1.0:
        raise ValueError(f"Karman-Tsien correction needs 0 <= Mach < 1, got {mach}")
    g = GAMMA_AIR
    vi = np.abs(vt)
    lam = mach**2 / (1.0 + np.sqrt(1.0 - mach**2)) ** 2
    den = 1.0 - lam * vi**2
    if np.any(den <= 0.05):
        warnings.warn("Karman-Tsien velocity rule near its singularity (strong local supersonic flow): "
                      "edge speeds clipped", RuntimeWarning, stacklevel=2)
    ve = vi * (1.0 - lam) / np.maximum(den, 0.05)
    if mach > 0:
        # potential flow past sharp ice corners can exceed sonic speed: clip at the sonic edge speed
        ve_sonic = np.sqrt((1.0 + 0.5 * (g - 1.0) * mach**2) / (0.5 * (g + 1.0) * mach**2))
        if np.any(ve > ve_sonic):
            warnings.warn(f"local Mach number > 1 (V_e/V up to {ve.max():.2f}) at {int(np.sum(ve > ve_sonic))} "
                          "panels: the potential-flow edge state is outside its validity range; clipped at sonic",
                          RuntimeWarning, stacklevel=2)
            ve = np.minimum(ve, ve_sonic)
    te = 1.0 + 0.5 * (g - 1.0) * mach**2 * (1.0 - ve**2)
    pe = te ** (g / (g - 1.0))
    me = ve * mach / np.sqrt(te)
    cp = (pe - 1.0) / (0.5 * g * mach**2) if mach > 0 else 1.0 - vt**2
    return EdgeState(cp, ve, te, pe, pe / te, me)
