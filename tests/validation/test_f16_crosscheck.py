"""Pins: JSBSim's body-axis force and moment coefficients of aircraft/f16 and aircraft/f16_lofi
equal an independent numpy evaluation of the published build-up equations within 1e-6, at 600
random states inside the tables' range per model, CG anywhere in 0.20..0.45 cbar (the trim work,
"Cross-implementation").

Reference: tests/f16_buildup_numpy.py, which reads the source CSVs in data/reference/f16/ itself
(NASA TP-1538 via Russell 2003; Stevens, Lewis & Johnson App. A) and re-types the equations of
data/reference/f16/README.md and S&L App. A.
"""

import numpy as np
import pytest

from storesep.models.cg import set_xcg_cbar
from storesep.models.fdm import Props, new_fdm

from support import f16_buildup_numpy as ref

N_STATES = 600
TOL = 1e-6

# Inside the tables: hi-fi LEF tables span alpha -20..45 deg, the rest -20..90; S&L alpha
# -10..45, elevator -24..24 deg; beta +-30 deg in both. Rates, speed and altitude span the
# seed's conditions and more.
RANGES = {
    "f16": dict(alpha=(-20, 45), beta=(-30, 30), de=(-25, 25), da=(-21.5, 21.5), dr=(-30, 30)),
    "f16_lofi": dict(alpha=(-10, 45), beta=(-30, 30), de=(-24, 24), da=(-21.5, 21.5), dr=(-30, 30)),
}
COEFFS = ("CX", "CY", "CZ", "Cl", "Cm", "Cn")


def _jsbsim_states(model):
    rng = np.random.default_rng(20261213 + len(model))
    r = RANGES[model]
    fdm = new_fdm(model)
    p = Props(fdm)
    out = []
    for _ in range(N_STATES):
        s = {k: rng.uniform(*r[k]) for k in ("alpha", "beta", "de", "da", "dr")}
        s.update(p=rng.uniform(-1, 1), q=rng.uniform(-1, 1), r=rng.uniform(-1, 1),
                 V=rng.uniform(300, 1000), h=rng.uniform(0, 40000), xcg=rng.uniform(0.2, 0.45))
        set_xcg_cbar(p, s["xcg"])  # the run-time CG (storesep.models.cg) is part of what is checked
        p["ic/h-sl-ft"] = s["h"]
        p["ic/vt-fps"] = s["V"]
        p["ic/alpha-deg"] = s["alpha"]
        p["ic/beta-deg"] = s["beta"]
        p["ic/p-rad_sec"], p["ic/q-rad_sec"], p["ic/r-rad_sec"] = s["p"], s["q"], s["r"]
        p["fcs/elevator-cmd-norm"] = s["de"] / 25.0
        p["fcs/aileron-cmd-norm"] = s["da"] / 21.5
        p["fcs/rudder-cmd-norm"] = s["dr"] / 30.0
        fdm.run_ic()
        fdm.run_ic()  # the LEF schedule (an FCS channel) sees this state's alpha on the second pass
        qbar, S = p["aero/qbar-psf"], p["metrics/Sw-sqft"]
        b, c = p["metrics/bw-ft"], p["metrics/cbarw-ft"]
        # The state as JSBSim holds it: these are the inputs of the numpy evaluation.
        st = dict(alpha=p["aero/alpha-deg"], beta=p["aero/beta-deg"], de=p["fcs/elevator-pos-deg"],
                  da=p["fcs/aileron-pos-deg"], dr=p["fcs/rudder-pos-deg"],
                  lef=p["fcs/lef-pos-deg"] if p.has("fcs/lef-pos-deg") else 0.0,
                  p=p["velocities/p-aero-rad_sec"], q=p["velocities/q-aero-rad_sec"],
                  r=p["velocities/r-aero-rad_sec"], V=p["velocities/vt-fps"],
                  qbar=qbar, ps=p["atmosphere/P-psf"], xcg=s["xcg"])  # the CG asked for
        js = {"CX": p["forces/fbx-aero-lbs"] / (qbar * S), "CY": p["forces/fby-aero-lbs"] / (qbar * S),
              "CZ": p["forces/fbz-aero-lbs"] / (qbar * S), "Cl": p["moments/l-aero-lbsft"] / (qbar * S * b),
              "Cm": p["moments/m-aero-lbsft"] / (qbar * S * c), "Cn": p["moments/n-aero-lbsft"] / (qbar * S * b)}
        out.append((st, js))
    return out


@pytest.fixture(scope="module", params=["f16", "f16_lofi"])
def comparison(request):
    model = request.param
    evaluator = ref.HiFi() if model == "f16" else ref.LoFi()
    rows = []
    for st, js in _jsbsim_states(model):
        rows.append((st, js, evaluator.coefficients(st, st["xcg"])))
    return model, rows


def test_states_cover_the_ranges(comparison):
    model, rows = comparison
    alpha = np.array([st["alpha"] for st, _, _ in rows])
    lo, hi = RANGES[model]["alpha"]
    assert len(rows) >= 500
    assert alpha.min() < lo + 1 and alpha.max() > hi - 1
    xcg = np.array([st["xcg"] for st, _, _ in rows])
    assert xcg.min() < 0.21 and xcg.max() > 0.44


@pytest.mark.parametrize("coef", COEFFS)
def test_coefficient_matches_numpy_buildup(comparison, coef):
    model, rows = comparison
    err = np.array([js[coef] - nref[coef] for _, js, nref in rows])
    worst = int(np.argmax(np.abs(err)))
    print(f"{model} {coef}: max |JSBSim - numpy| = {abs(err[worst]):.3e} at {rows[worst][0]}")
    assert abs(err[worst]) < TOL


def test_lef_follows_russell_schedule(comparison):
    model, rows = comparison
    if model != "f16":
        pytest.skip("the low-fi model has no leading-edge flap")
    err = [st["lef"] - ref.HiFi.lef_deg(st["alpha"], st["qbar"], st["ps"]) for st, _, _ in rows]
    assert max(abs(e) for e in err) < 1e-9
