"""A compact vortex-lattice method (numpy) that also returns induced velocities at arbitrary points.

Horseshoe vortices on flat trapezoidal panels (bound leg on the panel's quarter chord, control
point on its three-quarter chord, trailing legs to downstream infinity along +x), Katz & Plotkin,
"Low-Speed Aerodynamics", 2nd ed., sections 12.3-12.4. Frame: structural (x aft, y right, z up),
feet; the freestream air velocity relative to the aircraft is V (cos a, 0, sin a).

Compressibility by the Prandtl-Glauert/Goethert rule: the incompressible problem is solved on the
geometry stretched by 1/beta in x (beta = sqrt(1 - M^2)); at a field point (x, y, z) the
perturbation velocity is (U/beta, V, W) of the stretched problem at (x/beta, y, z). The
lift of the physical wing is that of the stretched one: CL_alpha = CL_alpha,inc(A beta)/beta.

Why not AeroSandbox: its VLM does return velocities at points, but it brings casadi and the
problem here (a few hundred flat panels, velocities at ~10^5 points) is ~150 lines of numpy
that the tests verify against closed-form results.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

FAR_FT = 1.0e5  # length of the "semi-infinite" trailing legs
CORE_FT = 0.05  # vortex core radius (Rankine-like cut-off) for the control points (the solve)
# Field points within about a panel size of the discrete vortex sheet are not resolved by the
# lattice (their velocity there is an artifact of the discretisation); a core of a quarter of the
# smallest panel dimension bounds them without changing the far field.
FIELD_CORE_FT = 0.25


@dataclass
class Lattice:
    a: np.ndarray  # (n, 3) bound-leg start (left end seen from behind)
    b: np.ndarray  # (n, 3) bound-leg end
    cp: np.ndarray  # (n, 3) control points
    normal: np.ndarray  # (n, 3) unit normals


def trapezoid_panels(root_le, root_chord, tip_chord, span, le_sweep_deg, dihedral_deg, n_chord, n_span,
                     vertical=False, cosine=True, span_fractions=None):
    """Panel corners of one trapezoidal surface from its root leading edge toward +y (or -z if vertical).

    ``span_fractions``: optional fractions of the span (0 < f < 1) that must be panel edges (e.g. a
    pylon's position, so that the pylon's trailing legs run along a wing panel edge, never through a
    control point). Returns (le_inner, le_outer, te_inner, te_outer) arrays of shape (n_chord*n_span, 3)."""
    root_le = np.asarray(root_le, float)
    tan_le = math.tan(math.radians(le_sweep_deg))
    g = math.radians(dihedral_deg)
    edges = [0.0, *sorted(f for f in (span_fractions or []) if 0 < f < 1), 1.0]
    t = [0.0]
    for lo, hi in zip(edges[:-1], edges[1:]):
        n = max(2, round(n_span * (hi - lo)))
        u = 0.5 * (1 - np.cos(np.linspace(0, math.pi, n + 1))) if cosine else np.linspace(0, 1, n + 1)
        t.extend(lo + (hi - lo) * u[1:])  # denser at root, tip and the given edges
    t = np.array(t)
    s = t * span
    if vertical:
        d_span = np.array([0.0, 0.0, -1.0])  # downward plate (pylon)
        along = s
    else:
        d_span = np.array([0.0, math.cos(g), math.sin(g)])
        along = s * math.cos(g)
    le = root_le[None, :] + s[:, None] * d_span[None, :] + np.outer(along * tan_le, [1.0, 0, 0])
    chord = root_chord + (tip_chord - root_chord) * t
    fr = np.linspace(0, 1, n_chord + 1)
    out = []
    for j in range(len(t) - 1):
        for i in range(n_chord):
            p_in_le = le[j] + np.array([fr[i] * chord[j], 0, 0])
            p_in_te = le[j] + np.array([fr[i + 1] * chord[j], 0, 0])
            p_out_le = le[j + 1] + np.array([fr[i] * chord[j + 1], 0, 0])
            p_out_te = le[j + 1] + np.array([fr[i + 1] * chord[j + 1], 0, 0])
            out.append((p_in_le, p_out_le, p_in_te, p_out_te))
    arr = np.array(out)
    return arr[:, 0], arr[:, 1], arr[:, 2], arr[:, 3]


def mirror_y(corners):
    """Mirror a surface to y < 0, keeping the bound legs' orientation (left to right seen from behind)."""
    le_in, le_out, te_in, te_out = (c * np.array([1.0, -1.0, 1.0]) for c in corners)
    return le_out, le_in, te_out, te_in


def lattice_from_corners(surfaces: list, beta: float = 1.0) -> Lattice:
    """Build the horseshoe lattice from panel corners (le_left, le_right, te_left, te_right), stretched by 1/beta in x."""
    a, b, cp, nrm = [], [], [], []
    st = np.array([1.0 / beta, 1.0, 1.0])
    for le_l, le_r, te_l, te_r in surfaces:
        le_l, le_r, te_l, te_r = (c * st for c in (le_l, le_r, te_l, te_r))
        a.append(le_l + 0.25 * (te_l - le_l))
        b.append(le_r + 0.25 * (te_r - le_r))
        mid_l = le_l + 0.75 * (te_l - le_l)
        mid_r = le_r + 0.75 * (te_r - le_r)
        cp.append(0.5 * (mid_l + mid_r))
        n = np.cross(te_r - le_l, le_r - te_l)
        # Diagonals (TE_right - LE_left) x (LE_right - TE_left): +z for a surface spanning +y.
        n = n / np.linalg.norm(n, axis=1)[:, None]
        nrm.append(n)
    return Lattice(np.vstack(a), np.vstack(b), np.vstack(cp), np.vstack(nrm))


def _segment_velocity(p, a, b, core=CORE_FT):
    """Velocity at points p (m,3) induced by unit-strength straight vortex segments a->b (n,3): (m, n, 3)."""
    r1 = p[:, None, :] - a[None, :, :]
    r2 = p[:, None, :] - b[None, :, :]
    r0 = (b - a)[None, :, :]
    cross = np.cross(r1, r2)
    c2 = np.einsum("ijk,ijk->ij", cross, cross)
    l0 = np.einsum("ijk,ijk->ij", r0, r0)
    n1 = np.linalg.norm(r1, axis=2)
    n2 = np.linalg.norm(r2, axis=2)
    dot = np.einsum("ijk,ijk->ij", r0, r1 / np.maximum(n1, 1e-12)[..., None] - r2 / np.maximum(n2, 1e-12)[..., None])
    # Rankine-like core: |r x r0|^2/|r0|^2 is the squared distance from the line.
    k = dot / (4 * math.pi * (c2 + (core * core) * l0))
    return cross * k[..., None]


def horseshoe_velocity(p, lat: Lattice, chunk: int = 2000, core: float = CORE_FT):
    """Velocity at points p (m,3) per unit circulation of each horseshoe: (m, n, 3). Stretched coordinates."""
    far = np.array([FAR_FT, 0.0, 0.0])
    out = np.empty((len(p), len(lat.a), 3))
    for s in range(0, len(p), chunk):
        q = p[s:s + chunk]
        out[s:s + chunk] = (_segment_velocity(q, lat.a + far, lat.a, core) + _segment_velocity(q, lat.a, lat.b, core)
                            + _segment_velocity(q, lat.b, lat.b + far, core))
    return out


def solve(lat: Lattice, rhs_normal_velocity: np.ndarray) -> np.ndarray:
    """Circulations (columns per right-hand side) making the normal velocity at every control point vanish.

    ``rhs_normal_velocity``: (n,) or (n, k), the normal component of the onset flow at each control point."""
    aic = np.einsum("ijk,ik->ij", horseshoe_velocity(lat.cp, lat), lat.normal)
    return np.linalg.solve(aic, -np.asarray(rhs_normal_velocity))


def induced_velocity(points_ft, lat: Lattice, gamma: np.ndarray, beta: float = 1.0, chunk: int = 1000,
                     core: float = FIELD_CORE_FT) -> np.ndarray:
    """Physical perturbation velocity at physical points from circulations ``gamma`` (n,) or (n, k): (m, 3[, k])."""
    p = np.asarray(points_ft, float) * np.array([1.0 / beta, 1.0, 1.0])
    g = gamma if gamma.ndim == 2 else gamma[:, None]
    out = np.empty((len(p), 3, g.shape[1]))
    for s in range(0, len(p), chunk):
        h = horseshoe_velocity(p[s:s + chunk], lat, chunk, core)
        out[s:s + chunk] = np.einsum("mnk,nj->mkj", h, g)
    out[:, 0, :] /= beta
    return out if gamma.ndim == 2 else out[..., 0]


def lift_coefficient(lat: Lattice, gamma: np.ndarray, v_inf: float, s_ref: float) -> float:
    """Kutta-Joukowski lift (z force for flat panels, freestream along x) of the lattice / (q S)."""
    seg = lat.b - lat.a  # bound legs, stretched; y and z spans are physical
    force = np.cross(np.array([1.0, 0.0, 0.0])[None, :] * v_inf, seg) * gamma[:, None]  # rho = 1
    return float(force[:, 2].sum() / (0.5 * v_inf ** 2 * s_ref))
