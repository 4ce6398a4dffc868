"""Stagnation-line (0-D) icing heat balance of a cylinder: the Aircraft Icing Handbook "standard computational model".

Source
------
Heinrich et al., Aircraft Icing Handbook DOT/FAA/CT-88/8-1 (1991, 1993 update) §2, eqs. 2-34..2-51, as transcribed
in IA:content/basics/intermediate_merged_handbook.md (THEORY.md §5, §10). ``model="aih"`` (default) is that model
as printed: stagnation HTC of a cylinder Nu_D = 1.14 Pr^0.4 Re_D^0.5 (Kreith, the handbook's ref. 2-45), air
properties at the film temperature (T + T_f)/2, sea-level static pressure, every term evaluated at
T_surf = T_f (eq. 2-51 procedure; T_surf iterated only if n leaves [0, 1]):
Q_freeze = n m L_f (2-37), Q_aero = h r V^2/(2 c_p) (2-38) with r = 1 because the edge of a stagnation line is at
the total temperature (AIAA 2002 eq. 17 at M_e = 0), Q_KE = m V^2/2 (2-39), Q_conv = h (T_surf - T_inf) (2-42),
Q_warm = m c_w (T_surf - T_inf) (2-43) with c_w of supercooled water at T_inf (Pruppacher & Klett; the
tables imply it, ``water_cp``), m_evap = (h/c_p)(Pr/Sc)^0.667 (B1/B2) (2-44..2-47) with the boundary-layer
edge state (p0, T0) and the free stream saturated over ice, m = beta0 LWC V; beta0 from the handbook's Fig. 2-43
(caller-supplied curve) at the L&B modified inertia parameter K0 with the cylinder radius (Table 2-3, eqs. 2-6,
2-8, lambda/lambda_s from eq. 2-10), or Anderson CR-2004-212875 eq. 3.13 (``beta0_convention``).
``model="messinger"`` runs the accretion solver's own per-CV kernel (``thermo._solve_cv``: r = Pr^1/2,
Chilton-Colburn evaporation of AIAA 2002 eq. 27, ambient saturated over water) for comparison.
Validity: AIH Tables 2-5..2-8 range (V 70-130 m/s, MVD 20-80 um, LWC 0.1-5 g/m^3, T -26..-2 C); laminar
stagnation line only.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import properties as pr
from .thermo import _solve_cv

P_SEA_LEVEL = 101325.0


def lambda_ratio(re: float) -> float:
    """Range-parameter ratio lambda/lambda_s, Anderson CR-2004-212875 eq. 3.12 (1 for Re <= 0.752)."""
    if re <= 0.752:
        return 1.0
    return 1.0 / (0.8388 + 0.001483 * re + 0.1847 * np.sqrt(re))


def k0_modified(k: float, re: float) -> float:
    """Modified inertia parameter K0 = 1/8 + (lambda/lambda_s)(K - 1/8), L&B eq. 40 / Anderson eq. 3.8."""
    return 0.125 + lambda_ratio(re) * (k - 0.125) if k > 0.125 else k


def beta0_anderson(k0: float) -> float:
    """Stagnation collection efficiency beta0 = 1.4 (K0-1/8)^0.84 / (1 + 1.4 (K0-1/8)^0.84), Anderson eq. 3.13."""
    if k0 <= 0.125:
        return 0.0
    a = 1.4 * (k0 - 0.125) ** 0.84
    return a / (1.0 + a)


@dataclass
class StagnationBalance:
    """Stagnation-line freezing fraction and energy terms (W/m^2; percentages of the total source)."""

    freezing_fraction: float
    surface_temperature: float
    beta0: float
    htc: float
    q_aero: float
    q_freeze: float
    q_ke: float
    q_conv: float
    q_evap: float
    q_warm: float

    def percentages(self) -> dict[str, float]:
        src = self.q_aero + self.q_freeze + self.q_ke
        snk = self.q_conv + self.q_evap + self.q_warm
        return {"src_aero_heating": 100 * self.q_aero / src, "src_droplet_freezing": 100 * self.q_freeze / src,
                "src_droplet_KE": 100 * self.q_ke / src, "sink_convection": 100 * self.q_conv / snk,
                "sink_evaporation": 100 * self.q_evap / snk, "sink_droplet_warming": 100 * self.q_warm / snk}


def lambda_ratio_aih(re: float) -> float:
    """Range-parameter ratio lambda/lambda_s, AIH eq. 2-10 (Bragg): 18 [Re^-2/3 - (sqrt6/Re) atan(Re^1/3/sqrt6)]."""
    if re <= 1e-6:
        return 1.0
    s6 = np.sqrt(6.0)
    return float(18.0 * (re ** (-2.0 / 3.0) - s6 / re * np.arctan(re ** (1.0 / 3.0) / s6)))


def _aih_evaporation(h: float, ts: float, t_static: float, p_static: float, p0: float, t0: float,
                     prn: float, sc: float, rh: float, ambient_vapour: str) -> float:
    """AIH eqs. 2-44..2-47: m_evap = g dB, g = (h/cp)(Pr/Sc)^0.667, dB = B1/B2,
    B1 = p_v,surf/T_surf - (p0/p_inf)(p_v,inf/T_inf), B2 = (1/0.622)(p0/T0) - p_v,surf/T_surf, with p0, T0 the
    boundary-layer edge state (the total state at a stagnation line). p_v,surf over water at T_surf >= T_m and
    over ice below; p_v,inf = RH e_sat(T_inf) over water or over ice (``ambient_vapour``)."""
    pvs = float(pr.e_sat(ts))
    e_amb = pr.e_sat_ice(t_static) if ambient_vapour == "ice" else pr.e_sat_water(t_static)
    pvi = rh / 100.0 * float(e_amb)
    b1 = pvs / ts - p0 / p_static * pvi / t_static
    b2 = p0 / t0 / pr.MW_RATIO - pvs / ts
    return max(h / pr.CP_AIR * (prn / sc) ** 0.667 * b1 / b2, 0.0)


def cylinder_stagnation(v: float, t_static: float, lwc_gm3: float, mvd_um: float, diameter: float = 0.2,
                        p_static: float = P_SEA_LEVEL, rh: float = 100.0,
                        beta0: float | None = None, beta0_convention: str = "lb",
                        beta0_curve: tuple | None = None, model: str = "aih",
                        ambient_vapour: str = "ice", water_cp: str = "ambient") -> StagnationBalance:
    """Stagnation-line balance of a cylinder (module docstring).

    Parameters
    ----------
    v : airspeed, m/s; t_static : K; lwc_gm3 : g/m^3; mvd_um : drop diameter, um; diameter : m.
    beta0 : override the stagnation collection efficiency (e.g. from the trajectory solver).
    beta0_convention : "lb" = Anderson eq. 3.13 at the L&B (radius-based) K0, which reproduces L&B Table II at
        phi = 0; "aih_fig2_43" = Anderson eq. 3.13 at 2 K0 (THEORY.md §10 "convention trap" reading of AIH
        Fig. 2-43); "curve" = interpolate ``beta0_curve = (K0s, beta0s)`` (e.g. the digitised AIH Fig. 2-43,
        read by the caller from the reference folder) linearly at the L&B radius-based K0 -- the handbook's own
        beta0 source for its Tables 2-5..2-8 (Table 2-3: characteristic length = radius; eqs. 2-6, 2-8).
    model : "aih" = the handbook's standard computational model as printed (eqs. 2-34..2-51): every term at
        T_surf = T_f, Q_aero = h r V^2/(2 cp) with r = 1 (at a stagnation line the edge is at the total
        temperature, so the recovery temperature is T0 whatever the recovery factor: AIAA 2002 eq. 17 at
        M_e = 0; the table shares give r = 1.01 +- 0.07 from Q_aero/Q_conv), Q_conv = h (T_surf - T_inf),
        evaporation by eqs. 2-44..2-47, n from eq. 2-51, and T_surf iterated only if n leaves [0, 1];
        "messinger" = the accretion solver's own per-CV kernel (``thermo._solve_cv``, recovery r = Pr^1/2,
        Chilton-Colburn evaporation of AIAA 2002 eq. 27).
    ambient_vapour : "ice" or "water" saturation of the free stream for the AIH evaporation term. The table
        shares fix it: the implied driving potential dB (Q_evap/Q_conv) is matched to a median +1 % with
        saturation over ice and -7 % over water (report section 3).
    water_cp : specific heat of the impinging water in Q_warm (eq. 2-43) for ``model="aih"``: "ambient" =
        c_w of supercooled water at the static temperature (``properties.cp_water_supercooled``, Pruppacher &
        Klett); "constant" = 4218 J/(kg K) (0 C). The table's own shares fix it independently of h and beta0:
        Q_warm/Q_freeze = c_w dT/(n L_f), so n pct_warm/pct_freeze = c_w dT/L_f; over the 21 rows at -26 C its
        median is 1.054 times the constant-c_w value (4218 x 26/3.34e5), and Pruppacher & Klett at -26 C give
        4447/4218 = 1.054; at -6 C the table gives 0.99, P&K 1.006 (report section 3).
    """
    tf = 0.5 * (t_static + pr.T_MELT)
    mu_f, k_f = float(pr.mu_air(tf)), float(pr.k_air(tf))
    prn = mu_f * pr.CP_AIR / k_f
    rho_f = p_static / (pr.R_AIR * tf)
    re_d = rho_f * v * diameter / mu_f
    h = k_f / diameter * 1.14 * prn**0.4 * re_d**0.5
    if beta0 is None:
        mu = float(pr.mu_air(t_static))
        rho = p_static / (pr.R_AIR * t_static)
        d = mvd_um * 1e-6
        k = pr.RHO_WATER * d**2 * v / (18.0 * mu * 0.5 * diameter)
        re = rho * v * d / mu
        if beta0_convention == "lb":
            beta0 = beta0_anderson(k0_modified(k, re))
        elif beta0_convention == "aih_fig2_43":
            beta0 = beta0_anderson(2.0 * k0_modified(k, re))
        elif beta0_convention == "curve":
            if beta0_curve is None:
                raise ValueError("beta0_convention='curve' needs beta0_curve=(K0s, beta0s)")
            k0 = 0.125 + lambda_ratio_aih(re) * (k - 0.125) if k > 0.125 else k
            beta0 = float(np.interp(k0, np.asarray(beta0_curve[0], float), np.asarray(beta0_curve[1], float)))
        else:
            raise ValueError(f"unknown beta0 convention {beta0_convention!r}")
    mach = v / np.sqrt(pr.GAMMA * pr.R_AIR * t_static)
    t0 = t_static * (1 + 0.2 * mach**2)
    p0 = p_static * (t0 / t_static) ** 3.5
    sc = mu_f / (rho_f * float(pr.d_vapour(tf, p_static)))
    m = beta0 * lwc_gm3 * 1e-3 * v
    if water_cp == "ambient":
        c_w = float(pr.cp_water_supercooled(t_static))
    elif water_cp == "constant":
        c_w = pr.CP_WATER
    else:
        raise ValueError(f"unknown water_cp {water_cp!r} (ambient or constant)")
    if model == "aih":
        q_aero = h * v**2 / (2 * pr.CP_AIR)
        q_ke = m * v**2 / 2

        def balance(ts: float, n: float) -> tuple[float, float]:
            """(sources - sinks, m_evap) at T_surf = ts and freezing fraction n (eqs. 2-37..2-51)."""
            me = min(_aih_evaporation(h, ts, t_static, p_static, p0, t0, prn, sc, rh, ambient_vapour), m)
            lat = pr.L_SUBLIMATION if ts < pr.T_MELT else pr.L_VAPOUR
            src = n * m * (pr.L_FUSION + pr.CP_ICE * max(pr.T_MELT - ts, 0.0)) + q_aero + q_ke
            snk = h * (ts - t_static) + m * c_w * (max(ts, pr.T_MELT) - t_static) + me * lat
            return src - snk, me

        r0, _ = balance(pr.T_MELT, 0.0)
        nf = -r0 / (m * pr.L_FUSION) if m > 0 else 0.0
        ts = pr.T_MELT
        if nf > 1.0 or nf < 0.0:
            nf = 1.0 if nf > 1.0 else 0.0
            lo, hi = (t_static - 60.0, pr.T_MELT) if nf == 1.0 else (pr.T_MELT, t0 + 60.0)
            for _ in range(80):
                mid = 0.5 * (lo + hi)
                if (balance(mid, nf)[0] > 0.0) == (nf == 1.0):
                    lo = mid
                else:
                    hi = mid
            ts = 0.5 * (lo + hi)
        _, me = balance(ts, nf)
        lat = pr.L_SUBLIMATION if ts < pr.T_MELT else pr.L_VAPOUR
        tstar = max(ts, pr.T_MELT)
        return StagnationBalance(
            freezing_fraction=float(nf), surface_temperature=float(ts), beta0=float(beta0), htc=float(h),
            q_aero=float(q_aero), q_freeze=float(nf * m * (pr.L_FUSION + pr.CP_ICE * (pr.T_MELT - min(ts, pr.T_MELT)))),
            q_ke=float(q_ke), q_conv=float(h * (ts - t_static)), q_evap=float(me * lat),
            q_warm=float(m * c_w * (tstar - t_static)))
    if model != "messinger":
        raise ValueError(f"unknown model {model!r}")
    r = np.sqrt(prn)
    trec = t_static + r * v**2 / (2 * pr.CP_AIR)
    le23 = (sc / prn) ** (2.0 / 3.0)
    ce = pr.MW_RATIO / (p0 * pr.CP_AIR * le23)
    ee = rh / 100 * float(pr.e_sat_water(t_static)) * p0 / p_static
    ts, nf, ma, me, _ = _solve_cv(h, 1.0, trec, m, 0.0, t_static, t_static, v**2, ce, t0, ee)
    lat = pr.L_SUBLIMATION if ts < pr.T_MELT else pr.L_VAPOUR
    tstar = max(ts, pr.T_MELT)
    return StagnationBalance(
        freezing_fraction=float(nf), surface_temperature=float(ts), beta0=float(beta0), htc=float(h),
        q_aero=float(h * (trec - t_static)), q_freeze=float(nf * m * (pr.L_FUSION + pr.CP_ICE * (pr.T_MELT - ts))),
        q_ke=float(m * v**2 / 2), q_conv=float(h * (ts - t_static)), q_evap=float(me * lat),
        q_warm=float(m * pr.CP_WATER * (tstar - t_static)))
