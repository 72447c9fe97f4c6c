"""A release's time history from its record: the raw values each step read (record.RECORD rows)
turned into relative pose and rates, both bodies in earth axes, and miss distance samples.

The loop records only what it read; everything here is derived after it, for all steps at once.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from storesep.clearance.boxes import Clearance
from storesep.frames import dcm_to_euler321_deg_many, ecef_to_body_many
from storesep.models.store import EJECTOR_FEET
from storesep.kernels.record import BODY, PHASES, RECORD

HISTORY_COLUMNS = (
    "t_s", "phase",
    "x_rel_ft", "y_rel_ft", "z_rel_ft", "psi_rel_deg", "theta_rel_deg", "phi_rel_deg",
    "p_rel_rad_s", "q_rel_rad_s", "r_rel_rad_s", "u_rel_fps", "v_rel_fps", "w_rel_fps",
    "p_store_rad_s", "q_store_rad_s", "r_store_rad_s",
    "ac_north_ft", "ac_east_ft", "ac_down_ft", "ac_psi_deg", "ac_theta_deg", "ac_phi_deg",
    "st_north_ft", "st_east_ft", "st_down_ft", "st_psi_deg", "st_theta_deg", "st_phi_deg",
    "ac_alpha_deg", "ac_nz", "ac_p_rad_s", "ac_q_rad_s", "ac_r_rad_s",
    "ejector_fwd_lbf", "ejector_aft_lbf", "grid_outside", "miss_distance_ft",
)
COL = {c: i for i, c in enumerate(HISTORY_COLUMNS)}


def _span(first: str, last: str) -> slice:
    """The history columns from ``first`` to ``last``."""
    return slice(COL[first], COL[last] + 1)


@dataclass
class Steps:
    """Every step's relative state and both bodies' frames, from the record (n steps)."""

    ec_to_a: np.ndarray  # (n, 3, 3) ECEF to aircraft body axes
    ec_to_s: np.ndarray  # (n, 3, 3) ECEF to store body axes
    a_to_s: np.ndarray  # (n, 3, 3) aircraft to store body axes
    r_rel: np.ndarray  # (n, 3) store CG from its carriage position, aircraft body axes (ft)
    v_rel: np.ndarray  # (n, 3) its rate in aircraft axes (ft/s)
    w_rel: np.ndarray  # (n, 3) store rate relative to the aircraft, store axes (rad/s)

    @classmethod
    def of(cls, rec: np.ndarray, carriage_a: np.ndarray) -> Steps:
        xa, xs = rec[:, RECORD.read_ac], rec[:, RECORD.read_st]
        ec_to_a = ecef_to_body_many(*xa[:, BODY.orient].T)
        ec_to_s = ecef_to_body_many(*xs[:, BODY.orient].T)
        d_a = np.einsum("nij,nj->ni", ec_to_a, xs[:, BODY.pos_ecef_ft] - xa[:, BODY.pos_ecef_ft])
        v_ec_a = np.einsum("nji,nj->ni", ec_to_a, xa[:, BODY.uvw_fps])
        v_ec_s = np.einsum("nji,nj->ni", ec_to_s, xs[:, BODY.uvw_fps])
        a_to_s = ec_to_s @ np.transpose(ec_to_a, (0, 2, 1))
        w_a, w_s = xa[:, BODY.pqr_rad_s], xs[:, BODY.pqr_rad_s]
        return cls(ec_to_a, ec_to_s, a_to_s, d_a - carriage_a,
                   np.einsum("nij,nj->ni", ec_to_a, v_ec_s - v_ec_a) - np.cross(w_a, d_a),
                   w_s - np.einsum("nij,nj->ni", a_to_s, w_a))


def miss_distances(rec: np.ndarray, steps: Steps, carriage_a, clearance: Clearance, every: int,
                   stroke_skip=()) -> np.ndarray:
    """The nearest part's signed distance (ft) every ``every`` steps and at the last one (NaN
    between; all NaN for ``every`` 0). During the stroke the parts in ``stroke_skip`` do not
    count (the own pylon)."""
    n = len(rec)
    out = np.full(n, np.nan)
    for k in sorted(set(range(0, n, every)) | {n - 1}) if every else ():
        clearance.place_store(steps.r_rel[k] + carriage_a, steps.ec_to_s[k] @ steps.ec_to_a[k].T)
        skip = stroke_skip if rec[k, RECORD.phase] == PHASES["stroke"] else ()
        out[k] = clearance.nearest(skip=skip).distance_ft
    return out


def history(rec: np.ndarray, steps: Steps, miss_ft: np.ndarray, ec_to_l: np.ndarray, r0: np.ndarray) -> np.ndarray:
    """The record as HISTORY_COLUMNS: Euler angles, earth axes (NED at the aircraft CG at
    release: ``ec_to_l`` from ECEF, ``r0`` its origin in ECEF, ft)."""
    out = np.full((len(rec), len(HISTORY_COLUMNS)), np.nan)
    xa, xs = rec[:, RECORD.read_ac], rec[:, RECORD.read_st]
    ec_to_a, ec_to_s = steps.ec_to_a, steps.ec_to_s
    out[:, COL["t_s"]] = rec[:, RECORD.t_s]
    out[:, COL["phase"]] = rec[:, RECORD.phase]
    out[:, _span("x_rel_ft", "z_rel_ft")] = steps.r_rel
    out[:, _span("psi_rel_deg", "phi_rel_deg")] = dcm_to_euler321_deg_many(steps.a_to_s)
    out[:, _span("p_rel_rad_s", "r_rel_rad_s")] = steps.w_rel
    out[:, _span("u_rel_fps", "w_rel_fps")] = steps.v_rel
    out[:, _span("p_store_rad_s", "r_store_rad_s")] = xs[:, BODY.pqr_rad_s]
    out[:, _span("ac_north_ft", "ac_down_ft")] = (xa[:, BODY.pos_ecef_ft] - r0) @ ec_to_l.T
    out[:, _span("ac_psi_deg", "ac_phi_deg")] = dcm_to_euler321_deg_many(ec_to_a @ ec_to_l.T)
    out[:, _span("st_north_ft", "st_down_ft")] = (xs[:, BODY.pos_ecef_ft] - r0) @ ec_to_l.T
    out[:, _span("st_psi_deg", "st_phi_deg")] = dcm_to_euler321_deg_many(ec_to_s @ ec_to_l.T)
    out[:, COL["ac_alpha_deg"]] = rec[:, RECORD.read_ac_alpha_deg]
    out[:, COL["ac_nz"]] = rec[:, RECORD.read_ac_nz]
    out[:, _span("ac_p_rad_s", "ac_r_rad_s")] = xa[:, BODY.pqr_rad_s]
    out[:, [COL[f"ejector_{foot}_lbf"] for foot in EJECTOR_FEET]] = rec[:, RECORD.ejector_lbf]
    out[:, COL["grid_outside"]] = rec[:, RECORD.read_grid_outside]
    out[:, COL["miss_distance_ft"]] = miss_ft
    return out
