/* The coupler's per-step kinematics, compiled: the same algebra as storesep/relative.py, in the
 * same order of operations, so that both give bit-identical results (tests/test_relative.py
 * asserts equality). Built with -ffp-contract=off: a fused multiply-add would round differently
 * from Python's floats.
 *
 * Why C: per step the coupler reads 28 JSBSim properties and forms the store's pose relative to
 * the aircraft; in Python that is ~7 us of a ~35 us coupled step, most of it interpreter
 * overhead on 3-vectors (benchmarks/coupled_step.py). The extension is optional: without a
 * compiler storesep falls back to relative.py.
 *
 *   read(getters)                -> list of floats, each getter called with no arguments
 *   relative_state28(x, carriage_b) -> as relative.relative_state28
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>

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

/* JSBSim's Tec2b as a row-major 9-array (relative.ecef_to_body9). */
static void
ecef_to_body9(double lat, double lon, double phi, double theta, double psi, double *r)
{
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

static PyObject *
kernel_relative_state28(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    double x[28], cb[3], a[9], s[9], m[9];
    if (nargs != 2) {
        PyErr_SetString(PyExc_TypeError, "relative_state28(x, carriage_b) takes 2 arguments");
        return NULL;
    }
    if (floats_of(args[0], x, 28, "relative_state28: x") < 0 || floats_of(args[1], cb, 3, "relative_state28: carriage_b") < 0)
        return NULL;
    const double *xa = x, *xs = x + 14;
    ecef_to_body9(xa[9], xa[10], xa[11], xa[12], xa[13], a);
    ecef_to_body9(xs[9], xs[10], xs[11], xs[12], xs[13], s);
    double dx = xs[0] - xa[0], dy = xs[1] - xa[1], dz = xs[2] - xa[2];
    double d0 = a[0] * dx + a[1] * dy + a[2] * dz;
    double d1 = a[3] * dx + a[4] * dy + a[5] * dz;
    double d2 = a[6] * dx + a[7] * dy + a[8] * dz;
    /* a_to_s = S A^T: element (i, j) is row i of S dotted with row j of A. */
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            m[3 * i + j] = s[3 * i] * a[3 * j] + s[3 * i + 1] * a[3 * j + 1] + s[3 * i + 2] * a[3 * j + 2];
    double us = xs[3], vs = xs[4], ws = xs[5];
    double pa = xa[6], qa = xa[7], ra = xa[8];
    double v0 = us * m[0] + vs * m[3] + ws * m[6] - xa[3] - (qa * d2 - ra * d1);
    double v1 = us * m[1] + vs * m[4] + ws * m[7] - xa[4] - (ra * d0 - pa * d2);
    double v2 = us * m[2] + vs * m[5] + ws * m[8] - xa[5] - (pa * d1 - qa * d0);
    double w0 = xs[6] - (m[0] * pa + m[1] * qa + m[2] * ra);
    double w1 = xs[7] - (m[3] * pa + m[4] * qa + m[5] * ra);
    double w2 = xs[8] - (m[6] * pa + m[7] * qa + m[8] * ra);
    double out[23] = {d0, d1, d2, d0 - cb[0], d1 - cb[1], d2 - cb[2],
                      m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8],
                      v0, v1, v2, w0, w1, w2,
                      sqrt(v0 * v0 + v1 * v1 + v2 * v2), sqrt(w0 * w0 + w1 * w1 + w2 * w2)};
    /* ((d_a), (r_rel), (a_to_s 9), (v_rel), (w_rel), (|v_rel|, |w_rel|)), built directly:
     * Py_BuildValue parses its format string on every call. */
    static const int sizes[6] = {3, 3, 9, 3, 3, 2};
    PyObject *res = PyTuple_New(6);
    if (res == NULL)
        return NULL;
    int k = 0;
    for (int g = 0; g < 6; g++) {
        PyObject *t = PyTuple_New(sizes[g]);
        if (t == NULL) {
            Py_DECREF(res);
            return NULL;
        }
        PyTuple_SET_ITEM(res, g, t);
        for (int i = 0; i < sizes[g]; i++, k++) {
            PyObject *f = PyFloat_FromDouble(out[k]);
            if (f == NULL) {
                Py_DECREF(res);
                return NULL;
            }
            PyTuple_SET_ITEM(t, i, f);
        }
    }
    return res;
}

static PyMethodDef kernel_methods[] = {
    {"read", kernel_read, METH_O, "read(getters) -> [g() for g in getters]"},
    {"relative_state28", (PyCFunction)(void (*)(void))kernel_relative_state28, METH_FASTCALL,
     "relative_state28(x, carriage_b): storesep.relative.relative_state28, compiled"},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef kernel_module = {
    PyModuleDef_HEAD_INIT, "storesep._kernel",
    "The coupler's per-step kinematics, compiled (see storesep/relative.py).", -1, kernel_methods,
};

PyMODINIT_FUNC
PyInit__kernel(void)
{
    return PyModule_Create(&kernel_module);
}
