"""Build-up effects of thesis 3.5/3.6 on small analytic databanks, totals checked in closed form."""

from __future__ import annotations

import numpy as np
import pytest

from workbench.databank import DatabankError, Term, make_table
from workbench.databank.synthetic import full_state_batch, synthetic_databank
from workbench.databank.tables import grid

from . import _helpers as h

ALT = 4000.0  # far above ground: no ground effect
BETA = np.array([0.0, 2.0, 5.0, 10.0])
DEFL = np.array([-20.0, -10.0, 0.0, 10.0, 20.0])
RUD = np.array([0.0, 10.0, 20.0])


def cell(res, comp, effect, coef, i=0):
    return float(res.breakdown.sel(component=comp, effect=effect, coefficient=coef)[i])


def test_linear_lift_curve_total_in_closed_form():
    db = h.baseline_db()
    alpha = np.linspace(-5.0, 19.0, 41)
    res = db.evaluate(h.geometry(), alpha_deg=alpha, flap_deg=10.0, mach=0.2, altitude_m=ALT)
    CL = sum(h.lift(c, alpha, 10.0) for c in h.LIFT)
    np.testing.assert_allclose(res.wind["CL"], CL, atol=1e-12)
    a = np.radians(alpha)
    CD = 5 * 0.02 + 5 * 0.001 * alpha + 5 * 0.0005 * 10.0
    np.testing.assert_allclose(res.body["CX"], np.sin(a) * CL - np.cos(a) * CD, atol=1e-12)   # eq 3.9, beta 0
    np.testing.assert_allclose(res.body["CZ"], -np.cos(a) * CL - np.sin(a) * CD, atol=1e-12)  # eq 3.11
    qS = res.air["dynamic_pressure_pa"] * 40.0
    np.testing.assert_allclose(res.forces_wind["L_N"] / qS, CL, atol=1e-12)
    np.testing.assert_allclose(res.forces_body["M_Nm"] / (qS * 2.0), res.body["Cm"], atol=1e-12)
    assert res.extrapolation.empty


def test_breakdown_sums_to_totals_and_asymmetric_flap_uses_mean():
    db = h.baseline_db()
    res = db.evaluate(h.geometry(mrp=(0.5, 0.0, -0.3)), alpha_deg=[1.0, 7.0], flap_left_deg=10.0, flap_right_deg=20.0,
                      mach=0.2, altitude_m=ALT, beta_deg=3.0)
    total = res.breakdown.sum(dim=("component", "effect"))
    np.testing.assert_allclose(total.values, res.wind.values, atol=1e-12)
    assert cell(res, "wing", "baseline", "CL", 1) == pytest.approx(h.lift("wing", 7.0, 15.0), abs=1e-12)


def test_moment_transfer_to_cog():
    db = h.baseline_db()
    g0 = h.geometry()
    g1 = h.geometry(mrp=(0.6, 0.0, -0.2))       # tables referenced 0.6 m ahead, 0.2 m above the CoG
    kw = dict(alpha_deg=[2.0, 9.0], mach=0.25, altitude_m=ALT)
    r0, r1 = db.evaluate(g0, **kw), db.evaluate(g1, **kw)
    cx, cz = r0.body["CX"], r0.body["CZ"]
    np.testing.assert_allclose(r1.body["Cm"], r0.body["Cm"] + (-0.2 * cx - 0.6 * cz) / 2.0, atol=1e-12)
    np.testing.assert_allclose(r1.body[["CX", "CY", "CZ"]], r0.body[["CX", "CY", "CZ"]], atol=1e-14)


def _ss_table(name, s):
    b, a = grid(BETA, np.array([0.0, 4.0]))
    return make_table(name, {"beta_deg": BETA, "alpha_deg": [0.0, 4.0]},
                      {"CD": s * 1e-3 * b, "CY": -s * 0.01 * b, "CL": -s * 2e-4 * b, "Cl": -s * 0.002 * b * (1 + 0.1 * a),
                       "Cm": s * 5e-4 * b, "Cn": s * 0.003 * b}, mirror_axis="beta_deg")


def test_sideslip_mirror_rule_3_5_2():
    db = h.baseline_db([_ss_table("wing_ss", 1.0), _ss_table("vt_ss", 0.5)],
                       [Term("wing", "sideslip", "wing_ss"), Term("vertical_tail", "sideslip", "vt_ss")])
    res = db.evaluate(h.geometry(), alpha_deg=2.0, beta_deg=[4.0, -4.0], mach=0.2, altitude_m=ALT)
    for comp, s in (("wing", 1.0), ("vertical_tail", 0.5)):
        for coef, k in (("CD", 1e-3), ("CL", -2e-4), ("Cm", 5e-4)):       # even: same value
            assert cell(res, comp, "sideslip", coef, 0) == pytest.approx(s * k * 4.0, abs=1e-15)
            assert cell(res, comp, "sideslip", coef, 1) == pytest.approx(s * k * 4.0, abs=1e-15)
        for coef, k in (("CY", -0.01), ("Cn", 0.003), ("Cl", -0.002 * 1.2)):  # odd: opposite sign
            assert cell(res, comp, "sideslip", coef, 0) == pytest.approx(s * k * 4.0, abs=1e-15)
            assert cell(res, comp, "sideslip", coef, 1) == pytest.approx(-s * k * 4.0, abs=1e-15)


def test_sideslip_table_must_vanish_at_zero():
    t = make_table("bad_ss", {"beta_deg": BETA}, {"CY": -0.01 * BETA + 0.001}, mirror_axis="beta_deg")
    with pytest.raises(DatabankError, match=r"table 'bad_ss', axis 'CY'.*not zero at beta_deg = 0"):
        h.baseline_db([t], [Term("wing", "sideslip", "bad_ss")])


def _rudder(name="vt_rud"):
    d, a, m = grid(RUD, h.ALPHA, h.MACH)
    return make_table(name, {"delta_rudder_deg": RUD, "alpha_deg": h.ALPHA, "mach": h.MACH},
                      {"CD": 1e-4 * d, "CY": 0.004 * d * (1 + m), "CL": 1e-5 * d, "Cl": 4e-4 * d,
                       "Cm": -2e-5 * d, "Cn": -0.002 * d * (1 + 0.01 * a)}, mirror_axis="delta_rudder_deg")


def test_rudder_mirror_and_sign_rules_3_5_4():
    db = h.baseline_db([_rudder()], [Term("vertical_tail", "rudder", "vt_rud")])
    res = db.evaluate(h.geometry(), alpha_deg=3.0, rudder_deg=[7.0, -7.0], mach=0.3, altitude_m=ALT)
    for coef, k in (("CD", 1e-4), ("CL", 1e-5), ("Cm", -2e-5)):
        assert cell(res, "vertical_tail", "rudder", coef, 1) == pytest.approx(k * 7.0, abs=1e-15)
    for coef, k in (("CY", 0.004 * 1.3), ("Cl", 4e-4), ("Cn", -0.002 * 1.03)):
        assert cell(res, "vertical_tail", "rudder", coef, 0) == pytest.approx(k * 7.0, abs=1e-15)
        assert cell(res, "vertical_tail", "rudder", coef, 1) == pytest.approx(-k * 7.0, abs=1e-15)
    # rudder left (positive) -> force to the right on the fin? The table sets it; the rule keeps it antisymmetric
    assert res.wind["Cn"][0] == pytest.approx(-res.wind["Cn"][1], abs=1e-15)


def test_mirror_not_allowed_for_aileron():
    t = make_table("ail", {"delta_aileron_deg": [0.0, 10.0]}, {"Cl": [0.0, -0.01]}, mirror_axis="delta_aileron_deg")
    with pytest.raises(DatabankError, match=r"table 'ail', axis 'delta_aileron_deg': effect 'aileron' has no mirror rule"):
        h.baseline_db([t], [Term("wing", "aileron", "ail")])


def _aileron(name="wing_ail"):
    d, a, m = grid(DEFL, h.ALPHA, h.MACH)
    return make_table(name, {"delta_aileron_deg": DEFL, "alpha_deg": h.ALPHA, "mach": h.MACH},
                      {"CD": 1e-5 * d**2 / 20, "CY": 1e-4 * d, "CL": 0.002 * d, "Cl": -0.0015 * d, "Cm": -3e-4 * d,
                       "Cn": 2e-4 * d})


def test_aileron_left_is_mirror_of_right_3_5_5():
    db = h.baseline_db([_aileron()], [Term("wing", "aileron", "wing_ail")])
    g = h.geometry()
    # right only, left only, antisymmetric pair (right down 6, left up 6)
    res = db.evaluate(g, alpha_deg=2.0, mach=0.3, altitude_m=ALT,
                      aileron_right_deg=[6.0, 0.0, 6.0], aileron_left_deg=[0.0, 6.0, -6.0])
    c = lambda coef, i: cell(res, "wing", "aileron", coef, i)
    assert c("CL", 0) == pytest.approx(0.012, abs=1e-15) and c("CL", 1) == pytest.approx(0.012, abs=1e-15)
    assert c("Cl", 0) == pytest.approx(-0.009, abs=1e-15) and c("Cl", 1) == pytest.approx(0.009, abs=1e-15)
    assert c("Cn", 0) == pytest.approx(0.0012, abs=1e-15) and c("Cn", 1) == pytest.approx(-0.0012, abs=1e-15)
    assert c("CL", 2) == pytest.approx(0.0, abs=1e-15)      # lift cancels for the antisymmetric pair
    assert c("Cl", 2) == pytest.approx(-0.018, abs=1e-15)   # roll doubles
    assert c("Cm", 2) == pytest.approx(0.0, abs=1e-15)


def test_aileron_explicit_sides():
    t = _aileron("right_ail")
    db = h.baseline_db([t, _aileron("left_ail")], [Term("wing", "aileron", "right_ail", side="right"),
                                                   Term("wing", "aileron", "left_ail", side="left")])
    res = db.evaluate(h.geometry(), alpha_deg=2.0, mach=0.3, altitude_m=ALT, aileron_right_deg=0.0, aileron_left_deg=6.0)
    assert cell(res, "wing", "aileron", "Cl") == pytest.approx(-0.009, abs=1e-15)  # no mirror: table as given


def _elevator(name="ht_elev", outs=("CD", "CL", "Cm")):
    d, a, m = grid(DEFL, h.ALPHA, h.MACH)
    vals = {"CD": 2e-5 * d**2 / 20, "CL": 0.003 * d * (1 + 0.5 * m), "Cm": -0.012 * d * (1 + 0.3 * m), "CY": 1e-3 * d}
    return make_table(name, {"delta_elevator_deg": DEFL, "alpha_deg": h.ALPHA, "mach": h.MACH}, {o: vals[o] for o in outs})


def test_elevator_longitudinal_only_3_5_6():
    db = h.baseline_db([_elevator()], [Term("horizontal_tail", "elevator", "ht_elev")])
    res = db.evaluate(h.geometry(), alpha_deg=1.0, elevator_deg=-5.0, mach=0.25, altitude_m=ALT)
    m = 0.25
    assert cell(res, "horizontal_tail", "elevator", "Cm") == pytest.approx(0.06 * (1 + 0.3 * m), abs=1e-15)
    assert cell(res, "horizontal_tail", "elevator", "CL") == pytest.approx(-0.015 * (1 + 0.5 * m), abs=1e-15)
    for coef in ("CY", "Cl", "Cn"):
        assert cell(res, "horizontal_tail", "elevator", coef) == 0.0
    with pytest.raises(DatabankError, match=r"table 'lat', axis 'CY': output not allowed for effect 'elevator'"):
        h.baseline_db([_elevator("lat", ("CL", "CY"))], [Term("horizontal_tail", "elevator", "lat")])


def test_control_increment_needs_zero_row():
    t = make_table("no0", {"delta_elevator_deg": [-20.0, -10.0, 10.0, 20.0]}, {"Cm": [0.2, 0.1, -0.1, -0.2]})
    with pytest.raises(DatabankError, match=r"table 'no0', axis 'delta_elevator_deg'.*zero at delta_elevator_deg = 0"):
        h.baseline_db([t], [Term("horizontal_tail", "elevator", "no0")])


MREF = 0.15


def _mach_table(name, k=0.5):
    return make_table(name, {"mach": h.MACH}, {c: 1.0 + k * (h.MACH - MREF) for c in ("CD", "CL", "Cm")})


def test_mach_factor_scales_baseline_and_sideslip_3_5_7():
    db = h.baseline_db([_mach_table("wing_mach"), _ss_table("wing_ss", 1.0), _elevator()],
                       [Term("wing", "mach", "wing_mach"), Term("wing", "sideslip", "wing_ss"),
                        Term("horizontal_tail", "elevator", "ht_elev")], mach_reference=MREF)
    for M in (MREF, 0.3, 0.45):
        res = db.evaluate(h.geometry(), alpha_deg=4.0, beta_deg=2.0, elevator_deg=5.0, mach=M, altitude_m=ALT)
        Kf = 1.0 + 0.5 * (M - MREF)
        base_cl = h.lift("wing", 4.0) - 2e-4 * 2.0
        assert cell(res, "wing", "mach", "CL") == pytest.approx((Kf - 1.0) * base_cl, abs=1e-14)
        assert cell(res, "wing", "baseline", "CL") + cell(res, "wing", "sideslip", "CL") + cell(res, "wing", "mach", "CL") \
            == pytest.approx(Kf * base_cl, abs=1e-14)
        assert cell(res, "wing", "mach", "CY") == 0.0  # no factor given for CY: K = 1
        assert cell(res, "horizontal_tail", "mach", "CL") == 0.0  # HT has no Mach table
    assert cell(db.evaluate(h.geometry(), alpha_deg=4.0, mach=MREF, altitude_m=ALT), "wing", "mach", "CL") == 0.0


def test_mach_factor_must_be_one_at_reference():
    with pytest.raises(DatabankError, match=r"table 'wm', axis 'mach'.*must be 1 at the reference Mach 0.2"):
        h.baseline_db([_mach_table("wm")], [Term("wing", "mach", "wm")], mach_reference=0.2)
    with pytest.raises(DatabankError, match=r"needs the databank's 'mach_reference'"):
        h.baseline_db([_mach_table("wm")], [Term("wing", "mach", "wm")])


def _prop(name, k=1.0):
    cp, a = grid(np.array([0.0, 0.61]), h.ALPHA)
    return make_table(name, {"power_coefficient": [0.0, 0.61], "alpha_deg": h.ALPHA},
                      {"CD": -k * 0.02 * cp, "CL": k * 0.1 * cp * (1 + 0.01 * a), "Cm": -k * 0.05 * cp})


def test_propeller_moments_3_39_to_3_42():
    db = h.baseline_db([_prop("w_pr"), _prop("w_pl"), _prop("n_pr", 0.2), _prop("f_pr", 0.3)],
                       [Term("wing", "propeller", "w_pr", propeller="p_right"),
                        Term("wing", "propeller", "w_pl", propeller="p_left"),
                        Term("nacelle_r", "propeller", "n_pr", propeller="p_right"),
                        Term("fuselage", "propeller", "f_pr", propeller="p_right")])
    g = h.geometry()
    res = db.evaluate(g, alpha_deg=2.0, mach=0.2, altitude_m=ALT, power_coefficient=[[0.0, 0.5], [0.5, 0.5]])
    yb = 3.0 / 20.0
    # state 0: right propeller only. Right-wing lift increase rolls left (negative Cl); the right wing's
    # drag change (here a thrust-like decrease) yaws the nose left (negative Cn).
    dCL, dCD = 0.1 * 0.5 * 1.02, -0.02 * 0.5
    assert cell(res, "wing", "propeller", "CL", 0) == pytest.approx(dCL, abs=1e-15)
    assert cell(res, "wing", "propeller", "Cl", 0) == pytest.approx(-dCL * yb, abs=1e-15)
    assert cell(res, "wing", "propeller", "Cn", 0) == pytest.approx(dCD * yb, abs=1e-15)
    assert cell(res, "wing", "propeller", "Cn", 0) < 0 and cell(res, "wing", "propeller", "Cl", 0) < 0
    assert cell(res, "nacelle_r", "propeller", "Cl", 0) == pytest.approx(-0.2 * dCL * yb, abs=1e-15)
    assert cell(res, "fuselage", "propeller", "Cl", 0) == 0.0     # moments only for wing and nacelles
    assert cell(res, "wing", "propeller", "CY", 0) == 0.0         # side force neglected (3.5.8)
    # state 1: symmetric power -> wing moments cancel
    assert cell(res, "wing", "propeller", "Cl", 1) == pytest.approx(0.0, abs=1e-15)
    assert cell(res, "wing", "propeller", "Cn", 1) == pytest.approx(0.0, abs=1e-15)
    assert cell(res, "wing", "propeller", "Cm", 1) == pytest.approx(-2 * 0.05 * 0.5, abs=1e-15)


def test_gear_and_dynamic_and_icing():
    gear = make_table("gear", {}, {"CD": 0.018, "Cm": -0.004})
    dyn = make_table("wing_dyn", {"alpha_deg": h.ALPHA},
                     {"CL_q": 3.0 + 0.0 * h.ALPHA, "Cm_q": -2.0 - 0.01 * h.ALPHA, "Cl_p": -0.5 + 0.0 * h.ALPHA,
                      "Cn_r": -0.02 + 0.0 * h.ALPHA, "CY_betadot": 0.1 + 0.0 * h.ALPHA, "Cm_alphadot": -1.0 + 0.0 * h.ALPHA})
    ice = make_table("wing_ice", {"alpha_deg": h.ALPHA}, {"CD": 0.004 + 1e-4 * h.ALPHA, "CL": -0.003 * h.ALPHA})
    db = h.baseline_db([gear, dyn, ice], [Term("fuselage", "gear", "gear"), Term("wing", "dynamic", "wing_dyn"),
                                          Term("wing", "icing", "wing_ice", condition="hold_a")])
    kw = dict(alpha_deg=3.0, mach=0.2, altitude_m=ALT, gear=0.5, p_rad_s=0.2, q_rad_s=0.1, r_rad_s=-0.1,
              alpha_dot_deg_s=4.0, beta_dot_deg_s=2.0)
    res = db.evaluate(h.geometry(), **kw)
    V = float(res.air["tas_ms"][0])
    b, c = 20.0, 2.0
    assert cell(res, "fuselage", "gear", "CD") == pytest.approx(0.009, abs=1e-15)
    assert cell(res, "fuselage", "gear", "Cm") == pytest.approx(-0.002, abs=1e-15)
    qh, ph, rh = 0.1 * c / (2 * V), 0.2 * b / (2 * V), -0.1 * b / (2 * V)
    adh, bdh = np.radians(4.0) * c / (2 * V), np.radians(2.0) * b / (2 * V)
    assert cell(res, "wing", "dynamic", "CL") == pytest.approx(3.0 * qh, abs=1e-14)
    assert cell(res, "wing", "dynamic", "Cm") == pytest.approx(-2.03 * qh - 1.0 * adh, abs=1e-14)
    assert cell(res, "wing", "dynamic", "Cl") == pytest.approx(-0.5 * ph, abs=1e-14)
    assert cell(res, "wing", "dynamic", "Cn") == pytest.approx(-0.02 * rh, abs=1e-14)
    assert cell(res, "wing", "dynamic", "CY") == pytest.approx(0.1 * bdh, abs=1e-14)
    assert cell(res, "wing", "icing", "CD") == 0.0                     # no icing by default
    iced = db.evaluate(h.geometry(), icing="hold_a", **kw)
    assert cell(iced, "wing", "icing", "CD") == pytest.approx(0.0043, abs=1e-15)
    assert cell(iced, "wing", "icing", "CL") == pytest.approx(-0.009, abs=1e-15)
    assert iced.wind["CD"][0] - res.wind["CD"][0] == pytest.approx(0.0043, abs=1e-14)
    with pytest.raises(DatabankError, match="unknown icing condition 'hold_b'"):
        db.evaluate(h.geometry(), icing="hold_b", **kw)


def test_ground_effect_angles_and_increments_3_5_10():
    hob = np.array([0.05, 0.2, 0.5, 1.0])
    ang = make_table("ge_ang", {"height_over_span": hob}, {"dalpha_wb_deg": -0.5 * (1 - hob), "dalpha_ht_deg": 1.2 * (1 - hob)},
                     extrapolation="clamp/zero")
    inc = make_table("ge_inc", {"height_over_span": hob}, {"CD": -0.004 * (1 - hob)}, extrapolation="clamp/zero")
    db = h.baseline_db([ang, inc], [Term("wing", "ground_effect_angles", "ge_ang"), Term("wing", "ground_effect", "ge_inc")])
    g = h.geometry()
    theta, phi = 0.05, 0.02
    hcog = np.array([4.0, 8.0, 100.0])
    res = db.evaluate(g, alpha_deg=3.0, mach=0.18, altitude_m=hcog + 300.0, ground_altitude_m=300.0,
                      theta_rad=theta, phi_rad=phi)
    x, y, z = 0.2, 0.0, -0.8   # wing point relative to the CoG
    H = hcog + x * np.sin(theta) - y * np.sin(phi) * np.cos(theta) - z * np.cos(phi) * np.cos(theta)
    hb = H / 20.0
    da_wb = np.where(hb > 1.0, 0.0, -0.5 * (1 - hb))
    la = res.local_angles
    np.testing.assert_allclose(la.sel(component="wing", angle="alpha_deg"), 3.0 + da_wb, atol=1e-12)
    np.testing.assert_allclose(la.sel(component="fuselage", angle="alpha_deg"), 3.0 + da_wb, atol=1e-12)
    da_ht = np.where(hb > 1.0, 0.0, 1.2 * (1 - hb))   # the angles table's height axis is the wing height
    np.testing.assert_allclose(la.sel(component="horizontal_tail", angle="alpha_deg"), 3.0 + da_ht, atol=1e-12)
    np.testing.assert_allclose(res.breakdown.sel(component="wing", effect="ground_effect", coefficient="CD"),
                               np.where(hb > 1.0, 0.0, -0.004 * (1 - hb)), atol=1e-15)
    ext = res.extrapolation.set_index("table")
    assert int(ext.loc["ge_inc", "count"]) == 1 and ext.loc["ge_inc", "policy"] == "clamp/zero"
    low = db.evaluate(g, alpha_deg=3.0, mach=0.18, altitude_m=0.0, ground_altitude_m=0.0)  # H/b = 0.04   # below the grid: clamp
    assert cell(low, "wing", "ground_effect", "CD") == pytest.approx(-0.004 * 0.95, abs=1e-15)


def test_error_policy_and_state_errors_name_the_table():
    t = make_table("wing_strict", {"alpha_deg": h.ALPHA}, {"CL": 0.1 * h.ALPHA}, extrapolation="error")
    from workbench.databank import Databank
    db = Databank("s", h.COMPONENTS[:1], {"wing_strict": t}, [Term("wing", "baseline", "wing_strict")])
    with pytest.raises(DatabankError, match=r"table 'wing_strict', axis 'alpha_deg': state 1: lookup outside \[-6, 20\]"):
        db.evaluate(h.geometry(), alpha_deg=[0.0, 25.0], mach=0.2)
    with pytest.raises(DatabankError, match="altitude 30000 m outside"):
        db.evaluate(h.geometry(), alpha_deg=0.0, mach=0.2, altitude_m=30000.0)
    with pytest.raises(DatabankError, match="Mach number must be positive"):
        db.evaluate(h.geometry(), alpha_deg=0.0, mach=0.0)
    with pytest.raises(DatabankError, match="non-finite"):
        db.evaluate(h.geometry(), alpha_deg=np.nan, mach=0.2)


def test_declaration_errors():
    from workbench.databank import Component, Databank
    t = h.linear_baseline("b", 0.1, 0.1, 0.0)
    with pytest.raises(DatabankError, match="unknown component 'tail'"):
        Databank("x", h.COMPONENTS, {"b": t}, [Term("tail", "baseline", "b")])
    with pytest.raises(DatabankError, match="refers to a missing table"):
        Databank("x", h.COMPONENTS, {"b": t}, [Term("wing", "baseline", "nope")])
    with pytest.raises(DatabankError, match="unknown effect 'flutter'"):
        Databank("x", h.COMPONENTS, {"b": t}, [Term("wing", "flutter", "b")])
    with pytest.raises(DatabankError, match=r"table 'b', axis 'beta_deg'.*needs axis"):
        Databank("x", h.COMPONENTS, {"b": t}, [Term("wing", "sideslip", "b")])
    with pytest.raises(DatabankError, match="unknown kind 'canard'"):
        Component("c", "canard")
    db = Databank("x", h.COMPONENTS, {"b": t}, [Term("horizontal_tail", "baseline", "b")])
    g = h.geometry()
    from dataclasses import replace
    with pytest.raises(DatabankError, match="no reference point for component .nacelle_r."):
        db.compile(replace(g, component_points_m={}))


def test_single_state_path_and_uncompiled_kernel_agree_with_batch():
    db = synthetic_databank()
    comp = db.compile(db.geometry)
    states = full_state_batch(12, seed=7)
    res = comp.evaluate(**states)
    for i in range(3):
        kw = {k: (v[i] if np.ndim(v) == 1 else None) for k, v in states.items() if k not in ("power_coefficient", "flap_deg")}
        one = comp.evaluate_one(flap_deg=states["flap_deg"][i], power_coefficient=states["power_coefficient"][i], **kw)
        np.testing.assert_allclose(one["wind"], res.wind.values[i], atol=1e-13)
        np.testing.assert_allclose(one["body"], res.body.values[i], atol=1e-13)
        np.testing.assert_allclose(one["forces_body"], res.forces_body.values[i], rtol=1e-12, atol=1e-9)
    py = comp.run(res.state.matrix(), compiled=False)
    np.testing.assert_allclose(py[0], res.wind.values, atol=1e-13)
    np.testing.assert_allclose(py[2], res.body.values, atol=1e-13)


def test_single_state_path_counts_and_errors():
    db = h.baseline_db()
    comp = db.compile(h.geometry())
    comp.evaluate_one(alpha_deg=25.0, mach=0.2, altitude_m=ALT)
    comp.evaluate_one(alpha_deg=2.0, mach=0.2, altitude_m=ALT)
    rep = comp.extrapolation_report(comp.single_counts)
    assert set(rep["table"]) == {f"{c}_baseline" for c in h.LIFT} and set(rep["count"]) == {1}
    with pytest.raises(DatabankError, match="unknown state variable 'alpha'"):
        comp.evaluate_one(alpha=2.0, mach=0.2)
    with pytest.raises(DatabankError, match="Mach number must be positive"):
        comp.evaluate_one(alpha_deg=2.0, mach=-0.1)


def test_mirror_symmetry_of_the_whole_buildup():
    """The synthetic airplane is left/right symmetric: the mirrored state (beta, beta-dot, p, r, phi,
    lateral wind, rudder change sign; left/right ailerons, flaps and propellers swap) must give the
    same CD, CL, Cm and opposite CY, Cl, Cn -- all mirror and sign rules of 3.5 at once."""
    db = synthetic_databank()
    comp = db.compile(db.geometry)
    s = full_state_batch(64, seed=11)
    s["flap_left_deg"] = s.pop("flap_deg")
    s["flap_right_deg"] = np.clip(s["flap_left_deg"] + 5.0, 0, 35)
    s["altitude_m"] = np.where(np.arange(64) % 2 == 0, s["altitude_m"], 8.0)  # half of them in ground effect
    m = dict(s)
    for k in ("beta_deg", "beta_dot_deg_s", "p_rad_s", "r_rad_s", "phi_rad", "wind_v_ms", "rudder_deg"):
        m[k] = -s[k]
    m["aileron_left_deg"], m["aileron_right_deg"] = s["aileron_right_deg"], s["aileron_left_deg"]
    m["flap_left_deg"], m["flap_right_deg"] = s["flap_right_deg"], s["flap_left_deg"]
    m["power_coefficient"] = s["power_coefficient"][:, ::-1]
    a = comp.evaluate(icing="hold_slow_heavy", breakdown=False, **s)
    b = comp.evaluate(icing="hold_slow_heavy", breakdown=False, **m)
    for c in ("CD", "CL", "Cm"):
        np.testing.assert_allclose(b.wind[c], a.wind[c], atol=1e-12)
    for c in ("CY", "Cl", "Cn"):
        np.testing.assert_allclose(b.wind[c], -a.wind[c], atol=1e-12)
        assert np.max(np.abs(a.wind[c])) > 1e-3   # the test is not trivially zero
    np.testing.assert_allclose(b.body[["CX", "CZ", "Cm"]], a.body[["CX", "CZ", "Cm"]], atol=1e-12)


def test_specialised_kernel_matches_generic(tmp_path, monkeypatch):
    """The generated (layout-specialised) kernel gives the generic kernel's results and counts."""
    monkeypatch.setenv("WORKBENCH_CACHE", str(tmp_path))
    db = h.baseline_db([_rudder(), _ss_table("wing_ss", 1.0)],
                       [Term("vertical_tail", "rudder", "vt_rud"), Term("wing", "sideslip", "wing_ss")])
    db = type(db)("small", db.components, {k: v for k, v in db.tables.items() if k in ("wing_baseline", "vt_rud", "wing_ss")},
                  [t for t in db.buildup if t.table in ("wing_baseline", "vt_rud", "wing_ss")], propellers=db.propellers)
    g = h.geometry()
    gen = db.compile(g, specialise=True)
    ref = db.compile(g)
    kw = dict(alpha_deg=np.linspace(-8, 24, 17), beta_deg=np.linspace(-12, 12, 17), rudder_deg=np.linspace(-25, 25, 17),
              mach=0.3, altitude_m=ALT, r_rad_s=0.1, p_rad_s=np.linspace(-0.3, 0.3, 17), q_rad_s=0.05,
              alpha_dot_deg_s=np.linspace(-5, 5, 17), beta_dot_deg_s=2.0)
    a, b = ref.evaluate(**kw), gen.evaluate(breakdown=False, **kw)   # totals: the generated kernel
    np.testing.assert_allclose(b.local_angles.values, a.local_angles.values, atol=1e-13)
    assert np.ptp(a.local_angles.values[:, :, 0], axis=0).max() > 1.0   # stations see different angles
    np.testing.assert_allclose(b.wind.values, a.wind.values, atol=1e-14)
    np.testing.assert_allclose(b.body.values, a.body.values, atol=1e-14)
    assert a.extrapolation.equals(b.extrapolation) and len(a.extrapolation) > 0
    full = gen.evaluate(**kw)   # the breakdown runs the generic kernel on the full routing
    np.testing.assert_allclose(full.breakdown.values, a.breakdown.values, atol=1e-14)
    np.testing.assert_allclose(full.wind.values, b.wind.values, atol=1e-14)
    one = gen.evaluate_one(alpha_deg=3.0, beta_deg=-2.0, mach=0.3, altitude_m=ALT)
    np.testing.assert_allclose(one["body"], ref.evaluate_one(alpha_deg=3.0, beta_deg=-2.0, mach=0.3, altitude_m=ALT)["body"],
                               atol=1e-14)
    assert list(tmp_path.glob("databank_kernels/k_*.py"))


def test_specialised_kernel_zero_policy_mach_and_error_policy(tmp_path, monkeypatch):
    """Generated kernel vs generic on the paths its code generation changes: a zero-policy axis
    (ground effect above its grid), the Mach factor of 3.5.7 on the totals routing, the per-state
    out-of-range mask, and an error-policy axis (same error, same message)."""
    monkeypatch.setenv("WORKBENCH_CACHE", str(tmp_path))
    hob = np.array([0.05, 0.2, 0.5, 1.0])
    ang = make_table("ge_ang", {"height_over_span": hob}, {"dalpha_wb_deg": -0.5 * (1 - hob)}, extrapolation="clamp/zero")
    inc = make_table("ge_inc", {"height_over_span": hob}, {"CD": -0.004 * (1 - hob)}, extrapolation="clamp/zero")
    db = h.baseline_db([ang, inc, _mach_table("wing_mach"), _ss_table("wing_ss", 1.0)],
                       [Term("wing", "ground_effect_angles", "ge_ang"), Term("wing", "ground_effect", "ge_inc"),
                        Term("wing", "mach", "wing_mach"), Term("wing", "sideslip", "wing_ss")], mach_reference=MREF)
    g = h.geometry()
    gen, ref = db.compile(g, specialise=True), db.compile(g)
    n = 40
    kw = dict(alpha_deg=np.linspace(-10, 26, n), beta_deg=np.linspace(-9, 9, n), mach=np.linspace(0.15, 0.45, n),
              altitude_m=np.linspace(0.5, 60.0, n), ground_altitude_m=0.0)
    a, b = ref.evaluate(**kw), gen.evaluate(breakdown=False, **kw)
    np.testing.assert_allclose(b.wind.values, a.wind.values, atol=1e-14)
    np.testing.assert_allclose(b.stability.values, a.stability.values, atol=1e-14)
    assert a.extrapolation.equals(b.extrapolation)
    assert set(a.extrapolation["table"]) >= {"ge_ang", "ge_inc"}
    assert np.ptp(a.breakdown.sel(component="wing", effect="mach", coefficient="CL").values) > 1e-3   # Mach scaling active
    strict = make_table("wing_strict", {"alpha_deg": h.ALPHA}, {"CL": 0.1 * h.ALPHA}, extrapolation="error")
    from workbench.databank import Databank
    sdb = Databank("s", h.COMPONENTS[:1], {"wing_strict": strict}, [Term("wing", "baseline", "wing_strict")])
    for comp in (sdb.compile(g, specialise=True), sdb.compile(g)):
        with pytest.raises(DatabankError, match=r"table 'wing_strict', axis 'alpha_deg': state 1: lookup outside"):
            comp.evaluate(breakdown=False, alpha_deg=[0.0, 25.0], mach=0.2)
