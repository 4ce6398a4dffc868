"""Air, water and ice properties for the accretion model.

Sources
-------
* Air conductivity, viscosity and water-vapour diffusivity: NASA/CR-2004-212875 (Anderson, Manual of Scaling
  Methods) App. A fits, as quoted in THEORY.md §5:
  k_a = -0.0147486 + 0.00235815 sqrt(T) W/(m K);  mu_a = 1e-5 / (0.12764 + 124.38/T) kg/(m s);
  D_v = 0.211e-4 (T/273.15)^1.94 (101320/p) m^2/s.  Valid ~ 200-320 K.
* Saturation vapour pressure: Buck (1981) over water and over ice (THEORY.md §5, [R, textbook]),
  valid -80..+50 C (water) / -80..0 C (ice).
* Constants: c_p air 1006 J/(kg K), R_air 287.05, c_w 4218 (supercooled water at 0 C), c_i 2050,
  L_f 3.34e5, L_v 2.50e6, L_s = L_f + L_v (J/kg); T_m = 273.15 K; rho_ice = 917 kg/m^3
  (LEWICE, CR-1999-208690).
* Specific heat of (supercooled) liquid water vs temperature, for the AIH stagnation model only
  (``cp_water_supercooled``): Pruppacher & Klett, Microphysics of Clouds and Precipitation (2nd ed. 1997)
  §3.3, c_w = 0.9979 + 3.1e-6 (T_C - 35)^2 + 3.8e-9 (T_C - 35)^4 cal/(g K), a fit to Angell et al. (1982);
  valid -37..35 C. It gives 4218 J/(kg K) at 0 C and 4447 at -26 C (the IAPWS G12-15 supercooled-water
  formulation gives 4218 and 4589). The accretion kernel keeps c_w constant, as LEWICE does (THEORY.md §5:
  "properties are constant except air density").
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

CP_AIR = 1006.0
R_AIR = 287.05
GAMMA = 1.4
CP_WATER = 4218.0
CP_ICE = 2050.0
L_FUSION = 3.34e5
L_VAPOUR = 2.50e6
L_SUBLIMATION = L_FUSION + L_VAPOUR
T_MELT = 273.15
RHO_ICE = 917.0
RHO_WATER = 1000.0
MW_RATIO = 0.622  # M_water / M_air


def cp_water_supercooled(t: ArrayLike) -> NDArray[np.float64]:
    """Specific heat of liquid (supercooled) water, J/(kg K), Pruppacher & Klett (1997) §3.3; -37..35 C."""
    tc = np.asarray(t, dtype=float) - 273.15
    return (0.9979 + 3.1e-6 * (tc - 35.0) ** 2 + 3.8e-9 * (tc - 35.0) ** 4) * 4186.8


def k_air(t: ArrayLike) -> NDArray[np.float64]:
    """Air thermal conductivity, W/(m K) (CR-2004-212875 eq. A.3)."""
    return -0.0147486 + 0.00235815 * np.sqrt(np.asarray(t, dtype=float))


def mu_air(t: ArrayLike) -> NDArray[np.float64]:
    """Air dynamic viscosity, kg/(m s) (CR-2004-212875 eq. A.24)."""
    return 1e-5 / (0.12764 + 124.38 / np.asarray(t, dtype=float))


def d_vapour(t: ArrayLike, p: ArrayLike) -> NDArray[np.float64]:
    """Diffusivity of water vapour in air, m^2/s (CR-2004-212875 eq. A.4)."""
    return 0.211e-4 * (np.asarray(t, dtype=float) / 273.15) ** 1.94 * (101320.0 / np.asarray(p, dtype=float))


def prandtl(t: ArrayLike) -> NDArray[np.float64]:
    """Pr = mu c_p / k."""
    return mu_air(t) * CP_AIR / k_air(t)


def e_sat_water(t: ArrayLike) -> NDArray[np.float64]:
    """Saturation vapour pressure over (supercooled) water, Pa (Buck 1981)."""
    tc = np.asarray(t, dtype=float) - 273.15
    return 611.21 * np.exp((18.678 - tc / 234.5) * tc / (257.14 + tc))


def e_sat_ice(t: ArrayLike) -> NDArray[np.float64]:
    """Saturation vapour pressure over ice, Pa (Buck 1981)."""
    tc = np.asarray(t, dtype=float) - 273.15
    return 611.15 * np.exp((23.036 - tc / 333.7) * tc / (279.82 + tc))


def e_sat(t: ArrayLike) -> NDArray[np.float64]:
    """Saturation vapour pressure over the surface phase: ice below T_m, water above."""
    t = np.asarray(t, dtype=float)
    return np.where(t < T_MELT, e_sat_ice(t), e_sat_water(t))
