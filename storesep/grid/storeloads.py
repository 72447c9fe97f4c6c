"""Store loads from the local flow along the store: slender-body theory, viscous crossflow, fins.

The engineering build-up of the pre-CFD "flow-angularity" methods (Nielsen, "Missile
Aerodynamics", 1960/1988, ch. 3-5; Pitts, Nielsen & Kaattari, NACA Report 1307, 1957;
Allen & Perkins, NACA Report 1048, 1951), applied station by station to the velocity the
carrier induces along the store:

- body, potential: slender-body theory, dN/dx = rho V d(A w)/dx (and the same in y) with the
  local axial speed V and crossflow w(x): the nose carries lift; the boattail's theoretical lift loss is not
  taken (option ``boattail_loss``): in real flow the afterbody's crossflow separates and the
  loss does not appear (Nielsen ch. 3), and with it the isolated store would be unstable,
  which the reference isolated-store data contradict;
- body, viscous crossflow: q eta Cdc 2 r (w_c/V)^2 per unit length (Allen & Perkins), eta = 0.65
  for the store's fineness ratio 5.9 and Cdc = 1.2 (subcritical crossflow);
- fins, one by one (X configuration): normal force of each exposed panel from the flow normal to
  it at the panel's centroid, with the exposed pair's lift slope by the Helmbold/DATCOM formula
  with Prandtl-Glauert compressibility, the fin-in-presence-of-body factor K_W(B) and the
  body-in-presence-of-fin carryover K_B(W) = (1 + r/s)^2 - K_W(B) of slender-body theory (NACA
  1307); fin-by-fin loading gives the rolling moment of a non-uniform flow;
- axial force: the isolated store's CA at the local angle of attack (there is no simpler honest
  model of transonic drag), times the local dynamic pressure ratio;
- buoyancy (``StoreLoads.buoyancy``): the force of the carrier's own perturbation pressure field on
  the body's volume, -integral A(x) grad p dx, which the d(A w)/dx term does not contain: in a
  non-uniform stream a body section feels the stream's pressure gradient (the force the displaced
  air would need to follow the stream) besides its apparent-mass reaction (Auton, Hunt &
  Prud'homme, J. Fluid Mech. 197, 1988; the "buoyancy" of the NEAR store-separation methods,
  Dillenius, Goodwin & Nielsen, AFFDL-TR-76-41, and Nielsen, "Missile Aerodynamics", on bodies
  in non-uniform flow). Zero in a uniform stream.

Coefficients are on the freestream dynamic pressure and the velocities in freestream units, so
each term carries the local flow once: the apparent-mass term the local axial speed V/U, the
crossflow drag (w_c/U)^2, the fins and the axial force the local q ratio. Moments are about the
store CG. Output coefficients use
the seed's names and signs (CN up, CY right, CAT aft; CLL, CLM, CLN right-wing-down, nose-up,
nose-right) on the store XML's reference area and length.
"""

from __future__ import annotations

import csv
import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np

from storesep.defaults import STORE
from storesep.errors import InputError
from storesep.models.mass_xml import location_in
from storesep.paths import AIRCRAFT_DIR, reference_data
from storesep.units import IN_PER_FT
from storesep.grid import isolated

ETA_CROSSFLOW = 0.65  # Allen & Perkins' eta for fineness ratio ~6 (NACA Rep. 1048, fig. 4)
CDC_CROSSFLOW = 1.2  # 2-D circular cylinder, subcritical crossflow Reynolds number
FIN_ROLL_DEG = (45.0, 135.0, 225.0, 315.0)  # X configuration (store_and_case_parameters.csv)
# A fin broadside to the flow: the normal-force coefficient of a flat plate of low aspect ratio
# (Hoerner, Fluid-Dynamic Drag, 1965, p. 3-16: 1.17-1.2 for aspect ratios 1-5), the fin-stall form's limit.
FLAT_PLATE_CD = 1.17


@dataclass(frozen=True)
class StoreShape:
    x_ft: np.ndarray  # station edges, aft from the nose
    radius_ft: np.ndarray  # body radius at the edges
    length_ft: float
    cg_x_ft: float  # aft from the nose
    s_ref_ft2: float
    l_ref_ft: float
    fin_root_le_ft: float
    fin_te_ft: float
    fin_tip_le_ft: float
    fin_semispan_ft: float  # exposed
    fin_body_radius_ft: float  # body radius at the fins' root
    # Each fin's roll angle, deg, from the store's body z (down) toward y (right): the Eglin store's X.
    fin_roll_deg: tuple[float, ...] = FIN_ROLL_DEG
    # The tip chord, ft; None: the trailing edge is unswept (tip chord = fin_te_ft - fin_tip_le_ft).
    fin_tip_chord_ft: float | None = None

    @property
    def stations_ft(self) -> np.ndarray:
        return 0.5 * (self.x_ft[1:] + self.x_ft[:-1])

    def fin_chords_ft(self) -> tuple[float, float]:
        """(root chord, tip chord) of one exposed fin, ft."""
        tip = self.fin_te_ft - self.fin_tip_le_ft if self.fin_tip_chord_ft is None else self.fin_tip_chord_ft
        return self.fin_te_ft - self.fin_root_le_ft, tip

    def fin_area_ft2(self) -> float:
        cr, ct = self.fin_chords_ft()
        return 0.5 * (cr + ct) * self.fin_semispan_ft

    def fin_centroid(self) -> tuple[float, float]:
        """(x from nose of the exposed fin's quarter-MAC point, spanwise distance of its MAC from the axis)."""
        cr, ct = self.fin_chords_ft()
        lam = ct / cr
        mac = 2 / 3 * cr * (1 + lam + lam * lam) / (1 + lam)
        y_mac = self.fin_semispan_ft / 3 * (1 + 2 * lam) / (1 + lam)
        tan_le = (self.fin_tip_le_ft - self.fin_root_le_ft) / self.fin_semispan_ft
        return self.fin_root_le_ft + y_mac * tan_le + 0.25 * mac, self.fin_body_radius_ft + y_mac


def store_xml_numbers(path=AIRCRAFT_DIR / STORE / f"{STORE}.xml") -> dict[str, float]:
    """CG and reference area/length from a store's JSBSim XML (numbers live once, there)."""
    path = Path(path)
    try:
        root = ET.parse(path).getroot()
        scale = {"IN": 1 / IN_PER_FT, "FT": 1.0}
        cg_x = float(location_in(root.find("mass_balance"), path, "<mass_balance> <location name=\"CG\">")[0]) * scale["IN"]
        area_el = root.find("metrics/wingarea")
        area = float(area_el.text) * {"IN2": 1 / IN_PER_FT ** 2, "FT2": 1.0}[area_el.get("unit", "FT2")]
        chord_el = root.find("metrics/chord")
        chord = float(chord_el.text) * scale[chord_el.get("unit", "FT")]
    except (OSError, ET.ParseError, AttributeError, KeyError, ValueError) as exc:
        raise InputError(path, f"cannot read CG/wingarea/chord ({exc.__class__.__name__})") from None
    return {"cg_x_ft": cg_x, "s_ref_ft2": area, "l_ref_ft": chord}


def store_reference(path) -> dict[str, float]:
    """The reference area (ft^2) and length (ft) of a store's JSBSim XML."""
    xml = store_xml_numbers(path)
    return {"s_ref_ft2": xml["s_ref_ft2"], "l_ref_ft": xml["l_ref_ft"]}


@lru_cache(maxsize=1)
def eglin_shape(n_stations: int = 60) -> StoreShape:
    """The Eglin store's body and fins from the reference measurements (store_body_radius_profile.csv,
    store_and_case_parameters.csv), CG and references from the store XML."""
    prof = reference_data("eglin", "store_body_radius_profile.csv")
    par = reference_data("eglin", "store_and_case_parameters.csv")
    try:
        rows = list(csv.DictReader(open(prof, encoding="utf-8")))
        xs = np.array([float(r["x_from_nose_ft"]) for r in rows])
        rs = np.array([float(r["r_body_ft"]) for r in rows])
        params = {r["parameter"]: float(r["value_US"]) for r in csv.DictReader(open(par, encoding="utf-8"))
                  if r["value_US"] not in ("", None)}
    except FileNotFoundError as exc:
        raise InputError(exc.filename, "store geometry not found under data/reference/eglin") from None
    length = float(xs[-1])
    edges = np.linspace(0.0, length, n_stations + 1)
    xml = store_xml_numbers()
    root_le = params["fin_root_LE_from_nose"]
    return StoreShape(edges, np.interp(edges, xs, rs), length, xml["cg_x_ft"], xml["s_ref_ft2"], xml["l_ref_ft"],
                      root_le, params["fin_TE_from_nose"], params["fin_tip_LE_from_nose"],
                      params["fin_exposed_semispan_at_cylinder"], float(np.interp(root_le, xs, rs)))


def k_wing_body(tau: float) -> tuple[float, float]:
    """Slender-body interference factors (K_W(B), K_B(W)) for body radius / fin semispan tau (NACA Rep. 1307)."""
    if tau <= 0:
        return 1.0, 0.0
    t = tau
    kwb = (2 / math.pi) * ((1 + t ** 4) * (0.5 * math.atan(0.5 * (1 / t - t)) + math.pi / 4)
                           - t * t * ((1 / t - t) + 2 * math.atan(t))) / (1 - t) ** 2
    return kwb, (1 + t) ** 2 - kwb


def helmbold_per_rad(aspect_ratio: float, mach: float, tan_half_chord_sweep: float) -> float:
    """Lift-curve slope of a low-aspect-ratio wing, DATCOM/Helmbold with Prandtl-Glauert (kappa = 1)."""
    b2 = 1 - mach * mach
    a = aspect_ratio
    return 2 * math.pi * a / (2 + math.sqrt(a * a * (b2 + tan_half_chord_sweep ** 2) + 4))


def sample_points(shape: StoreShape) -> tuple[np.ndarray, np.ndarray]:
    """Where the flow is sampled, in store body axes about the CG (x fwd, y right, z down), ft:
    body stations on the axis (n, 3) and the four fin centroids (4, 3)."""
    xs = shape.stations_ft
    axis = np.column_stack([shape.cg_x_ft - xs, np.zeros_like(xs), np.zeros_like(xs)])
    xf, rf = shape.fin_centroid()
    fins = []
    for phi in shape.fin_roll_deg:
        p = math.radians(phi)
        # Fin direction in the cross plane (y right, z down), roll angle from +z (down) toward +y.
        fins.append([shape.cg_x_ft - xf, rf * math.sin(p), rf * math.cos(p)])
    return axis, np.array(fins)


def carrier_cp_gradient(pert_store: np.ndarray, x_fwd_ft: np.ndarray, stream_store: np.ndarray,
                        d_dz: np.ndarray | None = None) -> np.ndarray:
    """Gradient of the carrier's pressure coefficient at the store's axis stations, store axes
    (x fwd, y right, z down), per ft: (..., n, 3).

    ``pert_store``: the carrier's perturbation air velocity per unit freestream speed at the axis
    stations (..., n, 3); ``x_fwd_ft``: the stations' positions along the axis (n,), forward;
    ``stream_store``: the store's unit velocity relative to the undisturbed air, store axes (..., 3);
    ``d_dz``: the perturbation's derivative across the axis along store z, per ft (..., n, 3), from
    samples off the axis (None: the cross-plane terms are left out).
    Linearised pressure Cp = 2 e.u' (e that unit velocity: minus the stream direction; u' the
    physical perturbation velocity, Prandtl-Glauert being in u' already), as the field itself is
    linear. Along the axis the samples give dCp/dx = 2 e.du'/dx exactly. Across it the field's
    irrotationality (du'_i/dn = du'_n/dx_i) gives
    dCp/dy = 2 (e_x dv'/dx + e_y dv'/dy + e_z dv'/dz) and dCp/dz = 2 (e_x dw'/dx + e_y dv'/dz + e_z dw'/dz):
    the e_z terms (the store's angle to the stream times the cross-plane gradients; at an aircraft
    aoa of 10 deg the sidewash gradient dv'/dz under the wing carries most of the side force) come
    from ``d_dz``; e_y dv'/dy, which needs samples across y, is left out (zero at zero sideslip,
    where the generator's poses are)."""
    d_dx = np.gradient(pert_store, x_fwd_ft, axis=-2)  # (..., n, 3)
    e = np.asarray(stream_store, float)[..., None, :]
    grad = 2.0 * e[..., 0:1] * d_dx
    grad[..., 0] = 2.0 * np.sum(e * d_dx, axis=-1)
    if d_dz is not None:
        grad[..., 1] += 2.0 * e[..., 2] * d_dz[..., 1]
        grad[..., 2] += 2.0 * (e[..., 1] * d_dz[..., 1] + e[..., 2] * d_dz[..., 2])
    return grad


class StoreLoads:
    """Loads of one store shape; ``coefficients`` takes the velocity of the store relative to the
    local air at the sample points (store body axes)."""

    def __init__(self, shape: StoreShape | None = None, boattail_loss: bool = False, cross_every: int = 3,
                 cross_fraction: float = 0.5, axial=None, fin_stall: bool = False,
                 fin_crossflow_cd: float = FLAT_PLATE_CD, crossflow_cd=None,
                 fin_flow: tuple[float, float] = (1.0, 1.0)):
        """``axial(mach, alpha_deg)``: the store's isolated axial force coefficient at zero sideslip
        (default: the Eglin store's reference table, ``isolated.beta0``); ``fin_stall``: each fin's
        normal force as cna sin(i) cos(i) + a flat plate's crossflow drag sin^2(i) in its incidence i
        (default: cna i, the linear form, which a fin at a large incidence overshoots), with
        ``fin_crossflow_cd`` the crossflow drag coefficient on the fin's area (default the flat plate's);
        ``crossflow_cd(crossflow_mach)``: the body's viscous crossflow factor eta Cdc at each station's
        crossflow Mach number (freestream Mach times the crossflow speed ratio; default
        ETA_CROSSFLOW times CDC_CROSSFLOW at every crossflow Mach number); ``fin_flow``: (axial speed,
        density) of the air at the fins over the sampled stream's, the store's own displacement
        flow (default (1, 1): the fins in the sampled stream alone); the crossflow is left as
        sampled, so a faster axial flow lowers the fins' incidence."""
        self.shape = shape or eglin_shape()
        self.axial = axial or (lambda mach, alpha_deg: isolated.beta0("CAT", mach, alpha_deg))
        self.fin_stall = fin_stall
        self.fin_crossflow_cd = fin_crossflow_cd
        self.crossflow_cd = crossflow_cd
        self.fin_flow = fin_flow
        s = self.shape
        area = math.pi * s.radius_ft ** 2
        if not boattail_loss:
            area = np.maximum.accumulate(area)
        self.area_edges = area
        self.dx = np.diff(s.x_ft)
        self.r_mid = 0.5 * (s.radius_ft[1:] + s.radius_ft[:-1])
        self.axis_pts, self.fin_pts = sample_points(s)
        self.fin_area = s.fin_area_ft2()
        self.fin_x, self.fin_r = s.fin_centroid()
        span_pair = 2 * s.fin_semispan_ft
        self.fin_ar = span_pair ** 2 / (2 * self.fin_area)
        cr, ct = s.fin_chords_ft()
        tan_le = (s.fin_tip_le_ft - s.fin_root_le_ft) / s.fin_semispan_ft
        self.fin_tan_half = tan_le - 0.5 * (cr - ct) / s.fin_semispan_ft
        self.kwb, self.kbw = k_wing_body(s.fin_body_radius_ft / (s.fin_body_radius_ft + s.fin_semispan_ft))
        # The body's volume per station (the true profile, boattail included), ft^3.
        a_true = math.pi * s.radius_ft ** 2
        self.volume_ft3 = 0.5 * (a_true[1:] + a_true[:-1]) * self.dx
        # Samples across the body above and below every ``cross_every``-th station (and the last): the
        # pressure field's cross-plane gradient for the buoyancy. At half the radius, not on the
        # surface: at carriage the surface's top line lies on the pylon's lower edge, where the
        # lattice's vortex legs are and the field is not resolved.
        n_ax = len(self.axis_pts)
        self.cross_idx = np.unique(np.append(np.arange(0, n_ax, max(int(cross_every), 1)), n_ax - 1))
        self.cross_h_ft = np.maximum(cross_fraction * self.r_mid[self.cross_idx], 0.02)
        off = np.zeros((len(self.cross_idx), 3))
        off[:, 2] = self.cross_h_ft
        self.cross_pts = np.vstack([self.axis_pts[self.cross_idx] + off, self.axis_pts[self.cross_idx] - off])

    @property
    def n_points(self) -> int:
        """The points the loads use (axis stations and fin centroids); ``points`` adds the cross samples."""
        return len(self.axis_pts) + len(self.fin_pts)

    def points(self) -> np.ndarray:
        """Every point where the carrier's field is sampled, store body axes about the CG, ft: the
        axis stations, the fin centroids (the first ``n_points``), then the cross samples."""
        return np.vstack([self.axis_pts, self.fin_pts, self.cross_pts])

    def cross_derivative(self, pert_store: np.ndarray) -> np.ndarray:
        """d u'/dz (store z, per ft) at every axis station from the perturbation at the cross samples
        (``pert_store``: at all ``points``, store axes, (..., len(points), 3)); central differences
        across the body, linear along the axis between the sampled stations. (..., n_axis, 3)"""
        m = len(self.cross_idx)
        up = pert_store[..., self.n_points:self.n_points + m, :]
        down = pert_store[..., self.n_points + m:, :]
        d = (up - down) / (2.0 * self.cross_h_ft[:, None])
        x = self.axis_pts[:, 0]
        xs = x[self.cross_idx]
        # Stations run aft (x forward decreasing): hat weights on -x, increasing.
        k = np.clip(np.searchsorted(-xs, -x, side="right") - 1, 0, m - 2)
        t = np.clip((xs[k] - x) / (xs[k] - xs[k + 1]), 0.0, 1.0)
        w = np.zeros((len(x), m))
        w[np.arange(len(x)), k] = 1 - t
        w[np.arange(len(x)), k + 1] += t
        return np.einsum("jm,...mk->...jk", w, d)

    def coefficients(self, vel_rel: np.ndarray, mach: float) -> dict[str, np.ndarray]:
        """Coefficients for store velocities relative to the local air ``vel_rel`` (..., n_points, 3) in
        store body axes, per unit freestream speed. Leading axes broadcast (many poses at once)."""
        s = self.shape
        n_ax = len(self.axis_pts)
        va = vel_rel[..., :n_ax, :]
        vf = vel_rel[..., n_ax:n_ax + len(self.fin_pts), :]
        fin_speed, fin_density = self.fin_flow
        if fin_speed != 1.0:
            vf = vf * np.array([fin_speed, 1.0, 1.0])
        q_ratio = np.sum(va * va, axis=-1)  # local dynamic pressure / freestream
        u = va[..., 0]
        v = va[..., 1]
        w = va[..., 2]
        x_arm = s.cg_x_ft - s.stations_ft  # ft forward of the CG, > 0 ahead
        sref, lref = s.s_ref_ft2, s.l_ref_ft
        # Slender body: F_z = -rho V d(A w)/dx; with w at stations, A at edges: d(A w) by differences.
        a_e = self.area_edges
        aw = np.concatenate([np.zeros(w.shape[:-1] + (1,)), 0.5 * (a_e[1:-1] * (w[..., 1:] + w[..., :-1])),
                             (a_e[-1] * w[..., -1])[..., None]], axis=-1)
        av = np.concatenate([np.zeros(v.shape[:-1] + (1,)), 0.5 * (a_e[1:-1] * (v[..., 1:] + v[..., :-1])),
                             (a_e[-1] * v[..., -1])[..., None]], axis=-1)
        # Per unit length rho V d(A w)/dx on the freestream q S: 2 (V/U) d(A w/U)/dx / S, V the local
        # axial speed; w is already in freestream units, so V/U enters once, not the local q ratio.
        dz_pot = -2 * u * np.diff(aw, axis=-1) / sref  # force coefficient per station, z down
        dy_pot = -2 * u * np.diff(av, axis=-1) / sref
        # Viscous crossflow (Allen & Perkins): along minus the crossflow, q_crossflow / q = (w_c/U)^2
        # with w_c in freestream units already.
        wc = np.sqrt(v * v + w * w)
        if self.crossflow_cd is None:
            k = ETA_CROSSFLOW * CDC_CROSSFLOW * 2 * self.r_mid * self.dx / sref * wc
        else:
            k = self.crossflow_cd(mach * wc) * 2 * self.r_mid * self.dx / sref * wc
        dz_visc = -k * w
        dy_visc = -k * v
        fz_st = dz_pot + dz_visc
        fy_st = dy_pot + dy_visc
        # Fins, one by one: normal-to-fin flow at each centroid.
        cna = helmbold_per_rad(self.fin_ar, mach, self.fin_tan_half)
        fz_f = np.zeros(vf.shape[:-2])
        fy_f = np.zeros(vf.shape[:-2])
        roll = np.zeros(vf.shape[:-2])
        fz_c = np.zeros(vf.shape[:-2])
        fy_c = np.zeros(vf.shape[:-2])
        for i, phi in enumerate(s.fin_roll_deg):
            p = math.radians(phi)
            n = np.array([math.cos(p), -math.sin(p)])  # fin normal in (y, z): perpendicular to (sin, cos)
            vn = vf[..., i, 1] * n[0] + vf[..., i, 2] * n[1]
            ut = np.maximum(vf[..., i, 0], 1e-9)
            qr = np.sum(vf[..., i, :] ** 2, axis=-1) * fin_density
            if self.fin_stall:
                ang = np.arctan2(vn, vf[..., i, 0])  # incidence, +-180 deg (the fin trailing edge first beyond 90)
                shape_fn = (cna * np.sin(ang) * np.cos(ang)
                            + self.fin_crossflow_cd * np.sin(ang) * np.abs(np.sin(ang)))
            else:
                shape_fn = cna * np.arctan2(vn, ut)  # local incidence of the fin
            f = -qr * shape_fn * self.fin_area / sref  # along +n; opposes the normal velocity
            fy_i, fz_i = f * n[0], f * n[1]
            fy_f = fy_f + self.kwb * fy_i
            fz_f = fz_f + self.kwb * fz_i
            fy_c = fy_c + self.kbw * fy_i
            fz_c = fz_c + self.kbw * fz_i
            # Rolling moment about +x (fwd) of the fin force at its centroid (y, z) = r (sin, cos).
            roll = roll + self.kwb * (self.fin_r * math.sin(p) * fz_i - self.fin_r * math.cos(p) * fy_i)
        fin_arm = s.cg_x_ft - self.fin_x
        fz_body = np.sum(fz_st, axis=-1)
        fy_body = np.sum(fy_st, axis=-1)
        my_body = np.sum(fz_st * x_arm, axis=-1)  # pitch: -z force ahead of the CG -> nose up
        mz_body = np.sum(fy_st * x_arm, axis=-1)  # yaw: +y force ahead of the CG -> nose right
        fz = fz_body + fz_f + fz_c
        fy = fy_body + fy_f + fy_c
        cn = -fz
        cy = fy
        clm = (-my_body - (fz_f + fz_c) * fin_arm) / lref
        cln = (mz_body + (fy_f + fy_c) * fin_arm) / lref
        cll = roll / lref
        # Axial: isolated CA at the mean local angle of attack, local dynamic pressure.
        alpha_loc = np.degrees(np.arctan2(np.sqrt(v * v + w * w), np.maximum(u, 1e-9)))
        alpha_mean = np.sum(alpha_loc * self.dx, axis=-1) / s.length_ft
        cat = self.axial(mach, alpha_mean) * np.mean(q_ratio, axis=-1)
        return {"CN": cn, "CLM": clm, "CY": cy, "CLN": cln, "CLL": cll, "CAT": cat}

    def buoyancy(self, grad_cp: np.ndarray) -> dict[str, np.ndarray]:
        """Loads of a pressure field on the body's volume: force = -sum over stations of
        volume * grad p, moments of those station forces about the CG (a pressure force on a
        circular section acts through the axis: no rolling moment; the fins' volume is neglected).

        ``grad_cp``: gradient of the field's pressure coefficient at the axis stations, store axes
        (x fwd, y right, z down), per ft (..., n_stations, 3). Coefficients on the freestream dynamic
        pressure, as ``coefficients``; in a linear pressure field the force is -Vol grad p exactly."""
        f = -np.einsum("n,...nk->...nk", self.volume_ft3, grad_cp) / self.shape.s_ref_ft2  # per station, store axes
        x_arm = self.shape.cg_x_ft - self.shape.stations_ft  # ft forward of the CG
        lref = self.shape.l_ref_ft
        fx, fy, fz = f[..., 0], f[..., 1], f[..., 2]
        return {"CN": -np.sum(fz, axis=-1), "CLM": -np.sum(fz * x_arm, axis=-1) / lref,
                "CY": np.sum(fy, axis=-1), "CLN": np.sum(fy * x_arm, axis=-1) / lref,
                "CLL": np.zeros(fx.shape[:-1]), "CAT": -np.sum(fx, axis=-1)}

    def uniform(self, alpha_deg, beta_deg, mach: float) -> dict[str, np.ndarray]:
        """Coefficients in uniform flow at the store's own alpha, beta (deg): the isolated store by this model."""
        a = np.radians(np.asarray(alpha_deg, float))
        b = np.radians(np.asarray(beta_deg, float))
        vel = np.stack([np.cos(a) * np.cos(b), np.sin(b) * np.ones_like(a), np.sin(a) * np.cos(b)], axis=-1)
        vel = np.broadcast_to(vel[..., None, :], vel.shape[:-1] + (self.n_points, 3))
        return self.coefficients(vel, mach)

    def slope_per_rad(self, coef: str, mach: float, half_width_deg: float = 5.0) -> float:
        """Central-difference alpha slope of the model's isolated coefficient at 0 deg, per rad (the
        secant ``isolated.slope_per_rad`` takes of the data)."""
        h = half_width_deg
        return float((self.uniform(h, 0.0, mach)[coef] - self.uniform(-h, 0.0, mach)[coef]) / math.radians(2 * h))
