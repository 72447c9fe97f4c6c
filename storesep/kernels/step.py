"""The coupler's fast path, written once: the coupled free-flight step, the relative kinematics,
the clearance monitor's look rule and the ejector stroke's steps. The CTS replay
(storesep/replay/cts.py) flies the same step against a virtual carrier.

This file is plain Python and runs as it is. Where a C compiler is found, ``pip install`` also
compiles it with Cython (types and C functions declared in ``step.pxd`` beside it); the
compiled module then shadows this file on import, and ``STORESEP_PURE_PYTHON=1`` makes storesep
load this file instead (``storesep.kernels``). Both run the same operations on IEEE doubles in
the order written here (the build turns off fused multiply-add), so both give the same floats:
every sum is written out in a fixed order, no numpy call decides one.

Contracts are named: ``Lockstep`` (what a coupled step reads, writes and runs), ``Relative``
(the store's state relative to the aircraft), ``LookState`` (the clearance monitor's bounds, the
monitor's own object, handed to ``free_run`` and ``next_look``) and ``FreeRunEnd``; for the
stroke ``Ejection`` (the ejector set and each foot's travel and cut time), ``Sampler`` (the
force samples for a rate integrator), ``Recoil`` (the reaction on the carrier), ``Stroke`` (the
ejectors driven one step ahead, and the stroke's record) and ``StrokeRunEnd``.

A read is the 32 floats of ``record.READ`` (both bodies' raw states, aircraft first, then the
aircraft's alpha, Nz and Mach and the store's grid flag); matrices are row-major (m0 .. m8).
"""

from array import array
from math import inf

try:
    import cython
except ImportError:  # Cython is not installed: this module runs as Python
    from storesep.kernels import _shadow as cython

if cython.compiled:  # C's libm, which Python's math module calls too: the same floats
    from cython.cimports.libc.math import copysign, cos, isnan, sin, sqrt
else:
    from math import copysign, cos, isnan, sin, sqrt

from storesep.kernels.record import BODY, GRID, PHASES, READ, RECORD

# record.READ's offsets (one source: record.py).
_AC = READ.ac.start
_ST = READ.st.start
_POS = BODY.pos_ecef_ft.start
_UVW = BODY.uvw_fps.start
_PQR = BODY.pqr_rad_s.start
_ORI = BODY.orient.start
_ALPHA = READ.ac_alpha_deg
_MACH = READ.ac_mach
_N_READ = READ.size
_N_RECORD = RECORD.size
_RD = RECORD.read.start
_EJ = RECORD.ejector_lbf.start
_N_EJ = RECORD.ejector_lbf.stop - _EJ
_BOX = 15  # one part box in LookState.boxes: rotation 9, centre 3, half extents 3


class Mat3:
    """A 3x3 matrix, row-major: m0 m1 m2 / m3 m4 m5 / m6 m7 m8."""

    def __init__(self):
        self.m0 = self.m1 = self.m2 = self.m3 = self.m4 = self.m5 = self.m6 = self.m7 = self.m8 = 0.0

    def tuple9(self):
        """The nine elements, row by row."""
        return (self.m0, self.m1, self.m2, self.m3, self.m4, self.m5, self.m6, self.m7, self.m8)


def ecef_to_body_into(lat, lon, phi, theta, psi, r):
    """JSBSim's Tec2b (ECEF to body axes) into ``r`` (a Mat3) from geodetic latitude, longitude
    and the local Euler angles phi, theta, psi (rad): body-from-local times local-from-ECEF."""
    sl = sin(lat)
    cl = cos(lat)
    so = sin(lon)
    co = cos(lon)
    l00 = -sl * co
    l01 = -sl * so
    l02 = cl
    l10 = -so
    l11 = co
    l20 = -cl * co
    l21 = -cl * so
    l22 = -sl
    cps = cos(psi)
    sps = sin(psi)
    cth = cos(theta)
    sth = sin(theta)
    cph = cos(phi)
    sph = sin(phi)
    b00 = cth * cps
    b01 = cth * sps
    b02 = -sth
    b10 = sph * sth * cps - cph * sps
    b11 = sph * sth * sps + cph * cps
    b12 = sph * cth
    b20 = cph * sth * cps + sph * sps
    b21 = cph * sth * sps - sph * cps
    b22 = cph * cth
    r.m0 = b00 * l00 + b01 * l10 + b02 * l20
    r.m1 = b00 * l01 + b01 * l11 + b02 * l21
    r.m2 = b00 * l02 + b02 * l22
    r.m3 = b10 * l00 + b11 * l10 + b12 * l20
    r.m4 = b10 * l01 + b11 * l11 + b12 * l21
    r.m5 = b10 * l02 + b12 * l22
    r.m6 = b20 * l00 + b21 * l10 + b22 * l20
    r.m7 = b20 * l01 + b21 * l11 + b22 * l21
    r.m8 = b20 * l02 + b22 * l22


def ecef_to_body9(lat, lon, phi, theta, psi):
    """``ecef_to_body_into`` as a row-major 9-tuple."""
    r = Mat3()
    ecef_to_body_into(lat, lon, phi, theta, psi, r)
    return r.tuple9()


class Relative:
    """The store's state relative to the aircraft at one step (``relative_into``).

    ec_to_a, ec_to_s: both bodies' ECEF-to-body matrices; a_to_s: aircraft-to-store matrix;
    d_a: aircraft CG to store CG, aircraft body axes (ft); r_rel: d_a less the carriage point
    (ft); v_rel: d/dt of r_rel in aircraft axes (ft/s); w_rel: the store's rate relative to the
    aircraft, store axes (rad/s); v_mag_fps, w_mag_rad_s: their magnitudes.
    """

    def __init__(self):
        self.ec_to_a = Mat3()
        self.ec_to_s = Mat3()
        self.a_to_s = Mat3()
        self.d0 = self.d1 = self.d2 = 0.0
        self.r0 = self.r1 = self.r2 = 0.0
        self.v0 = self.v1 = self.v2 = 0.0
        self.w0 = self.w1 = self.w2 = 0.0
        self.v_mag_fps = self.w_mag_rad_s = 0.0

    @property
    def d_a(self):
        return (self.d0, self.d1, self.d2)

    @property
    def r_rel(self):
        return (self.r0, self.r1, self.r2)

    @property
    def v_rel(self):
        return (self.v0, self.v1, self.v2)

    @property
    def w_rel(self):
        return (self.w0, self.w1, self.w2)


def relative_into(x, c0, c1, c2, o):
    """The relative state (``Relative``) of a read ``x`` (record.READ, a list) into ``o``; (c0,
    c1, c2): the carriage point from the aircraft CG, aircraft body axes (ft)."""
    _relative_at(array("d", x), 0, c0, c1, c2, o)


def _relative_at(x, at, c0, c1, c2, o):
    """``relative_into`` of the read at x[at:] (doubles: a record row's read in place)."""
    a = o.ec_to_a
    s = o.ec_to_s
    m = o.a_to_s
    ecef_to_body_into(x[at + _AC + _ORI], x[at + _AC + _ORI + 1], x[at + _AC + _ORI + 2], x[at + _AC + _ORI + 3], x[at + _AC + _ORI + 4], a)
    ecef_to_body_into(x[at + _ST + _ORI], x[at + _ST + _ORI + 1], x[at + _ST + _ORI + 2], x[at + _ST + _ORI + 3], x[at + _ST + _ORI + 4], s)
    dx = x[at + _ST + _POS] - x[at + _AC + _POS]
    dy = x[at + _ST + _POS + 1] - x[at + _AC + _POS + 1]
    dz = x[at + _ST + _POS + 2] - x[at + _AC + _POS + 2]
    d0 = a.m0 * dx + a.m1 * dy + a.m2 * dz
    d1 = a.m3 * dx + a.m4 * dy + a.m5 * dz
    d2 = a.m6 * dx + a.m7 * dy + a.m8 * dz
    # a_to_s = S A^T: element (i, j) is row i of S dotted with row j of A.
    m.m0 = s.m0 * a.m0 + s.m1 * a.m1 + s.m2 * a.m2
    m.m1 = s.m0 * a.m3 + s.m1 * a.m4 + s.m2 * a.m5
    m.m2 = s.m0 * a.m6 + s.m1 * a.m7 + s.m2 * a.m8
    m.m3 = s.m3 * a.m0 + s.m4 * a.m1 + s.m5 * a.m2
    m.m4 = s.m3 * a.m3 + s.m4 * a.m4 + s.m5 * a.m5
    m.m5 = s.m3 * a.m6 + s.m4 * a.m7 + s.m5 * a.m8
    m.m6 = s.m6 * a.m0 + s.m7 * a.m1 + s.m8 * a.m2
    m.m7 = s.m6 * a.m3 + s.m7 * a.m4 + s.m8 * a.m5
    m.m8 = s.m6 * a.m6 + s.m7 * a.m7 + s.m8 * a.m8
    ua = x[at + _AC + _UVW]
    va = x[at + _AC + _UVW + 1]
    wa = x[at + _AC + _UVW + 2]
    us = x[at + _ST + _UVW]
    vs = x[at + _ST + _UVW + 1]
    ws = x[at + _ST + _UVW + 2]
    ps = x[at + _ST + _PQR]
    qs = x[at + _ST + _PQR + 1]
    rs = x[at + _ST + _PQR + 2]
    pa = x[at + _AC + _PQR]
    qa = x[at + _AC + _PQR + 1]
    ra = x[at + _AC + _PQR + 2]
    # C_a v_s,ec = a_to_s^T uvw_s and C_a v_ec_a,ec = uvw_a; minus the aircraft's rotation w_a x d.
    v0 = us * m.m0 + vs * m.m3 + ws * m.m6 - ua - (qa * d2 - ra * d1)
    v1 = us * m.m1 + vs * m.m4 + ws * m.m7 - va - (ra * d0 - pa * d2)
    v2 = us * m.m2 + vs * m.m5 + ws * m.m8 - wa - (pa * d1 - qa * d0)
    w0 = ps - (m.m0 * pa + m.m1 * qa + m.m2 * ra)
    w1 = qs - (m.m3 * pa + m.m4 * qa + m.m5 * ra)
    w2 = rs - (m.m6 * pa + m.m7 * qa + m.m8 * ra)
    o.d0 = d0
    o.d1 = d1
    o.d2 = d2
    o.r0 = d0 - c0
    o.r1 = d1 - c1
    o.r2 = d2 - c2
    o.v0 = v0
    o.v1 = v1
    o.v2 = v2
    o.w0 = w0
    o.w1 = w1
    o.w2 = w2
    o.v_mag_fps = sqrt(v0 * v0 + v1 * v1 + v2 * v2)
    o.w_mag_rad_s = sqrt(w0 * w0 + w1 * w1 + w2 * w2)


def relative_state(x, carriage_a_ft):
    """A new ``Relative`` of the read ``x`` (32 floats, record.READ; a list) about the carriage
    point (3 floats, aircraft body axes, ft)."""
    x = list(x)
    if len(x) < _N_READ:
        raise ValueError(f"relative_state: a read has {_N_READ} values, got {len(x)}")
    o = Relative()
    relative_into(x, float(carriage_a_ft[0]), float(carriage_a_ft[1]), float(carriage_a_ft[2]), o)
    return o


# -- the clearance monitor's look rule -------------------------------------------------------

class LookState:
    """The clearance monitor's bounds (storesep/clearance/monitor.py holds one and reads it by
    name): part i's lower bound is expiry_ft[i] - travel_ft; a look is due once the travel since
    the last one, unchecked_ft, reaches slack_ft (all ft).

    boxes: the part boxes packed (rotation 9, centre 3, half extents 3 per part, aircraft body
    axes, ft); skipped: the parts not counted; store_radius_ft: the sphere about the store's CG
    that holds its boxes; margin: the factor on the per-step travel bound; min_distance_ft: the
    minimum so far over the counted parts (inf before any)."""

    def __init__(self, boxes, n_parts, store_radius_ft, margin):
        if len(boxes) != _BOX * n_parts:
            raise ValueError(f"LookState: {_BOX} values per part box, got {len(boxes)} for {n_parts} parts")
        self.boxes = [float(v) for v in boxes]
        self.n_parts = n_parts
        self.store_radius_ft = float(store_radius_ft)
        self.margin = float(margin)
        self.expiry_ft = [-inf] * n_parts  # unknown: query
        self.skipped = [False] * n_parts
        self.travel_ft = 0.0  # cumulative travel at the last look
        self.unchecked_ft = 0.0  # travel since the last look
        self.slack_ft = -inf  # the travel the bounds allow before a part could need a query
        self.min_distance_ft = inf


def sphere_bound(boxes, p, r0, r1, r2, store_radius_ft):
    """A lower bound on the store's distance to part p (ft): the store CG (r0, r1, r2, aircraft
    body axes, ft) to the part's box, less the store's radius. Each local coordinate's three
    products are summed as (first + third) + second: the order these bounds have always been
    computed in (the results depend on it to the last bit)."""
    o = _BOX * p
    a0 = boxes[o]
    a1 = boxes[o + 1]
    a2 = boxes[o + 2]
    a3 = boxes[o + 3]
    a4 = boxes[o + 4]
    a5 = boxes[o + 5]
    a6 = boxes[o + 6]
    a7 = boxes[o + 7]
    a8 = boxes[o + 8]
    q0 = r0 - boxes[o + 9]
    q1 = r1 - boxes[o + 10]
    q2 = r2 - boxes[o + 11]
    h0 = boxes[o + 12]
    h1 = boxes[o + 13]
    h2 = boxes[o + 14]
    e0 = abs((a0 * q0 + a2 * q2) + a1 * q1) - h0
    e1 = abs((a3 * q0 + a5 * q2) + a4 * q1) - h1
    e2 = abs((a6 * q0 + a8 * q2) + a7 * q1) - h2
    if e0 < 0.0:
        e0 = 0.0
    if e1 < 0.0:
        e1 = 0.0
    if e2 < 0.0:
        e2 = 0.0
    return sqrt(e0 * e0 + e1 * e1 + e2 * e2) - store_radius_ft


def sphere_bounds(s, r0, r1, r2):
    """``sphere_bound`` of every part, as a list (ft)."""
    return [sphere_bound(s.boxes, p, r0, r1, r2, s.store_radius_ft) for p in range(s.n_parts)]


def step_travel_ft(s, v_mag_fps, w_mag_rad_s, dt_s):
    """The travel since the last look after one more step of dt_s at relative speed |v_rel|
    (ft/s) and rate |w_rel| (rad/s): a bound on how far any store point moved."""
    return s.unchecked_ft + s.margin * dt_s * (v_mag_fps + w_mag_rad_s * s.store_radius_ft)


def moved(s, v_mag_fps, w_mag_rad_s, dt_s):
    """The store flew one step (``step_travel_ft``). True when a part could now be a new
    minimum or a contact: then the monitor must look (``look_begin``)."""
    s.unchecked_ft = step_travel_ft(s, v_mag_fps, w_mag_rad_s, dt_s)
    return not s.unchecked_ft < s.slack_ft


def _threshold_ft(s):
    """max(the minimum so far, 0) (ft), as Python's max(minimum, 0.0) picks it."""
    m = s.min_distance_ft
    return 0.0 if 0.0 > m else m


def look_begin(s, r0, r1, r2, exact):
    """A look at the store CG (r0, r1, r2; aircraft body axes, ft) after ``moved``: the parts
    whose bound has run out, and those that would within as much travel again, are refreshed by
    the sphere bound where it clears the threshold; the others whose bound has run out need an
    exact query. With ``exact`` a list, the look is made: those parts' indices are appended to
    it (the caller queries them, ``look_exact``, then calls ``look_end``). With ``exact`` None,
    the look is made only if no exact query is due (then ``look_end`` too): returns False and
    changes nothing otherwise."""
    travel_ft = s.unchecked_ft
    travel = s.travel_ft + travel_ft
    threshold = _threshold_ft(s)
    limit = travel + threshold
    # Refreshing early the parts that would run out within as much travel again makes their
    # next refresh fall in the same look as others'.
    ahead = limit + travel_ft
    expiry = s.expiry_ft
    boxes = s.boxes
    skipped = s.skipped
    store_r = s.store_radius_ft
    fresh = []
    for i in range(s.n_parts):
        e = expiry[i]
        if e <= ahead and not skipped[i]:
            b = sphere_bound(boxes, i, r0, r1, r2, store_r)
            if b > threshold:
                later = b + travel
                if later > e:  # Python's max(e, later)
                    fresh.append((i, later))
            elif e <= limit:
                if exact is None:
                    return False
                exact.append(i)
    for i, later in fresh:
        expiry[i] = later
    s.travel_ft = travel
    s.unchecked_ft = 0.0
    if exact is None:
        look_end(s)
    return True


def look_exact(s, i, distance_ft):
    """Part i's exact distance (ft) at the look: its bound starts again from there."""
    s.expiry_ft[i] = distance_ft + s.travel_ft


def look_end(s):
    """After a look (and the minimum it may have lowered): the slack until the next one."""
    threshold = _threshold_ft(s)
    expiry = s.expiry_ft
    skipped = s.skipped
    first = True
    low = 0.0
    for i in range(s.n_parts):
        e = expiry[i]
        if not skipped[i] and (first or e < low):  # Python's min over the counted parts
            low = e
            first = False
    s.slack_ft = inf if first else low - s.travel_ft - threshold


def next_look(s, v_mag_fps, w_mag_rad_s, r_cg_a_ft, k, dt_s):
    """The clearance monitor over recorded steps k, k + 1, ... (relative speeds in ft/s and
    rates in rad/s, lists; store CGs in aircraft body axes, a flat list of 3 per step, ft):
    the steps' travel, and the looks the sphere bounds settle, are made here. Returns the first
    step whose look needs an exact query (its travel counted: ``look_begin`` with a list next),
    or the number of steps if none does."""
    n = len(v_mag_fps)
    while k < n:
        if moved(s, v_mag_fps[k], w_mag_rad_s[k], dt_s):
            if not look_begin(s, r_cg_a_ft[3 * k], r_cg_a_ft[3 * k + 1], r_cg_a_ft[3 * k + 2], None):
                return k
        k += 1
    return n


# -- the coupled step ------------------------------------------------------------------------

class Lockstep:
    """What every coupled step of a release reads, writes and runs: ``getters`` (record.READ
    order), the five grid inputs' setters (record.GRID order), the two bodies' run methods
    (aircraft, store), the step dt_s (s), the last step n_steps, the carriage point (aircraft body
    axes, ft), the separation distance squared (ft^2) and ``progress(k + 1, n_steps)`` after each
    step (or None). The record: ``records``, room for a row of record.RECORD's doubles per step k
    = 0 .. n_steps, one after the other (an array.array, the steps' rows written in place: numpy
    reads it without a copy), of which the first ``n_records`` rows are written.

    The aircraft's getters and run are those of its FDM in a release; a CTS replay puts its
    virtual carrier there (storesep/replay/carrier.py), whose getters give its state as a body's
    is read, so that the store's state relative to it is formed here too."""

    def __init__(self, n_steps, dt_s, carriage_a_ft, separation2_ft2, getters, setters, runs, progress):
        if len(getters) != _N_READ or len(setters) != GRID.size or len(runs) != 2:
            raise ValueError(f"Lockstep: {_N_READ} getters, {GRID.size} setters and 2 runs, got "
                             f"{len(getters)}, {len(setters)} and {len(runs)}")
        self.n_steps = n_steps
        self.dt_s = float(dt_s)
        self.c0 = float(carriage_a_ft[0])
        self.c1 = float(carriage_a_ft[1])
        self.c2 = float(carriage_a_ft[2])
        self.separation2_ft2 = float(separation2_ft2)
        self.getters = list(getters)
        self.set_x_ft = setters[GRID.x_ft]
        self.set_y_ft = setters[GRID.y_ft]
        self.set_z_ft = setters[GRID.z_ft]
        self.set_aoa_deg = setters[GRID.aoa_deg]
        self.set_mach = setters[GRID.mach]
        self.run_aircraft = runs[0]
        self.run_store = runs[1]
        self.records = array("d", bytes(8 * _N_RECORD * (n_steps + 1)))
        self._rec = self.records  # compiled: a typed view of the same memory
        self.n_records = 0
        self.progress = progress


def read(lk):
    """What a step reads (record.READ), as a list of floats."""
    getters = lk.getters
    x = [None] * _N_READ  # sized once: a comprehension would grow it five times
    for i in range(_N_READ):
        x[i] = getters[i]()
    return x


def relative(lk, x, o):
    """``relative_into`` about the lockstep's carriage point."""
    relative_into(x, lk.c0, lk.c1, lk.c2, o)


def _next_row(lk):
    """Where the next record row starts in ``lk._rec``."""
    o = lk.n_records * _N_RECORD
    if o + _N_RECORD > len(lk._rec):
        raise ValueError(f"Lockstep: room for {lk.n_steps + 1} steps' rows, all written")
    return o


def _read_at(lk, at):
    """What a step reads (record.READ) into lk._rec[at:], in place."""
    getters = lk.getters
    r = lk._rec
    for i in range(_N_READ):
        r[at + i] = getters[i]()


def _record_row(lk, o, t_s, phase, ejector_lbf):
    """The row at o (its read already in place) completed and counted."""
    if len(ejector_lbf) != _N_EJ:
        raise ValueError(f"record: {_N_EJ} ejector forces, got {len(ejector_lbf)}")
    r = lk._rec
    r[o] = t_s
    r[o + 1] = phase
    for i in range(_N_EJ):
        r[o + _EJ + i] = ejector_lbf[i]
    lk.n_records += 1


def record(lk, t_s, phase, x, ejector_lbf):
    """The step's record row, written after the last: t, the phase, what was read, the ejector
    forces (record.RECORD)."""
    o = _next_row(lk)
    r = lk._rec
    for i in range(_N_READ):
        r[o + _RD + i] = x[i]
    _record_row(lk, o, t_s, phase, ejector_lbf)


def separated(lk, o):
    """Whether the store CG is the separation distance from its carriage position."""
    return o.r0 ** 2 + o.r1 ** 2 + o.r2 ** 2 >= lk.separation2_ft2


def advance(lk, k, x, o, alpha_prev_deg):
    """Step k's end: the grid inputs for the next state (the position and the aircraft's alpha
    predicted one step ahead: inputs act on the next step's state), both FDMs step, progress.
    Returns this step's alpha (deg), the next step's alpha_prev_deg."""
    return _advance(lk, k, x[_ALPHA], x[_MACH], o, alpha_prev_deg)


def _advance(lk, k, alpha, mach, o, alpha_prev_deg):
    """``advance`` with the step's alpha (deg) and Mach read."""
    dt = lk.dt_s
    lk.set_x_ft(o.r0 + o.v0 * dt)
    lk.set_y_ft(o.r1 + o.v1 * dt)
    lk.set_z_ft(o.r2 + o.v2 * dt)
    lk.set_aoa_deg(2.0 * alpha - alpha_prev_deg)
    lk.set_mach(mach)
    lk.run_aircraft()
    lk.run_store()
    if lk.progress is not None:
        lk.progress(k + 1, lk.n_steps)
    return alpha


# What ``_look_and_record`` did with a step.
_NOT_RECORDED, _RECORDED, _ENDED = 0, 1, 2


def _look_and_record(lk, s, row, t_s, phase, ejector_lbf, exact_look, o):
    """One coupled step's look, for ``free_run`` and ``stroke_run``: both FDMs' state read into
    record row ``row`` (it counts only once recorded), the relative state into ``o``, the
    clearance monitor's travel and the look its sphere bounds settle (``s``), then the row
    recorded at ``t_s`` s. A look that needs an exact query is ``exact_look(t_s, o)``'s; without
    one the step is left unrecorded, the monitor as it was (the caller's step moves it itself).
    Returns _NOT_RECORDED, _RECORDED, or _ENDED (recorded; the exact look found a contact)."""
    at = row + _RD
    _read_at(lk, at)
    _relative_at(lk._rec, at, lk.c0, lk.c1, lk.c2, o)
    ended = False
    before_ft = s.unchecked_ft
    if moved(s, o.v_mag_fps, o.w_mag_rad_s, lk.dt_s):
        if not look_begin(s, o.d0, o.d1, o.d2, None):
            if exact_look is None:
                s.unchecked_ft = before_ft
                return _NOT_RECORDED
            ended = exact_look(t_s, o)
    _record_row(lk, row, t_s, phase, ejector_lbf)
    return _ENDED if ended else _RECORDED


class FreeRunEnd:
    """Where ``free_run`` stopped: the first step k it did not fly, the separation time (s; None
    if the store has not separated), the aircraft's alpha at the last step flown (deg), and
    whether the release ended at step k (``ended``: its exact look found a contact; the step is
    recorded, not flown on)."""

    def __init__(self, k, separation_time_s, alpha_prev_deg, ended=False):
        self.k = k
        self.separation_time_s = separation_time_s
        self.alpha_prev_deg = alpha_prev_deg
        self.ended = ended


def free_run(lk, s, k, alpha_prev_deg, separation_time_s, phase, ejector_lbf, exact_look=None):
    """The coupled free-flight steps from step k while k < n_steps: read, relative state, the
    clearance monitor's travel and the looks its sphere bounds settle (``s``, its LookState),
    record, separation, grid inputs, both FDM steps. A look that needs an exact (FCL) query is
    the caller's ``exact_look(t_s, o)`` (o: the step's Relative), which makes the whole look
    (its queries, then ``look_end``) and returns whether the release ends at this step (a
    contact): then the step is recorded and the run stops there. Without one, the run stops
    before such a step (that step is then the caller's, with the monitor as it was before it).
    Stops at n_steps too."""
    o = Relative()
    n = lk.n_steps
    dt = lk.dt_s
    sep = separation_time_s
    ended = False
    while k < n:
        t = k * dt
        row = _next_row(lk)
        looked = _look_and_record(lk, s, row, t, phase, ejector_lbf, exact_look, o)
        if looked == _NOT_RECORDED:
            break
        if sep is None and separated(lk, o):
            sep = t
        ended = looked == _ENDED
        if ended:
            break
        at = row + _RD
        alpha_prev_deg = _advance(lk, k, lk._rec[at + _ALPHA], lk._rec[at + _MACH], o, alpha_prev_deg)
        k += 1
    return FreeRunEnd(k, sep, alpha_prev_deg, ended)


# -- the ejector stroke's plain-float pieces -------------------------------------------------

def foot_travel(d, c_to_b9, w_rel_b, arm_b, s_cg, sd_cg):
    """One foot's travel and rate along the rack axis d (carrier axes) from the CG's: the arm's
    displacement (B^T - I) arm and its velocity B^T (w x arm) along d, where B = c_to_b9
    (row-major carrier-to-store matrix)."""
    m = c_to_b9
    w0 = w_rel_b[0]
    w1 = w_rel_b[1]
    w2 = w_rel_b[2]
    a0 = arm_b[0]
    a1 = arm_b[1]
    a2 = arm_b[2]
    u0 = (m[0] - 1.0) * a0 + m[3] * a1 + m[6] * a2
    u1 = m[1] * a0 + (m[4] - 1.0) * a1 + m[7] * a2
    u2 = m[2] * a0 + m[5] * a1 + (m[8] - 1.0) * a2
    x0 = w1 * a2 - w2 * a1
    x1 = w2 * a0 - w0 * a2
    x2 = w0 * a1 - w1 * a0
    y0 = m[0] * x0 + m[3] * x1 + m[6] * x2
    y1 = m[1] * x0 + m[4] * x1 + m[7] * x2
    y2 = m[2] * x0 + m[5] * x1 + m[8] * x2
    return s_cg + (d[0] * u0 + d[1] * u1 + d[2] * u2), sd_cg + (d[0] * y0 + d[1] * y1 + d[2] * y2)


def predicted_into(m, w0, w1, w2, tau_s, out):
    """The carrier-to-store matrix ``m`` (a Mat3) after tau (s) at constant relative rate (w0,
    w1, w2) (store axes, rad/s), by Rodrigues' formula, into ``out`` (a Mat3)."""
    m0 = m.m0
    m1 = m.m1
    m2 = m.m2
    m3 = m.m3
    m4 = m.m4
    m5 = m.m5
    m6 = m.m6
    m7 = m.m7
    m8 = m.m8
    n = sqrt(w0 * w0 + w1 * w1 + w2 * w2)
    angle = n * tau_s
    if abs(angle) < 1e-12:  # either way in time: the cut-off pose is predicted backwards
        out.m0 = m0
        out.m1 = m1
        out.m2 = m2
        out.m3 = m3
        out.m4 = m4
        out.m5 = m5
        out.m6 = m6
        out.m7 = m7
        out.m8 = m8
        return
    k0 = w0 / n
    k1 = w1 / n
    k2 = w2 / n
    sa = sin(angle)
    ca = 1.0 - cos(angle)
    # R = (I - sin K) + (1 - cos) K K with K = skew(k) (kx, row-major); then R m.
    kx0 = 0.0
    kx1 = -k2
    kx2 = k1
    kx3 = k2
    kx4 = 0.0
    kx5 = -k0
    kx6 = -k1
    kx7 = k0
    kx8 = 0.0
    r0 = (1.0 - sa * kx0) + ca * (kx0 * kx0 + kx1 * kx3 + kx2 * kx6)
    r1 = (0.0 - sa * kx1) + ca * (kx0 * kx1 + kx1 * kx4 + kx2 * kx7)
    r2 = (0.0 - sa * kx2) + ca * (kx0 * kx2 + kx1 * kx5 + kx2 * kx8)
    r3 = (0.0 - sa * kx3) + ca * (kx3 * kx0 + kx4 * kx3 + kx5 * kx6)
    r4 = (1.0 - sa * kx4) + ca * (kx3 * kx1 + kx4 * kx4 + kx5 * kx7)
    r5 = (0.0 - sa * kx5) + ca * (kx3 * kx2 + kx4 * kx5 + kx5 * kx8)
    r6 = (0.0 - sa * kx6) + ca * (kx6 * kx0 + kx7 * kx3 + kx8 * kx6)
    r7 = (0.0 - sa * kx7) + ca * (kx6 * kx1 + kx7 * kx4 + kx8 * kx7)
    r8 = (1.0 - sa * kx8) + ca * (kx6 * kx2 + kx7 * kx5 + kx8 * kx8)
    out.m0 = r0 * m0 + r1 * m3 + r2 * m6
    out.m1 = r0 * m1 + r1 * m4 + r2 * m7
    out.m2 = r0 * m2 + r1 * m5 + r2 * m8
    out.m3 = r3 * m0 + r4 * m3 + r5 * m6
    out.m4 = r3 * m1 + r4 * m4 + r5 * m7
    out.m5 = r3 * m2 + r4 * m5 + r5 * m8
    out.m6 = r6 * m0 + r7 * m3 + r8 * m6
    out.m7 = r6 * m1 + r7 * m4 + r8 * m7
    out.m8 = r6 * m2 + r7 * m5 + r8 * m8


def mat3_of(m9):
    """A Mat3 of a row-major 9-sequence."""
    m = Mat3()
    m.m0 = m9[0]
    m.m1 = m9[1]
    m.m2 = m9[2]
    m.m3 = m9[3]
    m.m4 = m9[4]
    m.m5 = m9[5]
    m.m6 = m9[6]
    m.m7 = m9[7]
    m.m8 = m9[8]
    return m


def predicted_c_to_b9(c_to_b9, w_rel_b, tau_s):
    """``predicted_into`` of a row-major 9-sequence, as a 9-tuple."""
    out = Mat3()
    predicted_into(mat3_of(c_to_b9), w_rel_b[0], w_rel_b[1], w_rel_b[2], tau_s, out)
    return out.tuple9()


def rack_direction_b(c_to_b9, w_rel_b, tau_s, d):
    """The rack axis d (carrier axes) in store axes after tau (s) at constant relative rate."""
    m = predicted_c_to_b9(c_to_b9, w_rel_b, tau_s)
    return (m[0] * d[0] + m[1] * d[1] + m[2] * d[2], m[3] * d[0] + m[4] * d[1] + m[5] * d[2],
            m[6] * d[0] + m[7] * d[1] + m[8] * d[2])


def quadratic_roots(a, b, c):
    """Real roots of a x^2 + b x + c (a linear equation when |a| <= 1e-12, as the travel's
    acceleration then carries no information), in closed form: the root of larger magnitude
    from q = -(b + sign(b) sqrt(b^2 - 4ac)) / 2 and the other as c / q, which avoids the
    cancellation of the schoolbook formula (Press et al., Numerical Recipes, sec. 5.6)."""
    if abs(a) <= 1e-12:
        return (-c / b,) if b != 0 else ()
    disc = b * b - 4.0 * a * c
    if disc < 0.0:
        return ()
    q = -0.5 * (b + copysign(sqrt(disc), b))
    if q == 0.0:  # b = 0 and c = 0: the double root 0
        return (0.0, 0.0)
    return (q / a, c / q)


def travel_at(t0_s, travel_ft, rate_fps, accel_fps2, t_s):
    """The travel (ft) predicted at t_s from its value, rate and acceleration at t0_s."""
    tau = t_s - t0_s
    return travel_ft + rate_fps * tau + 0.5 * accel_fps2 * (tau * tau)


def cut_time(t0_s, travel_ft, rate_fps, accel_fps2, stroke_ft, low_ft, t_a, t_b):
    """The first instant in [t_a, t_b] at which the travel predicted about t0_s has left
    [low_ft, stroke_ft) (low_ft -inf for a foot that pushes); NaN while it stays within."""
    s_a = travel_at(t0_s, travel_ft, rate_fps, accel_fps2, t_a)
    s_b = travel_at(t0_s, travel_ft, rate_fps, accel_fps2, t_b)
    if s_a >= stroke_ft or s_a < low_ft:
        return t_a
    if low_ft <= s_b < stroke_ft:
        return float("nan")
    # Solve s(t) = stroke (or = low) for the quadratic about t0; the first root in [t_a, t_b].
    a = 0.5 * accel_fps2
    found = False
    best = 0.0
    for j in range(2 if low_ft > -inf else 1):
        bound = stroke_ft if j == 0 else low_ft
        for tau in quadratic_roots(a, rate_fps, travel_ft - bound):
            t = tau + t0_s
            if t_a - 1e-12 <= t <= t_b + 1e-12 and (not found or t < best):  # Python's min
                best = t
                found = True
    if not found:
        return t_b
    if t_a > best:  # min(max(best, t_a), t_b)
        best = t_a
    if t_b < best:
        best = t_b
    return best


def is_nan(v):
    """Whether v is NaN (``cut_time``'s "no cut")."""
    return isnan(v)


# -- the ejector stroke ----------------------------------------------------------------------

_STROKE = PHASES["stroke"]
_FREE = PHASES["free"]
PROFILE_KINDS = {None: 0, "time": 1, "travel": 2}  # Ejection.profile_kind: none, against time, against travel


class Sampler:
    """storesep.release.ejector.NodeSampler's rule for n feet: the force samples JSBSim's rate
    integrator needs for the interval averages asked (ab2: Adams-Bashforth 2, else rectangular
    Euler). samples_lbf: the last samples (lbf); off: the feet whose last sample is written;
    started: a sample has been written (the integrator's first step is rectangular Euler)."""

    def __init__(self, ab2, n_feet):
        self.ab2 = bool(ab2)
        self.started = False
        self.samples_lbf = [0.0] * n_feet
        self.off = [False] * n_feet


def sample(sm, avg_lbf, last):
    """The samples (``sm.samples_lbf``, in place) for the interval averages avg_lbf (lbf, a list
    a foot); last[i]: foot i lets go within the interval (no force after it)."""
    out = sm.samples_lbf
    off = sm.off
    for i in range(len(out)):
        a = avg_lbf[i]
        let_go = last[i]
        if not sm.ab2:
            x = a
        elif not sm.started:
            x = 2.0 * a if let_go else a
        elif let_go:
            x = a + 0.5 * out[i]
        else:
            x = (a + 0.5 * out[i]) / 1.5
        out[i] = 0.0 if off[i] else x
        off[i] = off[i] or let_go
    sm.started = True


class Ejection:
    """One ejector set's stroke (built by storesep.release.ejector.Ejectors): the rack axis
    (d0, d1, d2; carrier axes, unit), the stroke (ft), and per foot its arm from the store CG
    (``arms_b_ft``, 3 a foot, store axes, ft), its force (``rated_lbf``, lbf) and the travel
    below which its stroke is over (``low_ft``, ft; -inf for a foot that pushes); by_foot: the
    cut-off by each foot's own travel, else by the CG's. A force profile (profile_kind 1: against
    time since release, s; 2: against travel, ft; 0: none, the rated forces) is linear between
    the abscissae ``profile_x`` and zero beyond the last (``profile_lbf``: each foot's forces
    there, foot after foot), integrated by the Gauss-Legendre rule ``gauss_x``, ``gauss_w``.

    The state: the last travel (t_s; per foot travel_ft, rate_fps, accel_fps2) and each foot's
    cut time (``cut_time_s``, s since release; NaN until it lets go; ``cut_order``: the feet in
    the order they let go)."""

    def __init__(self, stroke_ft, rack_axis_c, arms_b_ft, rated_lbf, low_ft, by_foot, profile_kind=0, profile_x=(),
                 profile_lbf=(), gauss_x=(), gauss_w=()):
        n = len(rated_lbf)
        if len(arms_b_ft) != 3 * n or len(low_ft) != n or len(profile_lbf) != n * len(profile_x):
            raise ValueError(f"Ejection: 3 arm values, a low travel and a profile column a foot, for {n} feet")
        self.n_feet = n
        self.stroke_ft = float(stroke_ft)
        self.d0 = float(rack_axis_c[0])
        self.d1 = float(rack_axis_c[1])
        self.d2 = float(rack_axis_c[2])
        self.arms_b_ft = [float(v) for v in arms_b_ft]
        self.rated_lbf = [float(v) for v in rated_lbf]
        self.low_ft = [float(v) for v in low_ft]
        self.by_foot = bool(by_foot)
        self.profile_kind = profile_kind
        self.profile_x = [float(v) for v in profile_x]
        self.profile_lbf = [float(v) for v in profile_lbf]
        self.gauss_x = [float(v) for v in gauss_x]
        self.gauss_w = [float(v) for v in gauss_w]
        self.t_s = 0.0
        self.travel_ft = [0.0] * n
        self.rate_fps = [0.0] * n
        self.accel_fps2 = [0.0] * n
        self.cut_time_s = [float("nan")] * n
        self.cut_order = []


def ejection_begin(e, accel0_fps2):
    """The state at release (t = 0): no travel, no rate, and the acceleration estimated before
    any step has been flown (ft/s^2)."""
    e.t_s = 0.0
    for i in range(e.n_feet):
        e.travel_ft[i] = 0.0
        e.rate_fps[i] = 0.0
        e.accel_fps2[i] = accel0_fps2


def travel(e, t_s, o):
    """The travel of each foot (or of the CG) along the rack axis at t_s from the relative state
    ``o`` (a Relative: r_rel, v_rel in carrier axes, a_to_s the carrier-to-store matrix, w_rel):
    the new state. Acceleration: the rate's change since the last state (that state's at a
    repeated time)."""
    s_cg = e.d0 * o.r0 + e.d1 * o.r1 + e.d2 * o.r2
    sd_cg = e.d0 * o.v0 + e.d1 * o.v1 + e.d2 * o.v2
    later = t_s > e.t_s
    for i in range(e.n_feet):
        s = s_cg
        sd = sd_cg
        if e.by_foot:
            s, sd = foot_travel((e.d0, e.d1, e.d2), o.a_to_s.tuple9(), (o.w0, o.w1, o.w2),
                                (e.arms_b_ft[3 * i], e.arms_b_ft[3 * i + 1], e.arms_b_ft[3 * i + 2]), s_cg, sd_cg)
        if later:
            e.accel_fps2[i] = (sd - e.rate_fps[i]) / (t_s - e.t_s)
        e.travel_ft[i] = s
        e.rate_fps[i] = sd
    e.t_s = t_s


def _interp(x, xp, fp, at):
    """numpy.interp(x, xp, fp[at:at + len(xp)], right=0.0), operation for operation."""
    n = len(xp)
    if isnan(x):
        return x
    if x < xp[0]:
        return fp[at]
    if x > xp[n - 1]:
        return 0.0
    if x == xp[n - 1]:
        return fp[at + n - 1]
    lo = 0
    hi = n - 1
    while hi - lo > 1:  # xp[lo] <= x < xp[hi]
        mid = (lo + hi) // 2
        if x < xp[mid]:
            hi = mid
        else:
            lo = mid
    if xp[lo] == x:
        return fp[at + lo]
    slope = (fp[at + lo + 1] - fp[at + lo]) / (xp[lo + 1] - xp[lo])
    v = slope * (x - xp[lo]) + fp[at + lo]
    if isnan(v):  # numpy's fallbacks: from the other end, then the flat segment
        v = slope * (x - xp[lo + 1]) + fp[at + lo + 1]
        if isnan(v) and fp[at + lo] == fp[at + lo + 1]:
            v = fp[at + lo]
    return v


def impulse(e, i, t_a, t_b):
    """Foot i's impulse over [t_a, t_b] (lbf s): its rated force's, or its profile's by the
    Gauss-Legendre rule (travel predicted from the state)."""
    if e.profile_kind == 0:
        return e.rated_lbf[i] * (t_b - t_a)
    half = 0.5 * (t_b - t_a)
    mid = 0.5 * (t_a + t_b)
    gx = e.gauss_x
    gw = e.gauss_w
    at = i * len(e.profile_x)
    total = 0.0
    for j in range(len(gx)):
        t = half * gx[j] + mid
        x = t if e.profile_kind == 1 else travel_at(e.t_s, e.travel_ft[i], e.rate_fps[i], e.accel_fps2[i], t)
        total += gw[j] * _interp(x, e.profile_x, e.profile_lbf, at)
    return half * total


def interval_forces(e, t_a, t_b, avg_lbf, last):
    """Each foot's average force over [t_a, t_b] (avg_lbf, lbf, in place), exact in impulse up to
    its cut-off, and whether it lets go within the interval (last, in place): the first instant
    at which the predicted travel has left [low_ft, stroke_ft) (``cut_time``) is its cut time."""
    for i in range(e.n_feet):
        avg_lbf[i] = 0.0
        last[i] = False
        if not isnan(e.cut_time_s[i]) or t_b <= t_a:
            continue
        t_end = cut_time(e.t_s, e.travel_ft[i], e.rate_fps[i], e.accel_fps2[i], e.stroke_ft, e.low_ft[i], t_a, t_b)
        if isnan(t_end):
            t_end = t_b
        else:
            e.cut_time_s[i] = t_end
            e.cut_order.append(i)
            last[i] = True
        if t_end <= t_a:
            continue
        avg_lbf[i] = impulse(e, i, t_a, t_end) / (t_b - t_a)


class Recoil:
    """The ejectors' reaction on the carrier (the aircraft): one external force at the
    force-weighted centre of the feet's carriage positions (``feet_in``, 3 a foot, structural
    frame, in; ``mean_in``: their mean, where no force pushes), with its own ``sampler`` (the
    aircraft's rate integrator). Setters: its magnitude (lbf) and location (x, y, z, in)."""

    def __init__(self, sampler, feet_in, mean_in, setters):
        if len(feet_in) != 3 * len(sampler.samples_lbf) or len(mean_in) != 3 or len(setters) != 4:
            raise ValueError("Recoil: 3 values a foot, a mean of 3 and 4 setters")
        self.sampler = sampler
        self.feet_in = [float(v) for v in feet_in]
        self.mean_in = [float(v) for v in mean_in]
        self.set_magnitude = setters[0]
        self.set_x_in = setters[1]
        self.set_y_in = setters[2]
        self.set_z_in = setters[3]


def recoil_write(rc, avg_lbf, last):
    """The reaction's samples for the interval averages (lbf) and its magnitude and location."""
    sample(rc.sampler, avg_lbf, last)
    f = rc.sampler.samples_lbf
    feet = rc.feet_in
    total = 0.0
    for i in range(len(f)):
        total += f[i]
    if total != 0.0:  # foot by foot, in order
        x = 0.0
        y = 0.0
        z = 0.0
        for i in range(len(f)):
            x += f[i] * feet[3 * i]
            y += f[i] * feet[3 * i + 1]
            z += f[i] * feet[3 * i + 2]
        x = x / total
        y = y / total
        z = z / total
    else:
        x = rc.mean_in[0]
        y = rc.mean_in[1]
        z = rc.mean_in[2]
    rc.set_magnitude(total)
    rc.set_x_in(x)
    rc.set_y_in(y)
    rc.set_z_in(z)


class Stroke:
    """The ejectors driven one step ahead (storesep.release.ejector.EjectorDriver builds it):
    each step, the force of the interval after the next one, as samples for the store's rate
    integrator (``sampler``), along the rack axis predicted to the interval's middle, and the
    reaction on the carrier (``recoil``, or None).

    ejection: the ejector set's stroke; dt_s: the step (s); setters: each foot's force magnitude
    (lbf) and direction (x, y, z, store axes), 4 a foot; force_getters: what JSBSim applied
    (the store's external force x, y, z and the aircraft's y, z, body axes, lbf), read for
    ``applied`` (none where nothing is recorded); avg_lbf, last: the last interval's averages
    and let-goes. The stroke's record: ejector_lbf, the forces applied over the step being flown
    (its record row's); forces_until_k, the step before which the applied forces are recorded;
    applied, one (t_s, store force ECEF, aircraft force ECEF) a step so recorded (lbf)."""

    def __init__(self, ejection, dt_s, sampler, setters, force_getters):
        n = ejection.n_feet
        if len(sampler.samples_lbf) != n or len(setters) != 4 * n or len(force_getters) not in (0, 5):
            raise ValueError(f"Stroke: a sampler for {n} feet, 4 setters a foot and 5 force getters (or none)")
        self.ejection = ejection
        self.dt_s = float(dt_s)
        self.sampler = sampler
        self.setters = list(setters)
        self.force_getters = list(force_getters)
        self.recoil = None
        self.avg_lbf = [0.0] * n
        self.last = [False] * n
        self.ejector_lbf = (0.0,) * n
        self.forces_until_k = 1
        self.applied = []


def write_forces(st, b0, b1, b2):
    """The samples into the store's model: each foot's magnitude and the direction (store axes)."""
    f = st.sampler.samples_lbf
    setters = st.setters
    for i in range(len(f)):
        setters[4 * i](f[i])
        setters[4 * i + 1](b0)
        setters[4 * i + 2](b1)
        setters[4 * i + 3](b2)


def stroke_begin(st, accel0_fps2):
    """The release instant: the first interval's force ([0, dt]) written along the rack axis
    (before the store's run_ic); the first step's record gets its averages."""
    e = st.ejection
    ejection_begin(e, accel0_fps2)
    interval_forces(e, 0.0, st.dt_s, st.avg_lbf, st.last)
    sample(st.sampler, st.avg_lbf, st.last)
    write_forces(st, e.d0, e.d1, e.d2)
    st.ejector_lbf = tuple(st.avg_lbf)


def recoil_begin(st, rc):
    """The reaction on the carrier from now on, the first interval's written."""
    st.recoil = rc
    recoil_write(rc, st.avg_lbf, st.last)


def finished(st):
    """Every foot has let go and the zero force after its last sample is written."""
    sm = st.sampler
    for i in range(len(sm.off)):
        if not sm.off[i] or sm.samples_lbf[i] != 0.0:
            return False
    return True


def push(st, t_s, o):
    """At t_s (``o``: the store's relative state now, a Relative): the force of [t + dt, t + 2 dt]
    written, and the reaction's. Returns whether the stroke is now over (``finished``)."""
    e = st.ejection
    dt = st.dt_s
    travel(e, t_s, o)
    interval_forces(e, t_s + dt, t_s + 2.0 * dt, st.avg_lbf, st.last)
    sample(st.sampler, st.avg_lbf, st.last)
    m = Mat3()
    predicted_into(o.a_to_s, o.w0, o.w1, o.w2, 1.5 * dt, m)
    write_forces(st, m.m0 * e.d0 + m.m1 * e.d1 + m.m2 * e.d2, m.m3 * e.d0 + m.m4 * e.d1 + m.m5 * e.d2,
                 m.m6 * e.d0 + m.m7 * e.d1 + m.m8 * e.d2)
    if st.recoil is not None:
        recoil_write(st.recoil, st.avg_lbf, st.last)
    return finished(st)


def stroke_step(st, k, t_s, o):
    """Step k's push (``push``) in the release: its samples become the forces the next step
    records, and the applied forces are recorded until three steps after it (the forces written
    now reach the reads a step later, and the sum over the samples, AB2, must include the zero
    samples after the last). Returns whether the stroke is now over."""
    st.forces_until_k = k + 4
    over = push(st, t_s, o)
    st.ejector_lbf = tuple(st.sampler.samples_lbf)
    return over


def record_applied(st, t_s, o):
    """What JSBSim applied this step, in ECEF (``o``: this step's relative state, its ECEF-to-body
    matrices), appended to ``applied``: for the impulse balance of the two bodies."""
    g = st.force_getters
    fx = g[0]()
    fy = g[1]()
    fz = g[2]()
    ay = g[3]()
    az = g[4]()
    s = o.ec_to_s
    a = o.ec_to_a
    st.applied.append((t_s, (s.m0 * fx + s.m3 * fy + s.m6 * fz, s.m1 * fx + s.m4 * fy + s.m7 * fz,
                             s.m2 * fx + s.m5 * fy + s.m8 * fz),
                       (a.m0 * 0.0 + a.m3 * ay + a.m6 * az, a.m1 * 0.0 + a.m4 * ay + a.m7 * az,
                        a.m2 * 0.0 + a.m5 * ay + a.m8 * az)))


class StrokeRunEnd:
    """Where ``stroke_run`` stopped: the first step k it did not fly, the separation time (s;
    None if the store has not separated), the aircraft's alpha at the last step flown (deg), the
    phase (record.PHASES), whether the last step flown ended the stroke (``over``) and whether
    the release ended at step k (``ended``, as ``FreeRunEnd``'s)."""

    def __init__(self, k, separation_time_s, alpha_prev_deg, phase, over, ended=False):
        self.k = k
        self.separation_time_s = separation_time_s
        self.alpha_prev_deg = alpha_prev_deg
        self.phase = phase
        self.over = over
        self.ended = ended


def stroke_run(lk, s, st, k, alpha_prev_deg, separation_time_s, phase, exact_look=None):
    """The coupled steps of the stroke, and those after it while the applied forces are recorded
    (``st.forces_until_k``), from step k while k < n_steps: as ``free_run``'s (its exact looks
    too), with the applied forces recorded (``record_applied``) and, in the stroke, the
    ejectors' push (``stroke_step``). Stops also after the step that ended the stroke (the own
    pylon counts from its cut-off: the caller's)."""
    o = Relative()
    n = lk.n_steps
    dt = lk.dt_s
    sep = separation_time_s
    over = False
    ended = False
    while k < n and (phase == _STROKE or k < st.forces_until_k):
        t = k * dt
        row = _next_row(lk)
        looked = _look_and_record(lk, s, row, t, phase, st.ejector_lbf, exact_look, o)
        if looked == _NOT_RECORDED:
            break
        if sep is None and separated(lk, o):
            sep = t
        ended = looked == _ENDED
        if ended:
            break
        at = row + _RD
        if k < st.forces_until_k:
            record_applied(st, t, o)
        if phase == _STROKE:
            over = stroke_step(st, k, t, o)
            if over:
                phase = _FREE
        alpha_prev_deg = _advance(lk, k, lk._rec[at + _ALPHA], lk._rec[at + _MACH], o, alpha_prev_deg)
        k += 1
        if over:
            break
    return StrokeRunEnd(k, sep, alpha_prev_deg, phase, over, ended)
