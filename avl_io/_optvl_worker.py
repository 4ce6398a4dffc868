"""Worker process that drives OptVL (AVL 3.52 core, ``pip install optvl``) for :mod:`avl_io.runner`.

Run as ``python -m avl_io._optvl_worker job.json result.json`` inside the run's temporary folder (OptVL
resolves AFILE/BFILE names against the working directory).  It loads the geometry once, then for each
case resets every variable to AVL's default constraint (variable = 0), resets the parameters to their
start-up values, applies the case's parameters and constraints, executes and dumps the raw OptVL
results as JSON.  A Fortran crash or hang kills only this process; the parent enforces the timeout.

AVL 3.40 reproduction settings come in the job (see :mod:`avl_io.runner`): ``PLOT_L.LTRFORCE``,
``CASE_R.VRCOREC/VRCOREW/SRCORE``, ``trefftz_core=False`` (far-field forces recomputed core-free with
``AERO`` after the solution, as 3.40's TPFORC has no core) and ``induced_force_derivs=False`` (control and
design derivatives of the near-field forces without 3.52's ``WV_D``/``WV_G`` term, as 3.40's SFFORC).
"""

from __future__ import annotations

import json
import sys
import traceback
from typing import Any

import numpy as np

# OptVL variable names for AVL's .run variable names
_VARS = {"alpha": "alpha", "beta": "beta", "pb/2V": "roll rate", "qc/2V": "pitch rate", "rb/2V": "yaw rate"}
_TARGETS = {"alpha": "alpha", "beta": "beta", "pb/2V": "roll rate", "qc/2V": "pitch rate", "rb/2V": "yaw rate",
            "CL": "CL", "CY": "CY", "Cl": "Cl", "Cm": "Cm", "Cn": "Cn"}


def _plain(obj: Any) -> Any:
    """numpy -> JSON-able Python (complex as [re, im])."""
    if isinstance(obj, dict):
        return {str(k): _plain(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_plain(v) for v in obj]
    if isinstance(obj, np.ndarray):
        if np.iscomplexobj(obj):
            return [[float(z.real), float(z.imag)] for z in obj.ravel()]
        return obj.tolist()
    if isinstance(obj, (np.floating, float)):
        return float(obj)
    if isinstance(obj, (np.integer, int)):
        return int(obj)
    if isinstance(obj, complex):
        return [obj.real, obj.imag]
    return obj


def _arr(ovl: Any, block: str, name: str) -> np.ndarray:
    return np.array(ovl.get_avl_fort_arr(block, name), dtype=float)


def run_job(job: dict[str, Any]) -> list[dict[str, Any]]:
    """Execute every case of ``job`` (see :func:`avl_io.runner.run` for its fields)."""
    from optvl import OVLSolver

    ovl = OVLSolver(geo_file=job["geometry"], mass_file=job.get("mass"))
    st = job.get("settings", {})
    if st.get("ltrforce") is not None:
        ovl.set_avl_fort_arr("PLOT_L", "LTRFORCE", bool(st["ltrforce"]))
    for key, fort in (("vrcorec", "VRCOREC"), ("vrcorew", "VRCOREW"), ("srcore", "SRCORE")):
        if st.get(key) is not None:
            ovl.set_avl_fort_arr("CASE_R", fort, float(st[key]))
    controls = list(ovl.get_control_names())
    names = list(ovl.param_idx_dict)
    base = {k: float(ovl.get_parameter(k)) for k in names}
    if job.get("cg_from_geometry", True):
        ref = ovl.get_reference_data()["XYZref"]
        base.update({"X cg": float(ref[0]), "Y cg": float(ref[1]), "Z cg": float(ref[2])})
    mesh = {k: int(v) for k, v in ovl.get_mesh_data().items()}
    out = []
    for case in job["cases"]:
        try:
            out.append(_run_case(ovl, case, base, controls, job, mesh))
        except Exception as exc:  # recorded per case; the parent decides
            out.append({"status": "error", "message": f"{type(exc).__name__}: {exc}",
                        "traceback": traceback.format_exc()[-2000:]})
    return out


def _run_case(ovl: Any, case: dict[str, Any], base: dict[str, float], controls: list[str],
              job: dict[str, Any], mesh: dict[str, int]) -> dict[str, Any]:
    # 1. parameters (AVL "M" menu): start-up values, then the case's
    for k, v in base.items():
        ovl.set_parameter(k, v)
    for k, v in case.get("parameters", {}).items():
        ovl.set_parameter(k, float(v))
    # 2. constraints: AVL's defaults (each variable = 0), then the case's (trim-call order: parameters first)
    for v in list(_VARS.values()) + controls:
        ovl.set_constraint(v, v, 0.0)
    for var, target, value in case.get("constraints", []):
        ovl.set_constraint(_VARS.get(var, var), _TARGETS.get(target, target), float(value))
    ovl.execute_run(tol=float(job.get("tol", 2e-5)))
    _as_avl340_after_solution(ovl, job.get("settings", {}))

    nc = len(controls)
    res: dict[str, Any] = {"status": "ok", "mesh": mesh, "controls": controls,
                           "design_names": list(ovl.get_design_var_names())}
    res["alpha"] = float(ovl.get_variable("alpha"))
    res["beta"] = float(ovl.get_variable("beta"))
    res["wrot"] = _arr(ovl, "CASE_R", "WROT")
    res["parameters"] = {k: float(ovl.get_parameter(k)) for k in base}
    res["ref"] = {"Sref": float(_arr(ovl, "CASE_R", "SREF")), "Cref": float(_arr(ovl, "CASE_R", "CREF")),
                  "Bref": float(_arr(ovl, "CASE_R", "BREF")), "XYZref": _arr(ovl, "CASE_R", "XYZREF")}
    res["mach"] = float(_arr(ovl, "CASE_R", "MACH"))
    res["total"] = ovl.get_total_forces()
    res["deflections"] = ovl.get_control_deflections()
    res["stab"] = ovl.get_stab_derivs()
    res["control_derivs"] = ovl.get_control_stab_derivs() if nc else {}
    res["body"] = ovl.get_body_axis_derivs()
    res["cdff_d"] = _arr(ovl, "CASE_R", "CDFF_D")[:nc]
    res["spanef_d"] = _arr(ovl, "CASE_R", "SPANEF_D")[:nc]
    res["cyff_d"] = _arr(ovl, "CASE_R", "CYFF_D")[:nc]
    ng = len(res["design_names"])
    if ng:
        res["design_values"] = _arr(ovl, "CASE_R", "DELDES")[:ng]
        for name in ("CLTOT_G", "CYTOT_G", "CDFF_G", "SPANEF_G", "CXTOT_G_BA", "CYTOT_G_BA", "CZTOT_G_BA",
                     "CRTOT_G_BA", "CMTOT_G_BA", "CNTOT_G_BA"):
            res[name] = _arr(ovl, "CASE_R", name)[:ng]
    res["surfaces"] = ovl.get_surface_forces()
    try:
        res["bodies"] = ovl.get_body_forces()
    except Exception:  # no BODY
        res["bodies"] = {}
    res["hinge"] = ovl.get_hinge_moments() if nc else {}
    wanted = job.get("strips")
    if wanted:
        sf = ovl.get_strip_forces()
        keys = list(sf) if wanted == "all" else [k for k in sf if k in wanted or k.removesuffix(" (YDUP)") in wanted]
        res["strips"] = {k: sf[k] for k in keys}
        # strip numbers (global, 1-based) like AVL's FS 'j' column
        first = {}
        for idx, name in enumerate(ovl.surface_names):
            beg, _ = ovl._get_surface_strip_indices(idx)
            first[name] = int(beg) + 1
        res["first_strip"] = first
    if job.get("eigen"):
        ovl.execute_eigen_mode_calc()  # re-solves (EXEC) before SYSMAT: 3.52's derivatives again
        res["eigenvalues"] = np.asarray(ovl.get_eigenvalues())
        _as_avl340_after_solution(ovl, job.get("settings", {}))  # B from 3.40's control derivatives
        a, b, _ = ovl.get_system_matrices(in_body_axis=True)
        res["A"], res["B"] = np.asarray(a), np.asarray(b)
    return _plain(res)


def _as_avl340_after_solution(ovl: Any, st: dict[str, Any]) -> None:
    """Recompute the forces (``AERO``) from the solved circulation the way AVL 3.40 does, where asked.

    * ``trefftz_core=False``: 3.40's TPFORC has no finite core (3.52's applies VRCOREC/VRCOREW there), so the
      far-field forces are recomputed with a zero core, which is then restored.
    * ``induced_force_derivs=False``: 3.40's SFFORC differentiates the bound-vortex force 2 G (V x l) w.r.t. a
      control / design variable as ``FGAM_D = 2 GAM_D (Veff x l)`` only; 3.52's SFFORC adds
      ``2 GAM (VEFF_D x l)`` with ``VEFF_D = WV_D`` (``VV_D`` when ``LNFLD_WV`` is off), the change of the
      induced velocity at the bound vortex.  Zeroing ``SOLV_R`` ``WV_D/VV_D/WV_G/VV_G`` before ``AERO`` gives
      3.40's derivatives (``GAM_D``, the Trefftz plane and all undifferentiated forces are unchanged).
      The arrays are not restored: they are only read by SFFORC and are rebuilt by the next solution.
    """
    cores = st.get("trefftz_core") is False
    derivs = st.get("induced_force_derivs") is False
    if not (cores or derivs):
        return
    saved = {k: float(ovl.get_avl_fort_arr("CASE_R", k)) for k in ("VRCOREC", "VRCOREW")}
    if cores:
        for k in saved:
            ovl.set_avl_fort_arr("CASE_R", k, 0.0)
    if derivs:
        for k in ("WV_D", "VV_D", "WV_G", "VV_G"):
            ovl.set_avl_fort_arr("SOLV_R", k, np.zeros_like(ovl.get_avl_fort_arr("SOLV_R", k)))
    ovl.avl.aero()
    if cores:
        for k, v in saved.items():
            ovl.set_avl_fort_arr("CASE_R", k, v)


def main(argv: list[str]) -> int:
    job_file, result_file = argv[1], argv[2]
    with open(job_file) as fh:
        job = json.load(fh)
    results = run_job(job)
    with open(result_file + ".part", "w") as fh:
        json.dump(results, fh)
    import os

    os.replace(result_file + ".part", result_file)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
