# The C types of step.py when Cython compiles it (its augmenting declarations: no logic here).
# Each function's signature must be step.py's; locals not named here stay Python objects.
cimport cython

cdef Py_ssize_t _AC, _ST, _POS, _UVW, _PQR, _ORI, _ALPHA, _MACH, _N_READ, _N_RECORD, _RD, _EJ, _N_EJ, _BOX

cdef class Mat3:
    cdef public double m0, m1, m2, m3, m4, m5, m6, m7, m8
    cpdef tuple tuple9(self)

cdef class Relative:
    cdef public Mat3 ec_to_a, ec_to_s, a_to_s
    cdef public double d0, d1, d2, r0, r1, r2, v0, v1, v2, w0, w1, w2, v_mag_fps, w_mag_rad_s

cdef class LookState:
    cdef public list boxes, expiry_ft, skipped
    cdef public Py_ssize_t n_parts
    cdef public double store_radius_ft, margin, travel_ft, unchecked_ft, slack_ft, min_distance_ft

cdef class Lockstep:
    cdef public Py_ssize_t n_steps, n_records
    cdef public double dt_s, c0, c1, c2, separation2_ft2
    cdef public list getters
    cdef public object records
    cdef double[::1] _rec
    cdef public object set_x_ft, set_y_ft, set_z_ft, set_aoa_deg, set_mach, run_aircraft, run_store, progress

cdef class FreeRunEnd:
    cdef public Py_ssize_t k
    cdef public object separation_time_s
    cdef public double alpha_prev_deg
    cdef public bint ended

@cython.locals(sl=double, cl=double, so=double, co=double, l00=double, l01=double, l02=double, l10=double,
               l11=double, l20=double, l21=double, l22=double, cps=double, sps=double, cth=double, sth=double,
               cph=double, sph=double, b00=double, b01=double, b02=double, b10=double, b11=double, b12=double,
               b20=double, b21=double, b22=double)
cpdef void ecef_to_body_into(double lat, double lon, double phi, double theta, double psi, Mat3 r)

@cython.locals(r=Mat3)
cpdef tuple ecef_to_body9(double lat, double lon, double phi, double theta, double psi)

cpdef void relative_into(list x, double c0, double c1, double c2, Relative o)

@cython.locals(a=Mat3, s=Mat3, m=Mat3, dx=double, dy=double, dz=double, d0=double, d1=double, d2=double,
               ua=double, va=double, wa=double, us=double, vs=double, ws=double, ps=double, qs=double, rs=double,
               pa=double, qa=double, ra=double, v0=double, v1=double, v2=double, w0=double, w1=double, w2=double)
cdef void _relative_at(double[::1] x, Py_ssize_t at, double c0, double c1, double c2, Relative o) except *

@cython.locals(o=Relative)
cpdef Relative relative_state(x, carriage_a_ft)

@cython.locals(o=Py_ssize_t, a0=double, a1=double, a2=double, a3=double, a4=double, a5=double, a6=double,
               a7=double, a8=double, q0=double, q1=double, q2=double, h0=double, h1=double, h2=double,
               e0=double, e1=double, e2=double)
cpdef double sphere_bound(list boxes, Py_ssize_t p, double r0, double r1, double r2, double store_radius_ft)

@cython.locals(p=Py_ssize_t)
cpdef list sphere_bounds(LookState s, double r0, double r1, double r2)

cpdef double step_travel_ft(LookState s, double v_mag_fps, double w_mag_rad_s, double dt_s)

cpdef bint moved(LookState s, double v_mag_fps, double w_mag_rad_s, double dt_s)

@cython.locals(m=double)
cdef double _threshold_ft(LookState s)

@cython.locals(travel_ft=double, travel=double, threshold=double, limit=double, ahead=double, expiry=list,
               boxes=list, skipped=list, store_r=double, fresh=list, i=Py_ssize_t, e=double, b=double,
               later=double)
cpdef bint look_begin(LookState s, double r0, double r1, double r2, list exact)

cpdef void look_exact(LookState s, Py_ssize_t i, double distance_ft)

@cython.locals(threshold=double, expiry=list, skipped=list, first=bint, low=double, i=Py_ssize_t, e=double)
cpdef void look_end(LookState s)

@cython.locals(n=Py_ssize_t)
cpdef Py_ssize_t next_look(LookState s, list v_mag_fps, list w_mag_rad_s, list r_cg_a_ft, Py_ssize_t k,
                           double dt_s)

@cython.locals(getters=list, x=list, i=Py_ssize_t)
cpdef list read(Lockstep lk)

cpdef void relative(Lockstep lk, list x, Relative o)

@cython.locals(o=Py_ssize_t)
cdef Py_ssize_t _next_row(Lockstep lk) except -1

@cython.locals(getters=list, r=double[::1], i=Py_ssize_t)
cdef void _read_at(Lockstep lk, Py_ssize_t at) except *

@cython.locals(r=double[::1], i=Py_ssize_t)
cdef void _record_row(Lockstep lk, Py_ssize_t o, double t_s, object phase, tuple ejector_lbf) except *

@cython.locals(r=double[::1], o=Py_ssize_t, i=Py_ssize_t)
cpdef void record(Lockstep lk, double t_s, object phase, list x, tuple ejector_lbf)

cpdef bint separated(Lockstep lk, Relative o)

cpdef double advance(Lockstep lk, Py_ssize_t k, list x, Relative o, double alpha_prev_deg)

@cython.locals(dt=double)
cdef double _advance(Lockstep lk, Py_ssize_t k, double alpha, double mach, Relative o, double alpha_prev_deg) except? -1.0

cdef int _NOT_RECORDED, _RECORDED, _ENDED

@cython.locals(at=Py_ssize_t, ended=bint, before_ft=double)
cdef int _look_and_record(Lockstep lk, LookState s, Py_ssize_t row, double t_s, object phase, tuple ejector_lbf,
                          object exact_look, Relative o) except -1

@cython.locals(o=Relative, n=Py_ssize_t, dt=double, t=double, row=Py_ssize_t, at=Py_ssize_t, looked=int,
               ended=bint)
cpdef FreeRunEnd free_run(Lockstep lk, LookState s, Py_ssize_t k, double alpha_prev_deg, object separation_time_s,
                          object phase, tuple ejector_lbf, object exact_look=*)

@cython.locals(disc=double, q=double)
cpdef tuple quadratic_roots(double a, double b, double c)

@cython.locals(tau=double)
cpdef double travel_at(double t0_s, double travel_ft, double rate_fps, double accel_fps2, double t_s)

@cython.locals(s_a=double, s_b=double, a=double, found=bint, best=double, j=int, bound=double, tau=double,
               t=double)
cpdef double cut_time(double t0_s, double travel_ft, double rate_fps, double accel_fps2, double stroke_ft,
                      double low_ft, double t_a, double t_b)

cpdef bint is_nan(double v)

@cython.locals(m0=double, m1=double, m2=double, m3=double, m4=double, m5=double, m6=double, m7=double, m8=double,
               n=double, angle=double, k0=double, k1=double, k2=double, sa=double, ca=double, kx0=double, kx1=double,
               kx2=double, kx3=double, kx4=double, kx5=double, kx6=double, kx7=double, kx8=double, r0=double,
               r1=double, r2=double, r3=double, r4=double, r5=double, r6=double, r7=double, r8=double)
cpdef void predicted_into(Mat3 m, double w0, double w1, double w2, double tau_s, Mat3 out)

@cython.locals(m=Mat3)
cpdef Mat3 mat3_of(m9)

@cython.locals(out=Mat3)
cpdef tuple predicted_c_to_b9(c_to_b9, w_rel_b, double tau_s)

# -- the ejector stroke

cdef Py_ssize_t _STROKE, _FREE

cdef class Sampler:
    cdef public bint ab2, started
    cdef public list samples_lbf, off

cdef class Ejection:
    cdef public Py_ssize_t n_feet, profile_kind
    cdef public double stroke_ft, d0, d1, d2, t_s
    cdef public bint by_foot
    cdef public list arms_b_ft, rated_lbf, low_ft, profile_x, profile_lbf, gauss_x, gauss_w
    cdef public list travel_ft, rate_fps, accel_fps2, cut_time_s, cut_order

cdef class Recoil:
    cdef public Sampler sampler
    cdef public list feet_in, mean_in
    cdef public object set_magnitude, set_x_in, set_y_in, set_z_in

cdef class Stroke:
    cdef public Ejection ejection
    cdef public double dt_s
    cdef public Sampler sampler
    cdef public list setters, force_getters, avg_lbf, last, applied
    cdef public Recoil recoil
    cdef public tuple ejector_lbf
    cdef public Py_ssize_t forces_until_k

cdef class StrokeRunEnd:
    cdef public Py_ssize_t k, phase
    cdef public object separation_time_s
    cdef public double alpha_prev_deg
    cdef public bint over, ended

@cython.locals(out=list, off=list, i=Py_ssize_t, a=double, let_go=bint, x=double)
cpdef void sample(Sampler sm, list avg_lbf, list last)

@cython.locals(i=Py_ssize_t)
cpdef void ejection_begin(Ejection e, double accel0_fps2)

@cython.locals(s_cg=double, sd_cg=double, s=double, sd=double, later=bint, i=Py_ssize_t)
cpdef void travel(Ejection e, double t_s, Relative o)

@cython.locals(n=Py_ssize_t, lo=Py_ssize_t, hi=Py_ssize_t, mid=Py_ssize_t, slope=double, v=double)
cdef double _interp(double x, list xp, list fp, Py_ssize_t at) except? -1.0

@cython.locals(half=double, mid=double, total=double, t=double, x=double, gx=list, gw=list, at=Py_ssize_t,
               j=Py_ssize_t)
cpdef double impulse(Ejection e, Py_ssize_t i, double t_a, double t_b)

@cython.locals(i=Py_ssize_t, t_end=double)
cpdef void interval_forces(Ejection e, double t_a, double t_b, list avg_lbf, list last)

@cython.locals(f=list, feet=list, total=double, x=double, y=double, z=double, i=Py_ssize_t)
cpdef void recoil_write(Recoil rc, list avg_lbf, list last)

@cython.locals(f=list, setters=list, i=Py_ssize_t)
cpdef void write_forces(Stroke st, double b0, double b1, double b2)

@cython.locals(e=Ejection)
cpdef void stroke_begin(Stroke st, double accel0_fps2)

cpdef void recoil_begin(Stroke st, Recoil rc)

@cython.locals(sm=Sampler, i=Py_ssize_t)
cpdef bint finished(Stroke st)

@cython.locals(e=Ejection, dt=double, m=Mat3)
cpdef bint push(Stroke st, double t_s, Relative o)

@cython.locals(over=bint)
cpdef bint stroke_step(Stroke st, Py_ssize_t k, double t_s, Relative o)

@cython.locals(g=list, fx=double, fy=double, fz=double, ay=double, az=double, s=Mat3, a=Mat3)
cpdef void record_applied(Stroke st, double t_s, Relative o)

@cython.locals(o=Relative, n=Py_ssize_t, dt=double, t=double, row=Py_ssize_t, at=Py_ssize_t, looked=int,
               over=bint, ended=bint)
cpdef StrokeRunEnd stroke_run(Lockstep lk, LookState s, Stroke st, Py_ssize_t k, double alpha_prev_deg,
                              object separation_time_s, Py_ssize_t phase, object exact_look=*)
