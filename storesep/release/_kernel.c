/* The coupler's per-step kinematics, compiled: the same algebra as storesep/release/kinematics.py, in the
 * same order of operations, so that both give bit-identical results (tests/unit/test_relative.py
 * asserts equality). Built with -ffp-contract=off: a fused multiply-add would round differently
 * from Python's floats.
 *
 * Why C: per step the coupler reads 32 JSBSim properties and forms the store's pose relative to
 * the aircraft; in Python that is ~7 us of a ~35 us coupled step, most of it interpreter
 * overhead on 3-vectors (benchmarks/coupled_step.py). The extension is optional: without a
 * compiler storesep falls back to kinematics.py.
 *
 *   read(getters)                   -> list of floats, each getter called with no arguments
 *   relative_state28(x, carriage_a) -> as kinematics.relative_state28
 *   free_run(free, k, alpha_prev, separated, budget) -> the coupler's free-flight steps, see below
 *   ejector_step(...)               -> the stroke step's ejector forces (ejector.EjectorDriver.step)
 *
 * free_run goes one step further than the kinematics: it is the coupler's step (phases.py) for
 * the steps where nothing but the kinematics, recording and grid inputs happens (most of a
 * release), run without returning to the interpreter. phases.py keeps the same step in Python
 * for every other step and as the fallback; tests/integration/test_release_kernel.py flies
 * releases both ways and asserts identical histories.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>
#include <string.h>

/* The layouts of storesep/release/record.py (what a step reads, the grid inputs it writes, the
 * row it records); tests/unit/test_record_layout.py checks this block against the Python table
 * (`python -m storesep.release.record` prints it). */
/* record.py layouts: begin */
#define BODY_POS_ECEF_FT 0
#define BODY_POS_ECEF_FT_N 3
#define BODY_UVW_FPS 3
#define BODY_UVW_FPS_N 3
#define BODY_PQR_RAD_S 6
#define BODY_PQR_RAD_S_N 3
#define BODY_ORIENT 9
#define BODY_ORIENT_N 5
#define BODY_SIZE 14
#define READ_AC 0
#define READ_AC_N 14
#define READ_ST 14
#define READ_ST_N 14
#define READ_AC_ALPHA_DEG 28
#define READ_AC_NZ 29
#define READ_AC_MACH 30
#define READ_GRID_OUTSIDE 31
#define READ_SIZE 32
#define GRID_X_FT 0
#define GRID_Y_FT 1
#define GRID_Z_FT 2
#define GRID_AOA_DEG 3
#define GRID_MACH 4
#define GRID_SIZE 5
#define RECORD_T_S 0
#define RECORD_PHASE 1
#define RECORD_READ 2
#define RECORD_READ_N 32
#define RECORD_EJECTOR_LBF 34
#define RECORD_EJECTOR_LBF_N 2
#define RECORD_SIZE 36
/* record.py layouts: end */

static PyObject *
kernel_read(PyObject *self, PyObject *getters)
{
    PyObject *seq = PySequence_Fast(getters, "read: getters must be a sequence");
    if (seq == NULL)
        return NULL;
    Py_ssize_t n = PySequence_Fast_GET_SIZE(seq);
    PyObject **items = PySequence_Fast_ITEMS(seq);
    PyObject *out = PyList_New(n);
    if (out == NULL) {
        Py_DECREF(seq);
        return NULL;
    }
    for (Py_ssize_t i = 0; i < n; i++) {
        PyObject *v = PyObject_CallNoArgs(items[i]);
        if (v == NULL) {
            Py_DECREF(out);
            Py_DECREF(seq);
            return NULL;
        }
        PyList_SET_ITEM(out, i, v); /* steals the reference */
    }
    Py_DECREF(seq);
    return out;
}

/* JSBSim's Tec2b as a row-major 9-array (kinematics.ecef_to_body9) from a body's orientation:
 * geodetic latitude, longitude, local Euler phi, theta, psi (rad), record.ORIENT order. */
static void
ecef_to_body9(const double *orient, double *r)
{
    double lat = orient[0], lon = orient[1], phi = orient[2], theta = orient[3], psi = orient[4];
    double sl = sin(lat), cl = cos(lat), so = sin(lon), co = cos(lon);
    double l00 = -sl * co, l01 = -sl * so, l02 = cl;
    double l10 = -so, l11 = co;
    double l20 = -cl * co, l21 = -cl * so, l22 = -sl;
    double cps = cos(psi), sps = sin(psi), cth = cos(theta), sth = sin(theta), cph = cos(phi), sph = sin(phi);
    double b00 = cth * cps, b01 = cth * sps, b02 = -sth;
    double b10 = sph * sth * cps - cph * sps, b11 = sph * sth * sps + cph * cps, b12 = sph * cth;
    double b20 = cph * sth * cps + sph * sps, b21 = cph * sth * sps - sph * cps, b22 = cph * cth;
    r[0] = b00 * l00 + b01 * l10 + b02 * l20;
    r[1] = b00 * l01 + b01 * l11 + b02 * l21;
    r[2] = b00 * l02 + b02 * l22;
    r[3] = b10 * l00 + b11 * l10 + b12 * l20;
    r[4] = b10 * l01 + b11 * l11 + b12 * l21;
    r[5] = b10 * l02 + b12 * l22;
    r[6] = b20 * l00 + b21 * l10 + b22 * l20;
    r[7] = b20 * l01 + b21 * l11 + b22 * l21;
    r[8] = b20 * l02 + b22 * l22;
}

/* Fills out[0..n) with the floats of a sequence; -1 with an exception on error. */
static int
floats_of(PyObject *obj, double *out, Py_ssize_t n, const char *what)
{
    PyObject *seq = PySequence_Fast(obj, what);
    if (seq == NULL)
        return -1;
    if (PySequence_Fast_GET_SIZE(seq) < n) {
        PyErr_Format(PyExc_ValueError, "%s: need %zd values, got %zd", what, n, PySequence_Fast_GET_SIZE(seq));
        Py_DECREF(seq);
        return -1;
    }
    PyObject **items = PySequence_Fast_ITEMS(seq);
    for (Py_ssize_t i = 0; i < n; i++) {
        out[i] = PyFloat_AsDouble(items[i]);
        if (out[i] == -1.0 && PyErr_Occurred()) {
            Py_DECREF(seq);
            return -1;
        }
    }
    Py_DECREF(seq);
    return 0;
}

/* The store's state relative to the aircraft (kinematics.relative_state): aircraft CG to store
 * CG in aircraft body axes (ft), the same less the carriage point (ft), aircraft-to-store matrix,
 * d/dt of r_rel in aircraft axes (ft/s), store rate relative to the aircraft in store axes
 * (rad/s), and their magnitudes. */
struct rel {
    double d_a[3], r_rel[3], a_to_s[9], v_rel[3], w_rel[3], v_mag, w_mag;
};

/* The relative state of x (record.READ: the aircraft's raw state, then the store's). */
static void
relative(const double *x, const double *cb, struct rel *o)
{
    double a[9], s[9], *m = o->a_to_s;
    const double *xa = x + READ_AC, *xs = x + READ_ST;
    const double *pos_a = xa + BODY_POS_ECEF_FT, *pos_s = xs + BODY_POS_ECEF_FT;
    const double *uvw_a = xa + BODY_UVW_FPS, *uvw_s = xs + BODY_UVW_FPS;
    const double *pqr_a = xa + BODY_PQR_RAD_S, *pqr_s = xs + BODY_PQR_RAD_S;
    ecef_to_body9(xa + BODY_ORIENT, a);
    ecef_to_body9(xs + BODY_ORIENT, s);
    double dx = pos_s[0] - pos_a[0], dy = pos_s[1] - pos_a[1], dz = pos_s[2] - pos_a[2];
    double d0 = a[0] * dx + a[1] * dy + a[2] * dz;
    double d1 = a[3] * dx + a[4] * dy + a[5] * dz;
    double d2 = a[6] * dx + a[7] * dy + a[8] * dz;
    /* a_to_s = S A^T: element (i, j) is row i of S dotted with row j of A. */
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            m[3 * i + j] = s[3 * i] * a[3 * j] + s[3 * i + 1] * a[3 * j + 1] + s[3 * i + 2] * a[3 * j + 2];
    double us = uvw_s[0], vs = uvw_s[1], ws = uvw_s[2];
    double pa = pqr_a[0], qa = pqr_a[1], ra = pqr_a[2];
    double v0 = us * m[0] + vs * m[3] + ws * m[6] - uvw_a[0] - (qa * d2 - ra * d1);
    double v1 = us * m[1] + vs * m[4] + ws * m[7] - uvw_a[1] - (ra * d0 - pa * d2);
    double v2 = us * m[2] + vs * m[5] + ws * m[8] - uvw_a[2] - (pa * d1 - qa * d0);
    double w0 = pqr_s[0] - (m[0] * pa + m[1] * qa + m[2] * ra);
    double w1 = pqr_s[1] - (m[3] * pa + m[4] * qa + m[5] * ra);
    double w2 = pqr_s[2] - (m[6] * pa + m[7] * qa + m[8] * ra);
    o->d_a[0] = d0, o->d_a[1] = d1, o->d_a[2] = d2;
    o->r_rel[0] = d0 - cb[0], o->r_rel[1] = d1 - cb[1], o->r_rel[2] = d2 - cb[2];
    o->v_rel[0] = v0, o->v_rel[1] = v1, o->v_rel[2] = v2;
    o->w_rel[0] = w0, o->w_rel[1] = w1, o->w_rel[2] = w2;
    o->v_mag = sqrt(v0 * v0 + v1 * v1 + v2 * v2);
    o->w_mag = sqrt(w0 * w0 + w1 * w1 + w2 * w2);
}

/* A tuple of n floats; NULL with an exception on error. */
static PyObject *
float_tuple(const double *v, int n)
{
    PyObject *t = PyTuple_New(n);
    if (t == NULL)
        return NULL;
    for (int i = 0; i < n; i++) {
        PyObject *f = PyFloat_FromDouble(v[i]);
        if (f == NULL) {
            Py_DECREF(t);
            return NULL;
        }
        PyTuple_SET_ITEM(t, i, f);
    }
    return t;
}

static PyObject *
kernel_relative_state28(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    double x[READ_ST + BODY_SIZE], cb[3];
    struct rel o;
    if (nargs != 2) {
        PyErr_SetString(PyExc_TypeError, "relative_state28(x, carriage_a) takes 2 arguments");
        return NULL;
    }
    if (floats_of(args[0], x, READ_ST + BODY_SIZE, "relative_state28: x") < 0 ||
        floats_of(args[1], cb, 3, "relative_state28: carriage_a") < 0)
        return NULL;
    relative(x, cb, &o);
    /* ((d_a), (r_rel), (a_to_s 9), (v_rel), (w_rel), (|v_rel|, |w_rel|)), built directly:
     * Py_BuildValue parses its format string on every call. */
    double mags[2] = {o.v_mag, o.w_mag};
    const double *groups[6] = {o.d_a, o.r_rel, o.a_to_s, o.v_rel, o.w_rel, mags};
    static const int sizes[6] = {3, 3, 9, 3, 3, 2};
    PyObject *res = PyTuple_New(6);
    if (res == NULL)
        return NULL;
    for (int g = 0; g < 6; g++) {
        PyObject *t = float_tuple(groups[g], sizes[g]);
        if (t == NULL) {
            Py_DECREF(res);
            return NULL;
        }
        PyTuple_SET_ITEM(res, g, t);
    }
    return res;
}

/* Calls f(value); -1 with an exception on error. */
static int
call_with_float(PyObject *f, double value)
{
    PyObject *v = PyFloat_FromDouble(value);
    if (v == NULL)
        return -1;
    PyObject *r = PyObject_CallOneArg(f, v);
    Py_DECREF(v);
    if (r == NULL)
        return -1;
    Py_DECREF(r);
    return 0;
}

static int
call_no_args(PyObject *f)
{
    PyObject *r = PyObject_CallNoArgs(f);
    if (r == NULL)
        return -1;
    Py_DECREF(r);
    return 0;
}

/* One record.RECORD row: t, the phase, what was read (the getters' own float objects), the
 * ejector forces; NULL with an exception on error. */
static PyObject *
record_row(double t, PyObject *phase, PyObject **read, PyObject **ejector_lbf)
{
    PyObject *row = PyTuple_New(RECORD_SIZE);
    if (row == NULL)
        return NULL;
    PyObject *tf = PyFloat_FromDouble(t);
    if (tf == NULL) {
        Py_DECREF(row);
        return NULL;
    }
    PyTuple_SET_ITEM(row, RECORD_T_S, tf);
    Py_INCREF(phase);
    PyTuple_SET_ITEM(row, RECORD_PHASE, phase);
    for (int i = 0; i < READ_SIZE; i++) {
        Py_INCREF(read[i]);
        PyTuple_SET_ITEM(row, RECORD_READ + i, read[i]);
    }
    for (int i = 0; i < RECORD_EJECTOR_LBF_N; i++) {
        Py_INCREF(ejector_lbf[i]);
        PyTuple_SET_ITEM(row, RECORD_EJECTOR_LBF + i, ejector_lbf[i]);
    }
    return row;
}

/* Reads every getter into read[] (new references) and x[]; -1 with an exception on error (and
 * no references left). */
static int
read_all(PyObject **g, PyObject **read, double *x)
{
    for (int i = 0; i < READ_SIZE; i++) {
        PyObject *v = PyObject_CallNoArgs(g[i]);
        x[i] = v == NULL ? -1.0 : PyFloat_AsDouble(v);
        if (v == NULL || (x[i] == -1.0 && PyErr_Occurred())) {
            Py_XDECREF(v);
            while (--i >= 0)
                Py_DECREF(read[i]);
            return -1;
        }
        read[i] = v;
    }
    return 0;
}

/* Borrows a C-contiguous buffer of n doubles from obj; -1 with an exception on error. */
static int
doubles_of(PyObject *obj, Py_buffer *view, Py_ssize_t n, const char *what)
{
    if (PyObject_GetBuffer(obj, view, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT) < 0)
        return -1;
    if (view->itemsize != 8 || view->format == NULL || strcmp(view->format, "d") != 0 || view->len < n * 8) {
        PyErr_Format(PyExc_ValueError, "%s: need %zd contiguous float64 values", what, n);
        PyBuffer_Release(view);
        return -1;
    }
    return 0;
}

/* The sphere bound of one part (Clearance.sphere_bounds): the store CG r's distance to the part's
 * box less the store's radius; row: (rotation 9, centre 3, half extents 3), aircraft body axes. */
static double
sphere_bound(const double *row, const double *r, double store_r)
{
    const double *rot = row, *c = row + 9, *h = row + 12;
    double rel[3] = {r[0] - c[0], r[1] - c[1], r[2] - c[2]}, e[3];
    for (int i = 0; i < 3; i++) {
        /* numpy: |einsum("nij,nj->ni")| - h, then maximum(., 0) (NaN stays NaN). numpy's einsum
         * sums the three products as (p0 + p2) + p1 (measured; the unit test checks it). */
        double local = fabs((rot[3 * i] * rel[0] + rot[3 * i + 2] * rel[2]) + rot[3 * i + 1] * rel[1]) - h[i];
        e[i] = local < 0.0 ? 0.0 : local;
    }
    return sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]) - store_r;
}

/* The clearance monitor's state for its far looks (ClearanceMonitor.far_look_state): its expiry
 * list (changed in place), which parts are skipped, the packed part boxes, the store's radius,
 * the cumulative travel at the last look and the threshold max(minimum so far, 0) (ft). */
struct look {
    PyObject *expiry;
    Py_buffer boxes;
    Py_ssize_t n;
    double store_r, travel_total, threshold;
    double *e, *scratch;
    char *skipped;
};

/* Takes the state apart; -1 with an exception on error (nothing to release then). */
static int
look_open(PyObject *state, struct look *L)
{
    PyObject *expiry, *skipped, *boxes;
    if (!PyArg_ParseTuple(state, "O!O!Onddd:far_look_state", &PyList_Type, &expiry, &PyList_Type, &skipped, &boxes,
                          &L->n, &L->store_r, &L->threshold, &L->travel_total))
        return -1;
    if (PyList_GET_SIZE(expiry) != L->n || PyList_GET_SIZE(skipped) != L->n) {
        PyErr_SetString(PyExc_ValueError, "far_look_state: expiry and skipped need one item per part");
        return -1;
    }
    if (doubles_of(boxes, &L->boxes, 15 * L->n, "far_look_state: boxes") < 0)
        return -1;
    L->e = PyMem_Malloc(sizeof(double) * 2 * (L->n + 1));
    L->skipped = PyMem_Malloc(L->n + 1);
    if (L->e == NULL || L->skipped == NULL)
        goto fail;
    L->scratch = L->e + L->n + 1;
    L->expiry = expiry;
    for (Py_ssize_t i = 0; i < L->n; i++) {
        L->e[i] = PyFloat_AsDouble(PyList_GET_ITEM(expiry, i));
        int sk = PyObject_IsTrue(PyList_GET_ITEM(skipped, i));
        if ((L->e[i] == -1.0 && PyErr_Occurred()) || sk < 0)
            goto fail;
        L->skipped[i] = (char)sk;
    }
    return 0;
fail:
    if (!PyErr_Occurred())
        PyErr_NoMemory();
    PyMem_Free(L->e);
    PyMem_Free(L->skipped);
    PyBuffer_Release(&L->boxes);
    return -1;
}

static void
look_close(struct look *L)
{
    PyMem_Free(L->e);
    PyMem_Free(L->skipped);
    PyBuffer_Release(&L->boxes);
}

/* ClearanceMonitor.check at the store CG d_a, the travel since the last look travel_ft (this
 * step's included), where the sphere bounds settle every part whose bound has run out, i.e. no
 * exact (FCL) query is due: the same comparisons and floats as check. Returns 1 with the
 * monitor's expiry list, L->travel_total and *slack updated; 0 if an exact query is due (nothing
 * changed: check must look); -1 with an exception on error. */
static int
far_look(struct look *L, const double *d_a, double travel_ft, double *slack)
{
    const double *rows = L->boxes.buf;
    double *e = L->e, *nv = L->scratch;
    double travel = L->travel_total + travel_ft, threshold = L->threshold;
    double limit = travel + threshold, ahead = limit + travel_ft;
    for (Py_ssize_t i = 0; i < L->n; i++) {
        nv[i] = e[i];
        if (!(e[i] <= ahead) || L->skipped[i])
            continue;
        double b = sphere_bound(rows + 15 * i, d_a, L->store_r);
        if (b > threshold) {
            double later = b + travel;
            nv[i] = later > e[i] ? later : e[i]; /* Python's max(e, later) */
        } else if (e[i] <= limit) {
            return 0;
        }
    }
    int first = 1;
    double low = 0.0;
    for (Py_ssize_t i = 0; i < L->n; i++) {
        if (nv[i] != e[i]) {
            PyObject *f = PyFloat_FromDouble(nv[i]);
            if (f == NULL || PyList_SetItem(L->expiry, i, f) < 0)
                return -1;
            e[i] = nv[i];
        }
        if (!L->skipped[i] && (first || e[i] < low)) /* Python's min over the counted parts */
            low = e[i], first = 0;
    }
    *slack = first ? INFINITY : low - travel - threshold;
    L->travel_total = travel;
    return 1;
}

/* The coupler's free-flight steps (phases.py's step where no exact clearance query, ejector or
 * pylon event is due), from step k while k < n_steps: read, relative state, the monitor's travel
 * rule (ClearanceMonitor.skip_rule), record, separation, grid inputs, both FDM steps. Given the
 * monitor's far_look_state (optional last argument), a step where the monitor must look but the
 * sphere bounds settle every part is flown here too (far_look). Stops before the first step at
 * which the monitor must query FCL (or, without the state, look at all), or at n_steps; that step
 * is phases.py's to fly. `free` is a kinematics.FreeRun, taken apart here by position. */
static PyObject *
kernel_free_run(PyObject *self, PyObject *args)
{
    Py_ssize_t k, n_steps;
    double dt, margin, radius, travel, slack, sep2, alpha_prev, cb[3];
    int separated;
    PyObject *carriage_a, *getters, *setters, *runs, *rows, *phase, *ejector_lbf, *progress, *state = Py_None;
    struct look L;
    if (!PyArg_ParseTuple(args, "(ndOdOOOO!OOO)ndp(dddd)|O:free_run", &n_steps, &dt, &carriage_a, &sep2, &getters,
                          &setters, &runs, &PyList_Type, &rows, &phase, &ejector_lbf, &progress, &k, &alpha_prev,
                          &separated, &margin, &radius, &travel, &slack, &state))
        return NULL;
    if (floats_of(carriage_a, cb, 3, "free_run: carriage_a") < 0)
        return NULL;
    int looks = state != Py_None;
    if (looks && look_open(state, &L) < 0)
        return NULL;
    PyObject *gs = PySequence_Fast(getters, "free_run: getters must be a sequence");
    PyObject *ss = gs ? PySequence_Fast(setters, "free_run: setters must be a sequence") : NULL;
    PyObject *rs = ss ? PySequence_Fast(runs, "free_run: runs must be a sequence") : NULL;
    PyObject *fs = rs ? PySequence_Fast(ejector_lbf, "free_run: ejector_lbf must be a sequence") : NULL;
    PyObject *result = NULL, *sep_time = Py_None;
    Py_INCREF(Py_None);
    if (fs == NULL)
        goto done;
    if (PySequence_Fast_GET_SIZE(gs) != READ_SIZE || PySequence_Fast_GET_SIZE(ss) != GRID_SIZE ||
        PySequence_Fast_GET_SIZE(rs) != 2 || PySequence_Fast_GET_SIZE(fs) != RECORD_EJECTOR_LBF_N) {
        PyErr_Format(PyExc_ValueError, "free_run: need %d getters, %d setters (x, y, z, aoa, mach), 2 runs, "
                     "%d ejector forces", READ_SIZE, GRID_SIZE, RECORD_EJECTOR_LBF_N);
        goto done;
    }
    PyObject **g = PySequence_Fast_ITEMS(gs), **set = PySequence_Fast_ITEMS(ss), **run = PySequence_Fast_ITEMS(rs);
    PyObject *read[READ_SIZE];
    double x[READ_SIZE];
    struct rel o;
    for (; k < n_steps; k++) {
        /* Ctrl-C reaches the interpreter between Python steps; here, every 256 steps. */
        if ((k & 255) == 0 && PyErr_CheckSignals() < 0)
            goto done;
        double t = (double)k * dt;
        if (read_all(g, read, x) < 0)
            goto done;
        relative(x, cb, &o);
        double tb = travel + margin * dt * (o.v_mag + o.w_mag * radius);
        int due = !(tb < slack), looked = due && looks ? far_look(&L, o.d_a, tb, &slack) : 0;
        if (looked == 1) /* the monitor looked: its travel since the last look starts again */
            tb = 0.0, due = 0;
        PyObject *row = !due && looked >= 0 ? record_row(t, phase, read, PySequence_Fast_ITEMS(fs)) : NULL;
        for (int i = 0; i < READ_SIZE; i++)
            Py_DECREF(read[i]);
        if (due && looked == 0) /* the monitor must query FCL (or look): phases.py flies this step */
            break;
        if (row == NULL)
            goto done;
        travel = tb;
        int bad = PyList_Append(rows, row);
        Py_DECREF(row);
        if (bad < 0)
            goto done;
        if (!separated && pow(o.r_rel[0], 2.0) + pow(o.r_rel[1], 2.0) + pow(o.r_rel[2], 2.0) >= sep2) {
            separated = 1;
            Py_DECREF(sep_time);
            if ((sep_time = PyFloat_FromDouble(t)) == NULL)
                goto done;
        }
        double alpha = x[READ_AC_ALPHA_DEG];
        if (call_with_float(set[GRID_X_FT], o.r_rel[0] + o.v_rel[0] * dt) < 0 ||
            call_with_float(set[GRID_Y_FT], o.r_rel[1] + o.v_rel[1] * dt) < 0 ||
            call_with_float(set[GRID_Z_FT], o.r_rel[2] + o.v_rel[2] * dt) < 0 ||
            call_with_float(set[GRID_AOA_DEG], 2.0 * alpha - alpha_prev) < 0)
            goto done;
        alpha_prev = alpha;
        if (call_with_float(set[GRID_MACH], x[READ_AC_MACH]) < 0 || call_no_args(run[0]) < 0 ||
            call_no_args(run[1]) < 0)
            goto done;
        if (progress != Py_None) {
            PyObject *r = PyObject_CallFunction(progress, "nn", k + 1, n_steps);
            if (r == NULL)
                goto done;
            Py_DECREF(r);
        }
    }
    result = looks ? Py_BuildValue("(ndOddd)", k, travel, sep_time, alpha_prev, L.travel_total, slack)
                   : Py_BuildValue("(ndOd)", k, travel, sep_time, alpha_prev);
done:
    if (looks)
        look_close(&L);
    Py_XDECREF(sep_time);
    Py_XDECREF(gs);
    Py_XDECREF(ss);
    Py_XDECREF(rs);
    Py_XDECREF(fs);
    return result;
}

/* The clearance monitor's helpers (storesep/clearance/boxes.py, minima.py), in the same order of
 * operations as their numpy and Python forms, so that both give identical floats
 * (tests/unit/test_kernel_clearance.py). */

/* sphere_bounds(boxes, n, store_radius_ft, r_cg) -> list of n floats: Clearance.sphere_bounds.
 * boxes: n rows of (rotation 9, centre 3, half extents 3) float64, aircraft body axes (ft). */
static PyObject *
kernel_sphere_bounds(PyObject *self, PyObject *args)
{
    PyObject *boxes, *r_obj;
    Py_ssize_t n;
    double store_r, r[3];
    Py_buffer view;
    if (!PyArg_ParseTuple(args, "OndO:sphere_bounds", &boxes, &n, &store_r, &r_obj))
        return NULL;
    if (floats_of(r_obj, r, 3, "sphere_bounds: r_cg") < 0 || doubles_of(boxes, &view, 15 * n, "sphere_bounds: boxes") < 0)
        return NULL;
    PyObject *out = PyList_New(n);
    for (Py_ssize_t p = 0; out != NULL && p < n; p++) {
        PyObject *f = PyFloat_FromDouble(sphere_bound((const double *)view.buf + 15 * p, r, store_r));
        if (f == NULL) {
            Py_CLEAR(out);
            break;
        }
        PyList_SET_ITEM(out, p, f);
    }
    PyBuffer_Release(&view);
    return out;
}

/* next_look(v_mag, w_mag, k, dt, budget[, far_look_state, r_cg]) -> (k, travel_ft[, travel_total_ft,
 * slack_ft]): ClearanceMonitor.moved over the steps k, k + 1, ... of recorded relative speeds
 * (ft/s) and rates (rad/s), float64 arrays; budget: ClearanceMonitor.skip_rule(). Returns the
 * first step whose look is due with the travel there, or (len, travel) if none is. Given the
 * monitor's far_look_state and the recorded store CGs r_cg (n x 3 float64, aircraft body axes,
 * ft), the looks the sphere bounds settle are made here (far_look) and the first step returned is
 * one whose look needs FCL. */
static PyObject *
kernel_next_look(PyObject *self, PyObject *args)
{
    PyObject *v_obj, *w_obj, *state = Py_None, *r_obj = Py_None;
    Py_ssize_t k;
    double dt, margin, radius, travel, slack;
    Py_buffer v, w, r;
    struct look L;
    if (!PyArg_ParseTuple(args, "OOnd(dddd)|OO:next_look", &v_obj, &w_obj, &k, &dt, &margin, &radius, &travel, &slack,
                          &state, &r_obj))
        return NULL;
    if (doubles_of(v_obj, &v, 0, "next_look: v_mag") < 0)
        return NULL;
    Py_ssize_t n = v.len / 8;
    if (doubles_of(w_obj, &w, n, "next_look: w_mag") < 0) {
        PyBuffer_Release(&v);
        return NULL;
    }
    int looks = state != Py_None;
    if (looks && doubles_of(r_obj, &r, 3 * n, "next_look: r_cg") < 0) {
        looks = -1;
    } else if (looks && look_open(state, &L) < 0) {
        PyBuffer_Release(&r);
        looks = -1;
    }
    PyObject *result = NULL;
    if (looks < 0)
        goto done;
    const double *vm = v.buf, *wm = w.buf;
    for (; k < n; k++) {
        travel = travel + margin * dt * (vm[k] + wm[k] * radius);
        if (travel < slack)
            continue;
        int looked = looks ? far_look(&L, (const double *)r.buf + 3 * k, travel, &slack) : 0;
        if (looked < 0)
            goto done;
        if (looked == 0)
            break;
        travel = 0.0;
    }
    result = looks ? Py_BuildValue("(nddd)", k < n ? k : n, travel, L.travel_total, slack)
                   : Py_BuildValue("(nd)", k < n ? k : n, travel);
done:
    if (looks > 0) {
        look_close(&L);
        PyBuffer_Release(&r);
    }
    PyBuffer_Release(&v);
    PyBuffer_Release(&w);
    return result;
}


/* The ejectors' stroke step (storesep/release/ejector.py, EjectorDriver.step with rated forces):
 * the same floats in the same order as Ejectors.travel, foot_travel, interval_forces_lbf,
 * _cut_time, quadratic_roots, NodeSampler.samples and rack_direction_b, so that both give the
 * same forces bit for bit (tests/integration/test_release_kernel.py flies releases both ways). */
enum { EJ_MAX_FEET = 8 };

/* Real roots of a x^2 + b x + c (ejector.quadratic_roots); returns how many (0-2). */
static int
quadratic_roots(double a, double b, double c, double *roots)
{
    if (fabs(a) <= 1e-12) {
        if (b != 0) {
            roots[0] = -c / b;
            return 1;
        }
        return 0;
    }
    double disc = b * b - 4.0 * a * c;
    if (disc < 0.0)
        return 0;
    double q = -0.5 * (b + copysign(sqrt(disc), b));
    if (q == 0.0) {
        roots[0] = roots[1] = 0.0;
        return 2;
    }
    roots[0] = q / a;
    roots[1] = c / q;
    return 2;
}

/* The predicted travel about (t0, s, sd, acc) at t (ejector.TravelState.at). */
static double
travel_at(double t0, double s, double sd, double acc, double t)
{
    double tau = t - t0;
    return s + sd * tau + 0.5 * acc * (tau * tau);
}

/* First instant in [t_a, t_b] the travel leaves [low, stroke] (ejector.Ejectors._cut_time; low
 * is -inf for a foot that pushes); 0 while it stays within (*t_cut untouched). */
static int
cut_time(double t0, double s, double sd, double acc, double stroke, double low, double t_a, double t_b,
         double *t_cut)
{
    double s_a = travel_at(t0, s, sd, acc, t_a), s_b = travel_at(t0, s, sd, acc, t_b);
    if (s_a >= stroke || s_a < low) {
        *t_cut = t_a;
        return 1;
    }
    if (low <= s_b && s_b < stroke)
        return 0;
    double a = 0.5 * acc, bounds[2] = {stroke, low}, best = 0.0;
    int found = 0;
    for (int k = 0; k < (low > -INFINITY ? 2 : 1); k++) {
        double roots[2];
        int n = quadratic_roots(a, sd, s - bounds[k], roots);
        for (int j = 0; j < n; j++) {
            double t = roots[j] + t0;
            if (t_a - 1e-12 <= t && t <= t_b + 1e-12 && (!found || t < best)) {
                best = t;
                found = 1;
            }
        }
    }
    *t_cut = found ? fmin(fmax(best, t_a), t_b) : t_b;
    return 1;
}

/* One foot's travel and rate along d from the CG's (ejector.foot_travel). */
static void
foot_travel(const double *d, const double *m, const double *w, const double *a, double s_cg, double sd_cg,
            double *s, double *sd)
{
    double u0 = (m[0] - 1.0) * a[0] + m[3] * a[1] + m[6] * a[2];
    double u1 = m[1] * a[0] + (m[4] - 1.0) * a[1] + m[7] * a[2];
    double u2 = m[2] * a[0] + m[5] * a[1] + (m[8] - 1.0) * a[2];
    double x0 = w[1] * a[2] - w[2] * a[1], x1 = w[2] * a[0] - w[0] * a[2], x2 = w[0] * a[1] - w[1] * a[0];
    double y0 = m[0] * x0 + m[3] * x1 + m[6] * x2;
    double y1 = m[1] * x0 + m[4] * x1 + m[7] * x2;
    double y2 = m[2] * x0 + m[5] * x1 + m[8] * x2;
    *s = s_cg + (d[0] * u0 + d[1] * u1 + d[2] * u2);
    *sd = sd_cg + (d[0] * y0 + d[1] * y1 + d[2] * y2);
}

/* The rack axis d in store axes after tau at constant relative rate (ejector.rack_direction_b). */
static void
rack_direction_b(const double *c_to_b, const double *w, double tau, const double *d, double *out)
{
    double m[9];
    memcpy(m, c_to_b, sizeof m);
    double n = sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    double angle = n * tau;
    if (!(fabs(angle) < 1e-12)) {
        double k0 = w[0] / n, k1 = w[1] / n, k2 = w[2] / n;
        double sa = sin(angle), ca = 1.0 - cos(angle);
        double kx[9] = {0.0, -k2, k1, k2, 0.0, -k0, -k1, k0, 0.0}, rot[9];
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                rot[3 * i + j] = ((i == j ? 1.0 : 0.0) - sa * kx[3 * i + j])
                                 + ca * (kx[3 * i] * kx[j] + kx[3 * i + 1] * kx[3 + j] + kx[3 * i + 2] * kx[6 + j]);
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                m[3 * i + j] = rot[3 * i] * c_to_b[j] + rot[3 * i + 1] * c_to_b[3 + j] + rot[3 * i + 2] * c_to_b[6 + j];
    }
    for (int i = 0; i < 3; i++)
        out[i] = m[3 * i] * d[0] + m[3 * i + 1] * d[1] + m[3 * i + 2] * d[2];
}

/* A tuple of n bools. */
static PyObject *
bool_tuple(const int *v, int n)
{
    PyObject *t = PyTuple_New(n);
    if (t == NULL)
        return NULL;
    for (int i = 0; i < n; i++)
        PyTuple_SET_ITEM(t, i, PyBool_FromLong(v[i]));
    return t;
}

/* ejector_step(t_s, dt_s, rack_c, r_rel_c, v_rel_c, c_to_b9, w_rel_b, arms or None, (t_prev,
 * rates_prev, accel_prev), (stroke_ft, low_ft), rated_lbf, cut_s (NaN: not yet), samples_prev or
 * None, off, ab2) -> (travel, rate, accel, avg_lbf, last, cut_s, samples_lbf, direction_b). */
static PyObject *
kernel_ejector_step(PyObject *self, PyObject *args)
{
    double t, dt, t_prev, stroke, d[3], r[3], v[3], m[9], w[3];
    PyObject *o_d, *o_r, *o_v, *o_m, *o_w, *o_arms, *o_rates, *o_accp, *o_low, *o_rated, *o_cut, *o_sprev, *o_off;
    int ab2;
    if (!PyArg_ParseTuple(args, "ddOOOOOO(dOO)(dO)OOOOp", &t, &dt, &o_d, &o_r, &o_v, &o_m, &o_w, &o_arms, &t_prev,
                          &o_rates, &o_accp, &stroke, &o_low, &o_rated, &o_cut, &o_sprev, &o_off, &ab2))
        return NULL;
    Py_ssize_t nf = PyObject_Length(o_rated);
    if (nf < 0)
        return NULL;
    if (nf < 1 || nf > EJ_MAX_FEET)
        return PyErr_Format(PyExc_ValueError, "ejector_step: %zd feet, expected 1 to %d", nf, EJ_MAX_FEET);
    int n = (int)nf, has_sprev = o_sprev != Py_None, last[EJ_MAX_FEET] = {0};
    double arms[3 * EJ_MAX_FEET], rates_p[EJ_MAX_FEET], acc_p[EJ_MAX_FEET], rated[EJ_MAX_FEET], cut[EJ_MAX_FEET];
    double sprev[EJ_MAX_FEET], off[EJ_MAX_FEET], s[EJ_MAX_FEET], sd[EJ_MAX_FEET], acc[EJ_MAX_FEET];
    double avg[EJ_MAX_FEET], out[EJ_MAX_FEET], low[EJ_MAX_FEET], dir[3];
    if (floats_of(o_d, d, 3, "rack") || floats_of(o_r, r, 3, "r_rel") || floats_of(o_v, v, 3, "v_rel")
        || floats_of(o_m, m, 9, "c_to_b") || floats_of(o_w, w, 3, "w_rel")
        || (o_arms != Py_None && floats_of(o_arms, arms, 3 * nf, "arms")) || floats_of(o_rates, rates_p, nf, "rates")
        || floats_of(o_accp, acc_p, nf, "accel") || floats_of(o_low, low, nf, "low") || floats_of(o_rated, rated, nf, "rated")
        || floats_of(o_cut, cut, nf, "cut") || (has_sprev && floats_of(o_sprev, sprev, nf, "samples"))
        || floats_of(o_off, off, nf, "off"))
        return NULL;
    /* Ejectors.travel */
    double s_cg = d[0] * r[0] + d[1] * r[1] + d[2] * r[2], sd_cg = d[0] * v[0] + d[1] * v[1] + d[2] * v[2];
    for (int i = 0; i < n; i++) {
        if (o_arms == Py_None) {
            s[i] = s_cg;
            sd[i] = sd_cg;
        } else
            foot_travel(d, m, w, arms + 3 * i, s_cg, sd_cg, s + i, sd + i);
        acc[i] = t <= t_prev ? acc_p[i] : (sd[i] - rates_p[i]) / (t - t_prev);
    }
    /* Ejectors.interval_forces_lbf over [t + dt, t + 2 dt] */
    double t_a = t + dt, t_b = t + 2 * dt;
    for (int i = 0; i < n; i++) {
        avg[i] = 0.0;
        if (!isnan(cut[i]) || t_b <= t_a)
            continue;
        double t_end, te = t_b;
        if (cut_time(t, s[i], sd[i], acc[i], stroke, low[i], t_a, t_b, &t_end)) {
            cut[i] = te = t_end;
            last[i] = 1;
        }
        if (te <= t_a)
            continue;
        avg[i] = rated[i] * (te - t_a) / (t_b - t_a);
    }
    /* NodeSampler.samples */
    for (int i = 0; i < n; i++) {
        if (!ab2)
            out[i] = avg[i];
        else if (!has_sprev)
            out[i] = last[i] ? 2.0 * avg[i] : avg[i];
        else
            out[i] = last[i] ? avg[i] + 0.5 * sprev[i] : (avg[i] + 0.5 * sprev[i]) / 1.5;
        if (off[i] != 0.0)
            out[i] = 0.0;
    }
    rack_direction_b(m, w, 1.5 * dt, d, dir);
    return Py_BuildValue("(NNNNNNNN)", float_tuple(s, n), float_tuple(sd, n), float_tuple(acc, n),
                         float_tuple(avg, n), bool_tuple(last, n), float_tuple(cut, n), float_tuple(out, n),
                         float_tuple(dir, 3));
}

static PyMethodDef kernel_methods[] = {
    {"read", kernel_read, METH_O, "read(getters) -> [g() for g in getters]"},
    {"relative_state28", (PyCFunction)(void (*)(void))kernel_relative_state28, METH_FASTCALL,
     "relative_state28(x, carriage_a): storesep.release.kinematics.relative_state28, compiled"},
    {"free_run", kernel_free_run, METH_VARARGS,
     "free_run(free, k, alpha_prev_deg, separated, budget[, far_look_state]) -> (k, travel_ft, separation_time_s, "
     "alpha_prev_deg[, travel_total_ft, slack_ft]): the coupler's free-flight steps (storesep.release.kinematics.FreeRun)"},
    {"sphere_bounds", kernel_sphere_bounds, METH_VARARGS,
     "sphere_bounds(boxes, n, store_radius_ft, r_cg) -> list: storesep.clearance.boxes.Clearance.sphere_bounds"},
    {"next_look", kernel_next_look, METH_VARARGS,
     "next_look(v_mag, w_mag, k, dt, budget[, far_look_state, r_cg]) -> (k, travel_ft[, travel_total_ft, slack_ft]): "
     "ClearanceMonitor.moved until a look (one needing FCL, given the state) is due"},
    {"ejector_step", kernel_ejector_step, METH_VARARGS,
     "ejector_step(t_s, dt_s, rack_c, r_rel_c, v_rel_c, c_to_b9, w_rel_b, arms, prev, (stroke_ft, low_ft), rated_lbf, cut_s, "
     "samples_prev, off, ab2) -> (travel, rate, accel, avg_lbf, last, cut_s, samples_lbf, direction_b): "
     "storesep.release.ejector.EjectorDriver.step's forces, compiled"},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef kernel_module = {
    PyModuleDef_HEAD_INIT, "storesep.release._kernel",
    "The coupler's per-step kinematics, compiled (see storesep/release/kinematics.py).", -1, kernel_methods,
};

PyMODINIT_FUNC
PyInit__kernel(void)
{
    return PyModule_Create(&kernel_module);
}
