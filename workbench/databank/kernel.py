"""Compiled (numba) evaluation kernel of a databank: one pass per flight state.

The build-up is compiled by :mod:`workbench.databank.model` into flat integer/float "program"
arrays (lookups, output routing, components); this kernel walks them for each state in the order of
thesis 3.1: air data -> local angles (eqs 3.20-3.38) -> ground-effect angles (eqs 3.45, 3.48) ->
Mach factors (3.5.7) -> coefficient tables (3.5.1-3.5.10, 3.6, icing) -> Mach scaling -> sum ->
wind/stability/body frames (eqs 3.1-3.14) -> moment transfer to the CoG of the mass case.

The same Python source runs uncompiled through ``evaluate_kernel.py_func`` (used by the benchmark
to show the before/after of compilation). The formulas of the frames and local angles are the
plain functions of :mod:`frames` and :mod:`local_angles`, jitted here, so that the Python API and
the kernel share one implementation.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from workbench import atmosphere as _isa
from workbench.databank import frames as _frames
from workbench.databank import local_angles as _la

# ---- state columns (see state.STATE_FIELDS) -------------------------------------------------
S_ALT, S_G, S_ALPHA, S_ALPHADOT, S_BETA, S_BETADOT, S_MACH = 0, 1, 2, 3, 4, 5, 6
S_P, S_Q, S_R = 7, 8, 9
S_FLAP_L, S_FLAP_R, S_AIL_L, S_AIL_R, S_ELEV, S_RUD = 10, 11, 12, 13, 14, 15
S_PHI, S_THETA, S_PSI = 16, 17, 18
S_WU, S_WV, S_WW = 19, 20, 21
S_GEAR, S_DISA, S_GROUND = 22, 23, 24
S_CP0 = 25  # first propeller power coefficient

# ---- per-state variable ids ------------------------------------------------------------------
V_ALPHA, V_BETA, V_MACH, V_FLAP = 0, 1, 2, 3
V_AIL_L, V_AIL_R, V_ELEV, V_RUD, V_GEAR = 4, 5, 6, 7, 8
V_HW, V_HHT = 9, 10
V_PHAT, V_QHAT, V_RHAT, V_ADHAT, V_BDHAT = 11, 12, 13, 14, 15
V_FIXED = 16  # then: local alpha/beta per station (V_FIXED, V_FIXED+1 = the shared wing-body station),
#               then one power coefficient per propeller

# ---- lookup descriptor columns --------------------------------------------------------------
MAXAX = 5
LK_NAX, LK_PHASE, LK_DOFF, LK_NOUT, LK_OSTART, LK_MIRROR, LK_ICING = 0, 1, 2, 3, 4, 5, 6
LK_VAR = 7
LK_GOFF = LK_VAR + MAXAX
LK_GLEN = LK_GOFF + MAXAX
LK_POL = LK_GLEN + MAXAX      # policy below the first grid value
LK_POLU = LK_POL + MAXAX      # policy above the last grid value
LK_WIDTH = LK_POLU + MAXAX

PHASE_ANGLE, PHASE_MACH, PHASE_COEF = 0, 1, 2
POL_ERROR, POL_CLAMP, POL_LINEAR, POL_ZERO = 0, 1, 2, 3

# ---- output routing columns -----------------------------------------------------------------
OI_KIND, OI_CELL, OI_COEF, OI_ODD, OI_NEG, OI_MULT = 0, 1, 2, 3, 4, 5
OI_WIDTH = 6
OUT_ADD, OUT_MACH, OUT_ANGLE_WB, OUT_ANGLE_HT, OUT_PROP = 0, 1, 2, 3, 4

# ---- component kinds (local-angle stations) -------------------------------------------------
KIND_WB, KIND_NAC, KIND_HT, KIND_VT = 0, 1, 2, 3

# ---- geometry vector ------------------------------------------------------------------------
G_S, G_B, G_C = 0, 1, 2
G_MRP = 3   # 3 values: moment reference point minus CoG, body axes [m]
G_WPT = 6   # 3 values: wing reference point minus CoG (ground height, eq 3.46 H)
G_HPT = 9   # 3 values: horizontal-tail reference point minus CoG (H_H)
G_WIDTH = 12

# ---- errors ---------------------------------------------------------------------------------
ERR_NONE, ERR_RANGE, ERR_ALT, ERR_SPEED, ERR_WIND, ERR_INPUT = 0, 1, 2, 3, 4, 5

# Floating-point contraction only (a * b + c as one fused multiply-add, one rounding instead of two):
# no reassociation, so results stay deterministic; ~7 % faster batch evaluation (benchmarks/).
# The kernels also use numba's error_model="numpy" (no zero-division test per division, ~2 %): every
# divisor is checked before (TAS > 0 per state, span/chord/grid spacings by the model validation).
FASTMATH = {"contract"}

_ISA_T0 = _isa.T0
_ISA_L = _isa.LAPSE_TROPO
_ISA_H11 = _isa.H_TROPOPAUSE
_ISA_T11 = _isa.T_TROPOPAUSE
_ISA_P0 = _isa.P0
_ISA_P11 = _isa.P_TROPOPAUSE
_ISA_R = _isa.R_AIR
_ISA_G0 = _isa.G0
_ISA_GAMMA = _isa.GAMMA
_ISA_HMIN = _isa.H_MIN
_ISA_HMAX = _isa.H_MAX

wind_to_body_j = njit(cache=True, fastmath=FASTMATH, error_model="numpy")(_frames.wind_to_body_sc)
wind_to_stability_j = njit(cache=True, fastmath=FASTMATH, error_model="numpy")(_frames.wind_to_stability_sc)
body_to_wind_j = njit(cache=True, fastmath=FASTMATH, error_model="numpy")(_frames.body_to_wind_sc)
transfer_j = njit(cache=True, fastmath=FASTMATH, error_model="numpy")(_frames.transfer_moments)
gust_j = njit(cache=True, fastmath=FASTMATH, error_model="numpy")(_la.gust_angles)
rate_alpha_j = njit(cache=True, fastmath=FASTMATH, error_model="numpy")(_la.rate_alpha_increment)
rate_beta_j = njit(cache=True, fastmath=FASTMATH, error_model="numpy")(_la.rate_beta_increment)
height_j = njit(cache=True, fastmath=FASTMATH, error_model="numpy")(_la.height_above_ground_sc)


@njit(cache=True, inline="always", fastmath=FASTMATH, error_model="numpy")
def _interp(pt, LK, li, grid, data, vals, idx, tt, counts):
    """Multilinear interpolation of the outputs of lookup ``li`` at the point ``pt`` (thesis 5.1).

    Returns 0 (ok), 1 (ok, mirrored: odd outputs must change sign), 2 (zero policy: contributes
    nothing) or -(k+1) when axis k is out of range under the error policy (or NaN).
    Reads the descriptor row in place (no array views: they cost reference counting).
    """
    nax = LK[li, LK_NAX]
    mirror = LK[li, LK_MIRROR]
    flipped = 0
    for k in range(nax):
        x = pt[k]
        if k == mirror and x < 0.0:
            x = -x
            flipped = 1
        off = LK[li, LK_GOFF + k]
        n = LK[li, LK_GLEN + k]
        g0 = grid[off]
        gn = grid[off + n - 1]
        if x < g0 or x > gn or x != x:
            counts[li, k] += 1
            p = LK[li, LK_POL + k] if x < g0 else LK[li, LK_POLU + k]
            if p == POL_ERROR or x != x:
                return -(k + 1)
            if p == POL_ZERO:
                return 2
            i = 0 if x < g0 else n - 2
            t = (x - grid[off + i]) / (grid[off + i + 1] - grid[off + i])
            if p == POL_CLAMP:
                t = 0.0 if x < g0 else 1.0
        else:
            lo = 0
            hi = n - 1
            while hi - lo > 1:
                mid = (lo + hi) >> 1
                if grid[off + mid] <= x:
                    lo = mid
                else:
                    hi = mid
            i = lo
            t = (x - grid[off + i]) / (grid[off + i + 1] - grid[off + i])
        idx[k] = i
        tt[k] = t
    nout = LK[li, LK_NOUT]
    doff = LK[li, LK_DOFF]
    if nax == 0:
        for j in range(nout):
            vals[j] = data[doff + j]
    elif nax == 1:
        t0 = tt[0]
        b0 = doff + idx[0] * nout
        for j in range(nout):
            vals[j] = (1.0 - t0) * data[b0 + j] + t0 * data[b0 + nout + j]
    elif nax == 2:
        t0 = tt[0]
        t1 = tt[1]
        s1 = nout
        s0 = LK[li, LK_GLEN + 1] * nout
        b0 = doff + idx[0] * s0 + idx[1] * s1
        w00 = (1.0 - t0) * (1.0 - t1)
        w01 = (1.0 - t0) * t1
        w10 = t0 * (1.0 - t1)
        w11 = t0 * t1
        for j in range(nout):
            vals[j] = (w00 * data[b0 + j] + w01 * data[b0 + s1 + j]
                       + w10 * data[b0 + s0 + j] + w11 * data[b0 + s0 + s1 + j])
    elif nax == 3:
        t0 = tt[0]
        t1 = tt[1]
        t2 = tt[2]
        s2 = nout
        s1 = LK[li, LK_GLEN + 2] * nout
        s0 = LK[li, LK_GLEN + 1] * s1
        b0 = doff + idx[0] * s0 + idx[1] * s1 + idx[2] * s2
        u0 = 1.0 - t0
        u1 = 1.0 - t1
        u2 = 1.0 - t2
        w000 = u0 * u1 * u2
        w001 = u0 * u1 * t2
        w010 = u0 * t1 * u2
        w011 = u0 * t1 * t2
        w100 = t0 * u1 * u2
        w101 = t0 * u1 * t2
        w110 = t0 * t1 * u2
        w111 = t0 * t1 * t2
        for j in range(nout):
            b = b0 + j
            vals[j] = (w000 * data[b] + w001 * data[b + s2] + w010 * data[b + s1] + w011 * data[b + s1 + s2]
                       + w100 * data[b + s0] + w101 * data[b + s0 + s2] + w110 * data[b + s0 + s1]
                       + w111 * data[b + s0 + s1 + s2])
    else:
        for j in range(nout):
            vals[j] = 0.0
        for corner in range(1 << nax):
            w = 1.0
            flat = 0
            for k in range(nax):
                bit = (corner >> k) & 1
                if bit:
                    w *= tt[k]
                else:
                    w *= 1.0 - tt[k]
                flat = flat * LK[li, LK_GLEN + k] + idx[k] + bit
            base = doff + flat * nout
            for j in range(nout):
                vals[j] += w * data[base + j]
    return flipped


@njit(cache=True, inline="always", fastmath=FASTMATH, error_model="numpy")
def _loc(x, grid, off, n, pl, pu):
    """Cell index ``i`` and fraction ``t`` of ``x`` on one axis, and a code: 0 inside, 1 outside
    (extrapolated by the policy), 2 outside under the ``zero`` policy, 3 error policy or NaN.
    (Scalar form of the axis search of :func:`_interp`, used by the generated kernels.)"""
    g0 = grid[off]
    gn = grid[off + n - 1]
    if x >= g0 and x <= gn:
        lo = 0
        hi = n - 1
        while hi - lo > 1:
            mid = (lo + hi) >> 1
            if grid[off + mid] <= x:
                lo = mid
            else:
                hi = mid
        return lo, (x - grid[off + lo]) / (grid[off + lo + 1] - grid[off + lo]), 0
    if x != x:
        return 0, 0.0, 3
    p = pl if x < g0 else pu
    if p == POL_ERROR:
        return 0, 0.0, 3
    if p == POL_ZERO:
        return 0, 0.0, 2
    i = 0 if x < g0 else n - 2
    if p == POL_CLAMP:
        return i, (0.0 if x < g0 else 1.0), 1
    return i, (x - grid[off + i]) / (grid[off + i + 1] - grid[off + i]), 1


@njit(cache=True, inline="always", fastmath=FASTMATH, error_model="numpy")
def _loc_guess(x, grid, off, n, pl, pu, inv, ioff):
    """:func:`_loc` with the cell found from a guess: the uniform-grid index ``(x - g0) * inv``
    (``inv`` = (n - 1) / (g_last - g0)) walked to the cell with grid[i] <= x < grid[i+1] (i <= n-2).
    The same cell as the bisection for any increasing grid; 0-1 steps on near-uniform grids.
    Inside the grid the fraction uses the stored reciprocal cell widths ``grid[ioff + i]``
    (a multiplication instead of a division)."""
    g0 = grid[off]
    gn = grid[off + n - 1]
    if x >= g0 and x <= gn:
        i = min(int((x - g0) * inv), n - 2)
        # one branch-free step each way (enough on near-uniform grids), then the exact walk
        i -= int(grid[np.uint64(off + i)] > x)
        i += int(grid[np.uint64(off + i + 1)] <= x) * int(i < n - 2)
        while grid[np.uint64(off + i)] > x:
            i -= 1
        while i < n - 2 and grid[np.uint64(off + i + 1)] <= x:
            i += 1
        return i, (x - grid[np.uint64(off + i)]) * grid[np.uint64(ioff + i)], 0
    return _loc(x, grid, off, n, pl, pu)


@njit(cache=True, fastmath=FASTMATH, error_model="numpy")
def lookup_points(pts, grid, goff, glen, pol, polu, mirror, data, nout, odd, out, counts):
    """Interpolate one table at many points (the :meth:`Table.lookup` path).

    Returns ``[point, axis]`` of the first error-policy violation, or ``[-1, -1]``.
    """
    nax = goff.shape[0]
    LK = np.zeros((1, LK_WIDTH), np.int64)
    LK[0, LK_NAX] = nax
    LK[0, LK_NOUT] = nout
    LK[0, LK_MIRROR] = mirror
    for k in range(nax):
        LK[0, LK_GOFF + k] = goff[k]
        LK[0, LK_GLEN + k] = glen[k]
        LK[0, LK_POL + k] = pol[k]
        LK[0, LK_POLU + k] = polu[k]
    cnt = np.zeros((1, MAXAX), np.int64)
    vals = np.zeros(nout)
    idx = np.zeros(MAXAX, np.int64)
    tt = np.zeros(MAXAX)
    pt = np.zeros(MAXAX)
    status = np.array([-1, -1], np.int64)
    for i in range(pts.shape[0]):
        for k in range(nax):
            pt[k] = pts[i, k]
        rc = _interp(pt, LK, 0, grid, data, vals, idx, tt, cnt)
        for k in range(nax):
            counts[k] += cnt[0, k]
            cnt[0, k] = 0
        if rc < 0:
            status[0] = i
            status[1] = -rc - 1
            return status
        for j in range(nout):
            if rc == 2:
                out[i, j] = 0.0
            elif rc == 1 and odd[j]:
                out[i, j] = -vals[j]
            else:
                out[i, j] = vals[j]
    return status


CHUNK = 64  # states per chunk: keeps the per-axis cell/fraction arrays of a chunk in L1 (64: fastest of 32-256)

# ---- shared axis locations (one per distinct variable x grid x policy x mirror x phase group) ----
AX_VAR, AX_MIRROR, AX_GOFF, AX_GLEN, AX_POL, AX_POLU, AX_GROUP = 0, 1, 2, 3, 4, 5, 6
AX_IOFF = 7   # reciprocal cell widths of the axis (n - 1 values, stored in the grid array)
AX_WIDTH = 8


@njit(cache=True)
def _true_pairs(mask, nrows):
    """(row, column) indices of the True entries of ``mask[:nrows]``, in row-major order."""
    n = 0
    for r in range(nrows):
        for c in range(mask.shape[1]):
            if mask[r, c]:
                n += 1
    rows = np.zeros(n, np.int64)
    cols = np.zeros(n, np.int64)
    n = 0
    for r in range(nrows):
        for c in range(mask.shape[1]):
            if mask[r, c]:
                rows[n] = r
                cols[n] = c
                n += 1
    return rows, cols


@njit(cache=True)
def _used_pairs(OI, mach_src, mach_dst, mach_comp, ncell, ncomp):
    """What the outputs write, so that the kernel touches nothing else.

    Returns ``(pc, pj)``: the (cell, coefficient) pairs of the breakdown that some output or the
    Mach scaling writes, in ascending (cell, coefficient) order, without the last (moment-transfer)
    cell; ``(mq, mj)``: the Mach-scaling terms (declared term q, coefficient j) whose factor some
    output writes and whose scaled cell is written; ``(kc, kj)``: the Mach factors written.
    Everything else stays zero (or a factor of 1), so skipping it changes no result: adding an exact
    zero changes no sum, and (K - 1) x 0 = 0.
    """
    used = np.zeros((ncell, 6), np.bool_)
    kf = np.zeros((ncomp, 6), np.bool_)
    for o in range(OI.shape[0]):
        k = OI[o, OI_KIND]
        if k == OUT_ADD or k == OUT_PROP:
            used[OI[o, OI_CELL], OI[o, OI_COEF]] = True
            if k == OUT_PROP:
                if OI[o, OI_COEF] == 2:
                    used[OI[o, OI_CELL], 3] = True
                elif OI[o, OI_COEF] == 0:
                    used[OI[o, OI_CELL], 5] = True
        elif k == OUT_MACH:
            kf[OI[o, OI_CELL], OI[o, OI_COEF]] = True
    nq = mach_dst.shape[0]
    terms = np.zeros((nq, 6), np.bool_)
    for q in range(nq):
        for j in range(6):
            terms[q, j] = kf[mach_comp[q], j] and used[mach_src[q], j]
    mq, mj = _true_pairs(terms, nq)
    for t in range(mq.shape[0]):
        used[mach_dst[mq[t]], mj[t]] = True
    pc, pj = _true_pairs(used, ncell - 1)
    kc, kj = _true_pairs(kf, ncomp)
    return pc, pj, mq, mj, kc, kj


@njit(cache=True, fastmath=FASTMATH, error_model="numpy")
def evaluate_kernel(
    S, geo, ckind, cavar, cbvar, cpos, clag, n_var, n_prop,
    LK, grid, data, OI, OF, AXD, LKA, mach_src, mach_dst, mach_comp, icing_sel,
    W, ST, B, AIR, LOC, BD, counts, err,
):
    """Evaluate the compiled build-up for every row of the state matrix ``S``.

    Outputs (filled in place): ``W``/``ST``/``B`` (N, 6) totals in wind (CD, CY, CL, Cl, Cm, Cn),
    stability (eqs 3.2-3.7) and body (CX, CY, CZ, Cl, Cm, Cn; eqs 3.9-3.14) frames about the CoG;
    ``AIR`` (N, 4) = TAS, dynamic pressure, density, speed of sound; ``LOC`` (N, ncomp, 2) local
    alpha/beta [deg]; ``BD`` (N or 0, ncell, 6) the wind-frame breakdown by component x effect
    (cells no output writes are left untouched: pass zeros); ``counts`` (n_lookup, MAXAX)
    out-of-range lookups; ``err`` (4,) first error (code, state, lookup, axis).

    ``AXD`` (n_axis, AX_WIDTH) lists the distinct axes (variable, mirror flag, grid, policies, phase
    group) and ``LKA`` (n_lookup, MAXAX) the axis of each lookup dimension: the cell index, fraction
    and out-of-range code of an axis are found once per state and shared by every table on it.

    States are processed in chunks of ``CHUNK``: one search per distinct axis over all states of the
    chunk; then per lookup, for each state its weights and every output (outputs innermost,
    contiguous in the data), and per output the mirror sign and routing over the chunk (the
    routing is loop-invariant there). A per-state bit mask ``AQM`` of out-of-range axes lets
    in-range lookups skip the per-axis checks. The caller chooses the routing: the full one
    (breakdown by component x effect) or the totals one (model ``_totals_routing``).
    Indices computed from table data (cell offsets, axis ids) are cast to ``np.uint64`` before
    indexing: numba then skips its negative-index wraparound test (~20 % of the kernel's time).
    """
    N = S.shape[0]
    ncomp = ckind.shape[0]
    nlk = LK.shape[0]
    ncell = BD.shape[1]
    nax_u = AXD.shape[0]
    want_bd = BD.shape[0] > 0
    CH = CHUNK if N > CHUNK else N
    VAR = np.zeros((n_var, CH))
    CELL = np.zeros((ncell, 6, CH))
    TOT = np.zeros((6, CH))
    KF = np.ones((ncomp, 6, CH))
    GA = np.zeros((2, CH))
    AB = np.zeros((4, CH))  # cos/sin of alpha and beta: one evaluation per state for all frames
    AI = np.zeros((nax_u, CH), np.int64)
    AT = np.zeros((nax_u, CH))
    AQ = np.zeros((nax_u, CH), np.int64)
    AQM = np.zeros(CH, np.int64)  # per state: bit min(axis, 63) set when that axis is out of range
    AF = np.ones((nax_u, CH))
    SG = np.zeros(CH)
    mxo = 1
    for li in range(nlk):
        if LK[li, LK_NOUT] > mxo:
            mxo = LK[li, LK_NOUT]
    VO = np.zeros((CH, mxo))
    WT = np.zeros((1 << MAXAX, CH))
    COFF = np.zeros(1 << MAXAX, np.int64)
    ST_ = np.zeros(MAXAX, np.int64)
    pcell, pcoef, mq, mj, kfc, kfj = _used_pairs(OI, mach_src, mach_dst, mach_comp, ncell, ncomp)
    nkf = kfc.shape[0]
    npair = pcell.shape[0]
    b = geo[G_B]
    c = geo[G_C]
    d2r = math.pi / 180.0
    r2d = 180.0 / math.pi
    for c0 in range(0, N, CH):
        m = min(CH, N - c0)
        # ---------------------------------------------------------------- per-state inputs
        for s in range(m):
            i = c0 + s
            for k in range(S.shape[1]):
                if S[i, k] != S[i, k]:
                    err[0] = ERR_INPUT
                    err[1] = i
                    err[3] = k
                    return
            # air data: ISA 1976 (workbench.atmosphere) with a temperature offset
            h = S[i, S_ALT]
            if h < _ISA_HMIN or h > _ISA_HMAX:
                err[0] = ERR_ALT
                err[1] = i
                return
            if h <= _ISA_H11:
                T = _ISA_T0 + _ISA_L * h
                p = _ISA_P0 * (T / _ISA_T0) ** (-_ISA_G0 / (_ISA_L * _ISA_R))
            else:
                T = _ISA_T11
                p = _ISA_P11 * math.exp(-_ISA_G0 * (h - _ISA_H11) / (_ISA_R * _ISA_T11))
            T += S[i, S_DISA]
            rho = p / (_ISA_R * T)
            a = math.sqrt(_ISA_GAMMA * _ISA_R * T)
            V = S[i, S_MACH] * a
            if not V > 0.0:
                err[0] = ERR_SPEED
                err[1] = i
                return
            if abs(S[i, S_WV]) >= V:
                err[0] = ERR_WIND
                err[1] = i
                return
            AIR[i, 0] = V
            AIR[i, 1] = 0.5 * rho * V * V
            AIR[i, 2] = rho
            AIR[i, 3] = a
            # local angles (eqs 3.20-3.38)
            da_g, db_g = gust_j(S[i, S_WV], S[i, S_WW], V)
            alpha = S[i, S_ALPHA] * d2r
            beta = S[i, S_BETA] * d2r
            AB[0, s] = math.cos(alpha)
            AB[1, s] = math.sin(alpha)
            AB[2, s] = math.cos(beta)
            AB[3, s] = math.sin(beta)
            pr = S[i, S_P]
            qr = S[i, S_Q]
            rr = S[i, S_R]
            adot = S[i, S_ALPHADOT] * d2r
            bdot = S[i, S_BETADOT] * d2r
            for cc in range(ncomp):
                kd = ckind[cc]
                x = cpos[cc, 0]
                al = alpha + da_g
                be = beta + db_g
                if kd == KIND_NAC:
                    al += rate_alpha_j(pr, qr, adot, x, cpos[cc, 1], V, clag[cc])
                    be += rate_beta_j(pr, rr, bdot, x, cpos[cc, 2], V, clag[cc])
                elif kd == KIND_HT:
                    al += rate_alpha_j(pr, qr, adot, x, cpos[cc, 1], V, clag[cc])
                elif kd == KIND_VT:
                    be += rate_beta_j(pr, rr, bdot, x, cpos[cc, 2], V, clag[cc])
                VAR[cavar[cc], s] = al * r2d
                VAR[cbvar[cc], s] = be * r2d
            VAR[V_ALPHA, s] = S[i, S_ALPHA]
            VAR[V_BETA, s] = S[i, S_BETA]
            VAR[V_MACH, s] = S[i, S_MACH]
            VAR[V_FLAP, s] = 0.5 * (S[i, S_FLAP_L] + S[i, S_FLAP_R])
            VAR[V_AIL_L, s] = S[i, S_AIL_L]
            VAR[V_AIL_R, s] = S[i, S_AIL_R]
            VAR[V_ELEV, s] = S[i, S_ELEV]
            VAR[V_RUD, s] = S[i, S_RUD]
            VAR[V_GEAR, s] = S[i, S_GEAR]
            hagl = h - S[i, S_GROUND]
            phi = S[i, S_PHI]
            theta = S[i, S_THETA]
            sph = math.sin(phi)
            cph = math.cos(phi)
            sth = math.sin(theta)
            cth = math.cos(theta)
            VAR[V_HW, s] = height_j(hagl, geo[G_WPT], geo[G_WPT + 1], geo[G_WPT + 2], sph, cph, sth, cth) / b
            VAR[V_HHT, s] = height_j(hagl, geo[G_HPT], geo[G_HPT + 1], geo[G_HPT + 2], sph, cph, sth, cth) / b
            VAR[V_PHAT, s] = pr * b / (2.0 * V)
            VAR[V_QHAT, s] = qr * c / (2.0 * V)
            VAR[V_RHAT, s] = rr * b / (2.0 * V)
            VAR[V_ADHAT, s] = adot * c / (2.0 * V)
            VAR[V_BDHAT, s] = bdot * b / (2.0 * V)
            for j in range(n_prop):
                VAR[n_var - n_prop + j, s] = S[i, S_CP0 + j]
        for u in range(npair):
            cl = pcell[u]
            j = pcoef[u]
            for s in range(m):
                CELL[cl, j, s] = 0.0
        for u in range(nkf):
            cc = kfc[u]
            j = kfj[u]
            for s in range(m):
                KF[cc, j, s] = 1.0
        for s in range(m):
            GA[0, s] = 0.0
            GA[1, s] = 0.0
            AQM[s] = 0
        # ---------------------------------------------------------------- table phases
        # 0 ground-effect angles (eqs 3.45, 3.48), 1 Mach factors (3.5.7), 2 coefficients
        for phase in range(3):
            if phase == 1:
                # ground-effect angles: wing-body station (eq 3.22) and horizontal tails (eq 3.24)
                for s in range(m):
                    VAR[V_FIXED, s] += GA[0, s]
                for cc in range(ncomp):
                    if ckind[cc] == KIND_HT:
                        for s in range(m):
                            VAR[cavar[cc], s] += GA[1, s]
            if phase < 2:
                # axis searches of this phase group (group 1 also serves phase 2: same variables)
                for ax in range(nax_u):
                    if AXD[ax, AX_GROUP] != phase:
                        continue
                    v = AXD[ax, AX_VAR]
                    mir = AXD[ax, AX_MIRROR]
                    off = AXD[ax, AX_GOFF]
                    n = AXD[ax, AX_GLEN]
                    pl = AXD[ax, AX_POL]
                    pu = AXD[ax, AX_POLU]
                    inv = (n - 1) / (grid[off + n - 1] - grid[off])
                    ioff = AXD[ax, AX_IOFF]
                    abit = np.int64(1) << min(ax, 63)
                    for s in range(m):
                        x = VAR[v, s]
                        f = -1.0 if (mir == 1 and x < 0.0) else 1.0
                        x *= f
                        ii, tt, qq = _loc_guess(x, grid, off, n, pl, pu, inv, ioff)
                        AI[ax, s] = ii
                        AT[ax, s] = tt
                        AQ[ax, s] = qq
                        AF[ax, s] = f
                        if qq != 0:
                            AQM[s] |= abit
            for li in range(nlk):
                if LK[li, LK_PHASE] != phase:
                    continue
                ic = LK[li, LK_ICING]
                if ic >= 0 and ic != icing_sel:
                    continue
                nax = LK[li, LK_NAX]
                nout = LK[li, LK_NOUT]
                o0 = LK[li, LK_OSTART]
                doff = LK[li, LK_DOFF]
                mirror = LK[li, LK_MIRROR]
                # strides of the (axis..., output) data block and corner offsets (axis 0 = high bit
                # for nax <= 3 as in _interp; low bit in the general case)
                st = nout
                for k in range(nax - 1, -1, -1):
                    ST_[k] = st
                    st *= LK[li, LK_GLEN + k]
                nc = 1 << nax
                for corner in range(nc):
                    off = 0
                    for k in range(nax):
                        bit = (corner >> (nax - 1 - k)) & 1 if nax <= 3 else (corner >> k) & 1
                        off += bit * ST_[k]
                    COFF[corner] = off
                c1 = np.uint64(COFF[1])
                c2 = np.uint64(COFF[2])
                c3 = np.uint64(COFF[3])
                c4 = np.uint64(COFF[4])
                c5 = np.uint64(COFF[5])
                c6 = np.uint64(COFF[6])
                c7 = np.uint64(COFF[7])
                # pass 1, per state: cell and sign (out-of-range codes in axis order), weights, and
                # every output interpolated (outputs innermost: contiguous in data)
                lmask = np.int64(0)
                for k in range(nax):
                    lmask |= np.int64(1) << min(LKA[li, k], 63)
                for s in range(m):
                    bq = doff
                    skip = False
                    if (AQM[s] & lmask) == 0:  # every axis of this lookup inside its grid
                        for k in range(nax):
                            bq += AI[np.uint64(LKA[li, k]), s] * ST_[k]
                    else:
                        for k in range(nax):
                            ax = np.uint64(LKA[li, k])
                            qq = AQ[ax, s]
                            if qq != 0:
                                counts[li, k] += 1
                                if qq == 3:
                                    err[0] = ERR_RANGE
                                    err[1] = c0 + s
                                    err[2] = li
                                    err[3] = k
                                    return
                                if qq == 2:
                                    skip = True
                                    break
                            bq += AI[ax, s] * ST_[k]
                    if skip:
                        SG[s] = 0.0
                        for j in range(nout):
                            VO[s, j] = 0.0
                        continue
                    SG[s] = AF[np.uint64(LKA[li, mirror]), s] if mirror >= 0 else 1.0
                    if nax == 0:
                        for j in range(nout):
                            VO[s, j] = data[np.uint64(bq + j)]
                    elif nax == 1:
                        t0 = AT[np.uint64(LKA[li, 0]), s]
                        w0 = 1.0 - t0
                        w1 = t0
                        for j in range(nout):
                            b_ = np.uint64(bq + j)
                            VO[s, j] = w0 * data[b_] + w1 * data[b_ + c1]
                    elif nax == 2:
                        t0 = AT[np.uint64(LKA[li, 0]), s]
                        t1 = AT[np.uint64(LKA[li, 1]), s]
                        w0 = (1.0 - t0) * (1.0 - t1)
                        w1 = (1.0 - t0) * t1
                        w2 = t0 * (1.0 - t1)
                        w3 = t0 * t1
                        for j in range(nout):
                            b_ = np.uint64(bq + j)
                            VO[s, j] = w0 * data[b_] + w1 * data[b_ + c1] + w2 * data[b_ + c2] + w3 * data[b_ + c3]
                    elif nax == 3:
                        t0 = AT[np.uint64(LKA[li, 0]), s]
                        t1 = AT[np.uint64(LKA[li, 1]), s]
                        t2 = AT[np.uint64(LKA[li, 2]), s]
                        u0 = 1.0 - t0
                        u1 = 1.0 - t1
                        u2 = 1.0 - t2
                        w0 = u0 * u1 * u2
                        w1 = u0 * u1 * t2
                        w2 = u0 * t1 * u2
                        w3 = u0 * t1 * t2
                        w4 = t0 * u1 * u2
                        w5 = t0 * u1 * t2
                        w6 = t0 * t1 * u2
                        w7 = t0 * t1 * t2
                        for j in range(nout):
                            b_ = np.uint64(bq + j)
                            VO[s, j] = (w0 * data[b_] + w1 * data[b_ + c1] + w2 * data[b_ + c2]
                                        + w3 * data[b_ + c3] + w4 * data[b_ + c4] + w5 * data[b_ + c5]
                                        + w6 * data[b_ + c6] + w7 * data[b_ + c7])
                    else:
                        for corner in range(nc):
                            w = 1.0
                            for k in range(nax):
                                if (corner >> k) & 1:
                                    w *= AT[np.uint64(LKA[li, k]), s]
                                else:
                                    w *= 1.0 - AT[np.uint64(LKA[li, k]), s]
                            WT[corner, s] = w
                        for j in range(nout):
                            v = 0.0
                            for corner in range(nc):
                                v += WT[corner, s] * data[np.uint64(bq + j + COFF[corner])]
                            VO[s, j] = v
                # pass 2, per output over the chunk: mirror sign and routing (a skipped state has a
                # zero value, which adds nothing -- only the Mach-factor assignment must test it)
                for j in range(nout):
                    o = o0 + j
                    if OI[o, OI_ODD] == 1:
                        for s in range(m):
                            VO[s, j] *= SG[s]
                    if OI[o, OI_NEG] == 1:
                        for s in range(m):
                            VO[s, j] = -VO[s, j]
                    mv = OI[o, OI_MULT]
                    if mv >= 0:
                        for s in range(m):
                            VO[s, j] *= VAR[mv, s]
                    kind = OI[o, OI_KIND]
                    ocl = OI[o, OI_CELL]
                    oco = OI[o, OI_COEF]
                    if kind == OUT_ADD:
                        for s in range(m):
                            CELL[ocl, oco, s] += VO[s, j]
                    elif kind == OUT_MACH:
                        for s in range(m):
                            if SG[s] != 0.0:
                                KF[ocl, oco, s] = VO[s, j]
                    elif kind == OUT_ANGLE_WB:
                        for s in range(m):
                            GA[0, s] += VO[s, j]
                    elif kind == OUT_ANGLE_HT:
                        for s in range(m):
                            GA[1, s] += VO[s, j]
                    else:  # OUT_PROP: increment and its rolling/yawing moments (eqs 3.39-3.42)
                        of = OF[o]
                        for s in range(m):
                            CELL[ocl, oco, s] += VO[s, j]
                        if oco == 2:  # CL -> Cl
                            for s in range(m):
                                CELL[ocl, 3, s] -= VO[s, j] * of
                        elif oco == 0:  # CD -> Cn
                            for s in range(m):
                                CELL[ocl, 5, s] += VO[s, j] * of
        # ---------------------------------------------------------------- sums and frames
        # Mach factor on the declared effects (3.5.7): mach cell += (K - 1) * scaled cell
        for t in range(mq.shape[0]):
            q = mq[t]
            j = mj[t]
            cc = mach_comp[q]
            sc = mach_src[q]
            dc = mach_dst[q]
            for s in range(m):
                CELL[dc, j, s] += (KF[cc, j, s] - 1.0) * CELL[sc, j, s]
        # totals: per coefficient, the written cells in ascending order (the order of a sum over
        # every cell; the skipped ones are exact zeros)
        for j in range(6):
            for s in range(m):
                TOT[j, s] = 0.0
        for u in range(npair):
            cl = pcell[u]
            j = pcoef[u]
            for s in range(m):
                TOT[j, s] += CELL[cl, j, s]
        for s in range(m):
            i = c0 + s
            for cc in range(ncomp):
                LOC[i, cc, 0] = VAR[cavar[cc], s]
                LOC[i, cc, 1] = VAR[cbvar[cc], s]
            cd = TOT[0, s]
            cy = TOT[1, s]
            cL = TOT[2, s]
            cl_ = TOT[3, s]
            cm = TOT[4, s]
            cn = TOT[5, s]
            ca = AB[0, s]
            sa = AB[1, s]
            cb = AB[2, s]
            sb = AB[3, s]
            cx, cyb, cz, clb, cmb, cnb = wind_to_body_j(cd, cy, cL, cl_, cm, cn, ca, sa, cb, sb, b, c)
            clb, cmb, cnb = transfer_j(cx, cyb, cz, clb, cmb, cnb, geo[G_MRP], geo[G_MRP + 1], geo[G_MRP + 2], b, c)
            B[i, 0] = cx
            B[i, 1] = cyb
            B[i, 2] = cz
            B[i, 3] = clb
            B[i, 4] = cmb
            B[i, 5] = cnb
            w0, w1, w2, w3, w4, w5 = body_to_wind_j(cx, cyb, cz, clb, cmb, cnb, ca, sa, cb, sb, b, c)
            W[i, 0] = w0
            W[i, 1] = w1
            W[i, 2] = w2
            W[i, 3] = w3
            W[i, 4] = w4
            W[i, 5] = w5
            # moment-transfer cell (last): the difference, so that the breakdown sums to W
            CELL[ncell - 1, 3, s] = w3 - cl_
            CELL[ncell - 1, 4, s] = w4 - cm
            CELL[ncell - 1, 5, s] = w5 - cn
            s0, s1, s2, s3, s4, s5 = wind_to_stability_j(w0, w1, w2, w3, w4, w5, cb, sb, b, c)
            ST[i, 0] = s0
            ST[i, 1] = s1
            ST[i, 2] = s2
            ST[i, 3] = s3
            ST[i, 4] = s4
            ST[i, 5] = s5
            if want_bd:
                for u in range(npair):
                    BD[i, pcell[u], pcoef[u]] = CELL[pcell[u], pcoef[u], s]
                for j in range(3, 6):
                    BD[i, ncell - 1, j] = CELL[ncell - 1, j, s]
