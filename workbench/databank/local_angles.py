"""Local aerodynamic angles of the airplane components (thesis 2.12 and 3.5.3, eqs 3.20-3.38).

Positions are body axes relative to the CoG of the mass case: ``x`` forward, ``y`` right, ``z``
down [m]. The thesis measures its distances in the structural system (x aft, z up, thesis 2.2), so
its Δx_ref is ``-x`` here and its Δz_ref is ``-z``. With that mapping the kinematic increments are
the small-angle rigid-body velocity ``ω × r`` divided by TAS:

* Δα_p = p y / TAS (3.32),  Δα_q = -q x / TAS = Δx_ref q / TAS (3.25, 3.33)
* Δβ_p = -p z / TAS = Δz_ref p / TAS (3.28, 3.36),  Δβ_r = r x / TAS = -Δx_ref r / TAS (3.29, 3.37)

The rate-of-angle lag terms (3.26, 3.30, 3.34, 3.38) follow the downwash/sidewash time-lag model
of thesis 2.12: the flow reaching a point Δx_ref aft of the CoG left the wing Δx_ref/TAS earlier,
so Δα_α̇ = k α̇ Δx_ref / TAS and Δβ_β̇ = k β̇ Δx_ref / TAS. ``k`` is the lag gain of the component
(dε/dα for the horizontal tail, dσ/dβ for the vertical tail); k = 1 is the literal thesis form.
The sign of the printed lag equations is not legible in the thesis source; the sign used here is
the one of the downwash-lag model (a tail aft of the CoG sees a *larger* angle while α rises).

Gusts (3.20, 3.21): Δα_gust = arctan(w_g / TAS), Δβ_gust = arcsin(v_g / TAS), where the thesis's
w_g, v_g are the gust velocities that raise α and β. The workbench inputs are the wind (air-mass)
velocities in body axes, so w_g = -wind_w (an updraft is a negative w in Z-down axes) and
v_g = -wind_v (a wind from the right raises β).

Validity: small rate-induced angles (|ω r| << TAS), quasi-steady flow (thesis 3.6).
All functions take scalars or numpy arrays (angles in radians) and are jitted by the kernel.
"""

from __future__ import annotations

import numpy as np


def gust_angles(wind_v, wind_w, tas):
    """Gust contributions (Δα_gust, Δβ_gust) [rad], eqs 3.20-3.21, from air-mass velocities [m/s]."""
    return np.arctan(-wind_w / tas), np.arcsin(-wind_v / tas)


def rate_alpha_increment(p, q, alpha_dot, x, y, tas, lag_gain):
    """Local angle-of-attack increment [rad] at a point (x, y) from p, q [rad/s] and α̇ [rad/s].

    Δα = p y / TAS (3.32) - q x / TAS (3.25, 3.33) - k α̇ x / TAS (3.26, 3.34).
    """
    return (p * y - q * x - lag_gain * alpha_dot * x) / tas


def rate_beta_increment(p, r, beta_dot, x, z, tas, lag_gain):
    """Local sideslip increment [rad] at a point (x, z) from p, r [rad/s] and β̇ [rad/s].

    Δβ = -p z / TAS (3.28, 3.36) + r x / TAS (3.29, 3.37) - k β̇ x / TAS (3.30, 3.38).
    """
    return (r * x - p * z - lag_gain * beta_dot * x) / tas


def height_above_ground_sc(h_cog, x, y, z, sin_phi, cos_phi, sin_theta, cos_theta):
    """:func:`height_above_ground` given the sines and cosines of the Euler angles."""
    return h_cog + x * sin_theta - y * sin_phi * cos_theta - z * cos_phi * cos_theta


def height_above_ground(h_cog, x, y, z, phi, theta):
    """Height above ground [m] of a body point (x, y, z) relative to the CoG at CoG height ``h_cog``.

    h = h_cog + x sin(θ) - y sin(φ) cos(θ) - z cos(φ) cos(θ): the Earth-down component of the
    body vector rotated by the Euler angles (thesis 3.1: θ gives the height of the horizontal tail).
    """
    return height_above_ground_sc(h_cog, x, y, z, np.sin(phi), np.cos(phi), np.sin(theta), np.cos(theta))
