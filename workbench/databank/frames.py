"""Reference-frame conversions of aerodynamic coefficients (thesis 3.2, eqs 3.1-3.14).

Coefficient sets are ordered ``(force_x, force_y, force_z, roll, pitch, yaw)``:

* wind frame: ``(CD, CY, CL, Cl, Cm, Cn)`` -- drag positive aft along -X_w, side force along +Y_w,
  lift positive along -Z_w (thesis 2.2);
* stability frame: ``(CD_s, CY_s, CL_s, Cl_s, Cm_s, Cn_s)`` -- the same sign conventions in the
  stability axes, obtained from the wind frame by the sideslip rotation R_ws (eq 3.1);
* body frame: ``(CX, CY, CZ, Cl, Cm, Cn)`` -- force coefficients along +X_b (forward), +Y_b (right),
  +Z_b (down), moments about those axes (eqs 3.8-3.14).

Moments are made dimensionless with the span b (roll, yaw) and the MAC c (pitch), so rotating them
needs the ratios b/c and c/b (thesis: "the wing span and the chord length are used to
nondimensionalize").

Every function here is the exact rotation R_ws (3.1) or R_sb (the alpha rotation of 3.8), or its
transpose, applied to the force and moment vectors; wind -> body is their product R_wb (3.8).
Where the printed eqs 3.5, 3.12 and 3.14 drop a sign or a cos/sin factor (OCR of the thesis), the
full matrix product is used: e.g. Cl_b = Cl cos(a) cos(b) - Cm (c/b) cos(a) sin(b) - Cn sin(a).
Valid for any alpha, beta (radians). Each rotation is written once, as a ``*_sc`` function of the
cosines and sines of the angles (plain arithmetic: the numba kernel jits these unchanged and computes
the four trigonometric values once per state for all its frame changes); the angle forms below call
them and take scalars or numpy arrays.
"""

from __future__ import annotations

import numpy as np


def wind_to_stability_sc(CD, CY, CL, Cl, Cm, Cn, cb, sb, b, c):
    """Wind -> stability frame, eqs 3.2-3.7, given cos/sin of the sideslip (rotation R_ws, eq 3.1)."""
    return (
        CD * cb + CY * sb,               # (3.2)
        CY * cb - CD * sb,               # (3.3)
        CL,                              # (3.4)
        Cl * cb - Cm * (c / b) * sb,     # (3.5), sign from R_ws
        Cm * cb + Cl * (b / c) * sb,     # (3.6)
        Cn,                              # (3.7)
    )


def wind_to_stability(CD, CY, CL, Cl, Cm, Cn, beta, b, c):
    """Wind -> stability frame, eqs 3.2-3.7 (rotation R_ws of eq 3.1 by the sideslip ``beta`` [rad])."""
    return wind_to_stability_sc(CD, CY, CL, Cl, Cm, Cn, np.cos(beta), np.sin(beta), b, c)


def stability_to_wind(CDs, CYs, CLs, Cls, Cms, Cns, beta, b, c):
    """Stability -> wind frame (R_ws transposed)."""
    cb = np.cos(beta)
    sb = np.sin(beta)
    return (
        CDs * cb - CYs * sb,
        CYs * cb + CDs * sb,
        CLs,
        Cls * cb + Cms * (c / b) * sb,
        Cms * cb - Cls * (b / c) * sb,
        Cns,
    )


def stability_to_body(CDs, CYs, CLs, Cls, Cms, Cns, alpha):
    """Stability -> body frame: rotation by the angle of attack ``alpha`` [rad] about Y (eq 3.8)."""
    ca = np.cos(alpha)
    sa = np.sin(alpha)
    return (
        CLs * sa - CDs * ca,
        CYs,
        -CLs * ca - CDs * sa,
        Cls * ca - Cns * sa,
        Cms,
        Cls * sa + Cns * ca,
    )


def body_to_stability(CX, CY, CZ, Cl, Cm, Cn, alpha):
    """Body -> stability frame (transpose of the alpha rotation)."""
    ca = np.cos(alpha)
    sa = np.sin(alpha)
    return (
        -(CX * ca + CZ * sa),
        CY,
        CX * sa - CZ * ca,
        Cl * ca + Cn * sa,
        Cm,
        Cn * ca - Cl * sa,
    )


def wind_to_body_sc(CD, CY, CL, Cl, Cm, Cn, ca, sa, cb, sb, b, c):
    """Wind -> body frame, eqs 3.9-3.14, given cos/sin of alpha (``ca``, ``sa``) and beta (``cb``, ``sb``).

    CX = sin(a) CL - cos(a) cos(b) CD - cos(a) sin(b) CY       (3.9)
    CY_b = CY cos(b) - CD sin(b)                               (3.10)
    CZ = -cos(a) CL - cos(b) sin(a) CD - sin(a) sin(b) CY      (3.11)
    Cl_b = cos(a) [Cl cos(b) - Cm (c/b) sin(b)] - Cn sin(a)    (3.12)
    Cm_b = Cl (b/c) sin(b) + Cm cos(b)                         (3.13)
    Cn_b = sin(a) [Cl cos(b) - Cm (c/b) sin(b)] + Cn cos(a)    (3.14)
    """
    cls = Cl * cb - Cm * (c / b) * sb
    return (
        sa * CL - ca * cb * CD - ca * sb * CY,
        CY * cb - CD * sb,
        -ca * CL - cb * sa * CD - sa * sb * CY,
        ca * cls - Cn * sa,
        Cl * (b / c) * sb + Cm * cb,
        sa * cls + Cn * ca,
    )


def wind_to_body(CD, CY, CL, Cl, Cm, Cn, alpha, beta, b, c):
    """Wind -> body frame, eqs 3.9-3.14: R_wb = R_sb R_ws (eq 3.8); angles in radians."""
    return wind_to_body_sc(CD, CY, CL, Cl, Cm, Cn, np.cos(alpha), np.sin(alpha), np.cos(beta), np.sin(beta), b, c)


def body_to_wind_sc(CX, CY, CZ, Cl, Cm, Cn, ca, sa, cb, sb, b, c):
    """Body -> wind frame (R_wb of eq 3.8 transposed), given cos/sin of alpha and beta."""
    cds = -(CX * ca + CZ * sa)
    cls = Cl * ca + Cn * sa
    return (
        cds * cb - CY * sb,
        CY * cb + cds * sb,
        CX * sa - CZ * ca,
        cls * cb + Cm * (c / b) * sb,
        Cm * cb - cls * (b / c) * sb,
        Cn * ca - Cl * sa,
    )


def body_to_wind(CX, CY, CZ, Cl, Cm, Cn, alpha, beta, b, c):
    """Body -> wind frame (R_wb of eq 3.8 transposed); angles in radians."""
    return body_to_wind_sc(CX, CY, CZ, Cl, Cm, Cn, np.cos(alpha), np.sin(alpha), np.cos(beta), np.sin(beta), b, c)


def transfer_moments(CX, CY, CZ, Cl, Cm, Cn, dx, dy, dz, b, c):
    """Move body-frame moment coefficients from the moment reference point to the CoG.

    M_cg = M_ref + (r_ref - r_cg) x F, with ``(dx, dy, dz) = r_ref - r_cg`` in body axes [m]
    (X forward, Y right, Z down) and F = (CX, CY, CZ) q S. Returns ``(Cl, Cm, Cn)`` about the CoG.
    """
    return (
        Cl + (dy * CZ - dz * CY) / b,
        Cm + (dz * CX - dx * CZ) / c,
        Cn + (dx * CY - dy * CX) / b,
    )
