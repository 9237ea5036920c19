/*
 * bench_core: ns per call of every per-sample and per-epoch core function,
 * one table, double or float build.  A benchmark program, not a test.
 *
 *   build/dbl/tests/bench_core            every case, best of 5 runs each,
 *                                         in CPU time (the machine is shared)
 *   build/dbl/tests/bench_core CASE N     exactly N calls of CASE's
 *                                         function, untimed: the driver of
 *                                         tests/bench/callgrind.sh, which
 *                                         counts instructions per call
 *   build/dbl/tests/bench_core --list     CASE FUNCTION CALLS-PER-ITER
 *
 * Inputs are a 400 Hz stream (a slowly turning or 120 rpm tool, gravity
 * plus a small oscillation) made before the timed loop; the filter cases
 * start from bn_ekf_cfg_default with the state reset from a saved copy
 * every 64 calls (outside the timed region) so the covariance stays
 * representative.  The float build sets x86 FTZ|DAZ as the CLI does
 * (cli/main.cpp; docs/filter.md).  Figures: docs/benchmarks.md.
 */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#if defined(__SSE__)
#include <xmmintrin.h>
#endif

#include "borenav/bn_calib.h"
#include "borenav/bn_flp.h"
#include "borenav/bn_lpf.h"
#include "borenav/bn_math.h"
#include "borenav/bn_nav.h"
#include "bench_clock.h"

#define now_s bench_cpu_s /* CPU time: the machine is shared */

#define NS 64 /* input samples, cycled */
static bn_sample g_s[NS];
static double g_sink;

static const bn_real kLat = BN_R(0.8915), kH = BN_R(1106.6);

/* 400 Hz increments: rate w (rad/s) about body z, gravity along z, small
 * oscillations on the other axes */
static void make_samples(double w)
{
  int i;
  for (i = 0; i < NS; ++i) {
    double ph = 0.1 * i;
    g_s[i].dt_s = BN_R(0.0025);
    g_s[i].dtheta_b[0] = (bn_real)(1e-6 * sin(ph));
    g_s[i].dtheta_b[1] = (bn_real)(1e-6 * cos(ph));
    g_s[i].dtheta_b[2] = (bn_real)(w * 0.0025);
    g_s[i].dv_b[0] = (bn_real)(0.0002 * sin(ph));
    g_s[i].dv_b[1] = (bn_real)(0.0003 * cos(ph));
    g_s[i].dv_b[2] = (bn_real)(9.81 * 0.0025);
  }
}

/* increments of a tool at rest (Earth rate and gravity in body axes) */
static void make_rest_samples(void)
{
  bn_real C[3][3];
  double w_ie[3] = {0.0, 7.292115e-5 * cos(0.8915), 7.292115e-5 * sin(0.8915)};
  int i, k;
  bn_euler_to_dcm(BN_R(0.01), BN_R(0.02), BN_R(1.7), C);
  for (k = 0; k < NS; ++k) {
    g_s[k].dt_s = BN_R(0.0025);
    for (i = 0; i < 3; ++i) {
      double noise = 1e-9 * sin(0.7 * k + i);
      g_s[k].dtheta_b[i] =
          (bn_real)(((double)C[1][i] * w_ie[1] + (double)C[2][i] * w_ie[2]) * 0.0025 + noise);
      g_s[k].dv_b[i] = (bn_real)((double)C[2][i] * 9.8082 * 0.0025 + 1e3 * noise);
    }
  }
}

static void init_state(bn_nav_state *x)
{
  bn_real v0[3] = {BN_R(0.1), BN_R(0.2), BN_R(0.0)};
  bn_nav_state_set(x, kLat, BN_R(-1.992), kH, v0, BN_R(0.01), BN_R(0.02), BN_R(1.7));
}

/* ---- the cases: each runs n calls and returns the seconds they took ---- */

static double c_mech(long n, int coning, int first_order, double w)
{
  static bn_mech m;
  bn_mech_cfg cfg = bn_mech_cfg_default();
  bn_nav_state x0;
  double t0;
  long k;
  cfg.coning = cfg.sculling = (uint8_t)coning;
  cfg.first_order = (uint8_t)first_order;
  init_state(&x0);
  bn_mech_init(&m, &cfg, &x0);
  make_samples(w);
  t0 = now_s();
  for (k = 0; k < n; ++k) bn_mech_step(&m, &g_s[k & (NS - 1)]);
  t0 = now_s() - t0;
  g_sink += (double)m.x.v_l[0];
  return t0;
}
static double c_mech_coning(long n) { return c_mech(n, 1, 0, 0.01745); }
static double c_mech_plain(long n) { return c_mech(n, 0, 0, 0.01745); }
static double c_mech_coning_fast(long n) { return c_mech(n, 1, 0, 12.566); }
static double c_mech_plain_fast(long n) { return c_mech(n, 0, 0, 12.566); }
static double c_mech_first(long n) { return c_mech(n, 0, 1, 0.01745); }

static bn_real g_in[1024];

static double c_flp(long n, unsigned M)
{
  static bn_real w[300], h[600];
  bn_flp f;
  bn_flp_cfg c = bn_flp_cfg_default((uint16_t)M);
  bn_real y = BN_R(0.0), acc = BN_R(0.0);
  double t0;
  long k;
  c.normalized = 1; /* NLMS, as replay --flp-order uses it */
  c.mu = BN_R(0.01);
  bn_flp_init(&f, &c, w, h);
  t0 = now_s();
  for (k = 0; k < n; ++k) {
    bn_flp_step(&f, g_in[k & 1023], &y, NULL);
    acc += y;
  }
  t0 = now_s() - t0;
  g_sink += (double)acc;
  return t0;
}
static double c_flp50(long n) { return c_flp(n, 50u); }
static double c_flp300(long n) { return c_flp(n, 300u); }

static double c_lpf(long n)
{
  bn_lpf_imu f;
  bn_lpf_cfg c = bn_lpf_cfg_default();
  bn_sample o;
  double t0;
  long k;
  c.dt_s = BN_R(0.0025);
  bn_lpf_imu_init(&f, &c);
  make_samples(0.01745);
  t0 = now_s();
  for (k = 0; k < n; ++k) {
    bn_lpf_imu_step(&f, &g_s[k & (NS - 1)], &o);
    g_sink += (double)o.dv_b[2];
  }
  return now_s() - t0;
}

static double c_calib(long n)
{
  bn_calib c;
  bn_calib_params p = bn_calib_params_zero();
  bn_sample o;
  double t0;
  long k;
  p.accel_bias_mps2[0] = BN_R(0.001);
  p.accel_sm[0][1] = BN_R(1e-4);
  p.gyro_bias_rps[2] = BN_R(1e-6);
  bn_calib_init(&c, &p);
  make_samples(0.01745);
  t0 = now_s();
  for (k = 0; k < n; ++k) {
    bn_calib_apply(&c, &g_s[k & (NS - 1)], &o);
    g_sink += (double)o.dv_b[1];
  }
  return now_s() - t0;
}

static double c_zupt(long n)
{
  bn_zupt z;
  bn_zupt_cfg c = bn_zupt_cfg_default(BN_R(400.0), BN_R(9.8082));
  double t0;
  long k;
  int r = 0;
  bn_zupt_init(&z, &c);
  make_rest_samples();
  t0 = now_s();
  for (k = 0; k < n; ++k) r += bn_zupt_step(&z, &g_s[k & (NS - 1)]);
  t0 = now_s() - t0;
  g_sink += (double)r + (double)z.stationary;
  return t0;
}

/* the cost of one clock reading, taken off the cases timed call by call */
static double g_clock_s;

static void calibrate_clock(void)
{
  int i;
  g_clock_s = 1.0;
  for (i = 0; i < 2000; ++i) {
    double t0 = now_s(), d = now_s() - t0;
    if (d < g_clock_s) g_clock_s = d;
  }
}

/* ---- the filter ---- */
static bn_ekf g_f, g_f0;
static bn_nav_state g_x;

/* a filter after 10 s at rest with ZUPTs: a representative, dense P.
 * mode 0: 15 states, 1: 21 (scale factors), 2: 19 (15 + the along-hole
 * distance + the hole line: replay --depth --hole-line), 3: 26 (all) */
static void filter_setup(int mode)
{
  bn_ekf_cfg c = bn_ekf_cfg_default();
  const bn_earth *E = bn_earth_wgs84();
  int e, j;
  c.scale_states = (uint8_t)(mode == 1 || mode == 3);
  if (mode >= 2) {
    c.along_hole = (uint8_t)(mode == 3 ? 2 : 1);
    c.md_scale_sigma = BN_R(1e-4);
    c.hole_line = 1;
  }
  bn_ekf_init(&g_f, &c);
  if (mode >= 2) {
    bn_ekf_along_hole_start(&g_f, 100.0, BN_R(0.02));
    bn_ekf_hole_line_start(&g_f, NULL, BN_R(0.01));
  }
  init_state(&g_x);
  g_x.v_l[0] = g_x.v_l[1] = BN_R(0.0);
  make_rest_samples();
  for (e = 0; e < 100; ++e) {
    for (j = 0; j < 40; ++j) bn_ekf_accumulate(&g_f, &g_x, E, &g_s[j]);
    bn_ekf_predict(&g_f, &g_x, E);
    bn_ekf_update_zupt(&g_f, &g_x, BN_R(0.001), NULL);
  }
  g_x.v_l[0] = BN_R(2e-4); /* small innovations: every update passes its gate */
  g_x.v_l[1] = BN_R(-1e-4);
  g_f0 = g_f;
}

static double c_accumulate(long n)
{
  const bn_earth *E = bn_earth_wgs84();
  double t0;
  long k;
  filter_setup(0);
  t0 = now_s();
  for (k = 0; k < n; ++k) bn_ekf_accumulate(&g_f, &g_x, E, &g_s[k & (NS - 1)]);
  t0 = now_s() - t0;
  g_sink += (double)g_f.acc.T_s;
  return t0;
}

static double c_predict(long n, int scale)
{
  const bn_earth *E = bn_earth_wgs84();
  double T = 0.0, t0;
  long k;
  int j;
  filter_setup(scale);
  for (k = 0; k < n; ++k) {
    for (j = 0; j < 40; ++j) bn_ekf_accumulate(&g_f, &g_x, E, &g_s[j]);
    if ((k & 63) == 63) g_f = g_f0; /* keep P representative */
    t0 = now_s();
    bn_ekf_predict(&g_f, &g_x, E);
    T += now_s() - t0 - g_clock_s;
  }
  g_sink += (double)g_f.P[0][0];
  return T;
}
static double c_predict15(long n) { return c_predict(n, 0); }
static double c_predict21(long n) { return c_predict(n, 1); }
static double c_predict19(long n) { return c_predict(n, 2); }
static double c_predict26(long n) { return c_predict(n, 3); }

enum { U_ZUPT, U_ZARU, U_HEIGHT, U_AXIAL, U_BOREHOLE, U_DEPTH, U_HOLE_LINE };

static double c_update(long n, int kind, int scale)
{
  static const bn_real w_mean[3] = {BN_R(1e-5), BN_R(4e-5), BN_R(5.5e-5)};
  static const bn_real axis[3] = {BN_R(0.0), BN_R(1.0), BN_R(0.0)};
  static const bn_real xt[3] = {BN_R(1.0), BN_R(0.0), BN_R(0.0)};
  static const bn_real zt[3] = {BN_R(0.0), BN_R(0.0), BN_R(1.0)};
  const bn_earth *E = bn_earth_wgs84();
  bn_ekf_innov inf[3];
  double T = 0.0, t0;
  long k = 0;
  filter_setup(scale);
  while (k < n) {
    long b = (n - k < 64) ? n - k : 64, j;
    g_f = g_f0;
    t0 = now_s();
    for (j = 0; j < b; ++j) {
      switch (kind) {
      case U_ZUPT: bn_ekf_update_zupt(&g_f, &g_x, BN_R(0.001), inf); break;
      case U_ZARU: bn_ekf_update_zaru(&g_f, &g_x, E, w_mean, BN_R(2e-5), inf); break;
      case U_HEIGHT: bn_ekf_update_height(&g_f, &g_x, 1106.6, BN_R(0.05), inf); break;
      case U_AXIAL:
        bn_ekf_update_body_velocity_dir(&g_f, &g_x, axis, BN_R(0.0), BN_R(0.01), inf);
        break;
      case U_DEPTH: bn_ekf_update_along_hole(&g_f, 100.0, BN_R(0.02), inf); break;
      case U_HOLE_LINE: bn_ekf_update_hole_line(&g_f, NULL, BN_R(0.01), inf); break;
      default: /* the borehole constraint: two directions across the axis */
        bn_ekf_update_body_velocity_dir(&g_f, &g_x, xt, BN_R(0.0), BN_R(0.01), &inf[0]);
        bn_ekf_update_body_velocity_dir(&g_f, &g_x, zt, BN_R(0.0), BN_R(0.01), &inf[1]);
        break;
      }
    }
    T += now_s() - t0;
    g_sink += (double)inf[0].innov;
    k += b;
  }
  return T;
}
static double c_zupt15(long n) { return c_update(n, U_ZUPT, 0); }
static double c_zaru15(long n) { return c_update(n, U_ZARU, 0); }
static double c_height15(long n) { return c_update(n, U_HEIGHT, 0); }
static double c_axial15(long n) { return c_update(n, U_AXIAL, 0); }
static double c_borehole15(long n) { return c_update(n, U_BOREHOLE, 0); }
static double c_zupt21(long n) { return c_update(n, U_ZUPT, 1); }
static double c_zaru21(long n) { return c_update(n, U_ZARU, 1); }
static double c_height21(long n) { return c_update(n, U_HEIGHT, 1); }
static double c_axial21(long n) { return c_update(n, U_AXIAL, 1); }
static double c_depth19(long n) { return c_update(n, U_DEPTH, 2); }
static double c_hole_line19(long n) { return c_update(n, U_HOLE_LINE, 2); }
static double c_zupt19(long n) { return c_update(n, U_ZUPT, 2); }

static double c_feedback(long n)
{
  const bn_earth *E = bn_earth_wgs84();
  double T = 0.0, t0;
  long k;
  filter_setup(0);
  for (k = 0; k < n; ++k) {
    bn_ekf_update_zupt(&g_f, &g_x, BN_R(0.001), NULL);
    t0 = now_s();
    bn_ekf_feedback(&g_f, &g_x, E);
    T += now_s() - t0 - g_clock_s;
    g_x.v_l[0] = BN_R(2e-4);
    if ((k & 63) == 63) g_f = g_f0;
  }
  return T;
}

static double c_nav_step(long n)
{
  static bn_nav nav;
  bn_nav_cfg c = bn_nav_cfg_default(BN_R(400.0));
  bn_nav_state x0;
  double t0;
  long k;
  init_state(&x0);
  x0.v_l[0] = x0.v_l[1] = BN_R(0.0);
  c.zupt.g_mps2 = bn_earth_gravity(bn_earth_wgs84(), kLat, kH);
  bn_nav_init(&nav, &c, &x0);
  make_rest_samples();
  t0 = now_s();
  for (k = 0; k < n; ++k) bn_nav_step(&nav, &g_s[k & (NS - 1)]);
  t0 = now_s() - t0;
  g_sink += (double)nav.n_zupt;
  return t0;
}

typedef struct {
  const char *name, *fn; /* case, the function callgrind counts */
  double calls;          /* calls of fn per iteration */
  double (*run)(long);
  long n;                /* iterations per timed run */
  const char *what;
} bench_case;

static const bench_case kCases[] = {
    {"mech_coning", "bn_mech_step", 1, c_mech_coning, 1000000, "bn_mech_step, coning+sculling, 1 deg/s"},
    {"mech_plain", "bn_mech_step", 1, c_mech_plain, 1000000, "bn_mech_step, no coning/sculling, 1 deg/s"},
    {"mech_coning_fast", "bn_mech_step", 1, c_mech_coning_fast, 1000000, "bn_mech_step, coning+sculling, 120 rpm"},
    {"mech_plain_fast", "bn_mech_step", 1, c_mech_plain_fast, 1000000, "bn_mech_step, no coning/sculling, 120 rpm"},
    {"mech_first_order", "bn_mech_step", 1, c_mech_first, 1000000, "bn_mech_step, thesis first-order update"},
    {"flp50", "bn_flp_step", 1, c_flp50, 400000, "bn_flp_step, M = 50 (NLMS)"},
    {"flp300", "bn_flp_step", 1, c_flp300, 100000, "bn_flp_step, M = 300 (NLMS)"},
    {"lpf", "bn_lpf_imu_step", 1, c_lpf, 1000000, "bn_lpf_imu_step (adaptive low-pass, 6 channels)"},
    {"calib", "bn_calib_apply", 1, c_calib, 1000000, "bn_calib_apply"},
    {"zupt_detector", "bn_zupt_step", 1, c_zupt, 1000000, "bn_zupt_step (stationary detector)"},
    {"accumulate", "bn_ekf_accumulate", 1, c_accumulate, 1000000, "bn_ekf_accumulate (per sample)"},
    {"predict15", "bn_ekf_predict", 1, c_predict15, 20000, "bn_ekf_predict, 15 states"},
    {"predict21", "bn_ekf_predict", 1, c_predict21, 10000, "bn_ekf_predict, 21 states"},
    {"zupt15", "bn_ekf_update_zupt", 1, c_zupt15, 100000, "ZUPT (3 scalar updates), 15 states"},
    {"zaru15", "bn_ekf_update_zaru", 1, c_zaru15, 100000, "ZARU (3 scalar updates), 15 states"},
    {"height15", "bn_ekf_update_height", 1, c_height15, 200000, "height (1 scalar update), 15 states"},
    {"axial15", "bn_ekf_update_body_velocity_dir", 1, c_axial15, 200000, "axial speed (1 scalar update), 15 states"},
    {"borehole15", "bn_ekf_update_body_velocity_dir", 2, c_borehole15, 100000, "borehole (2 scalar updates), 15 states"},
    {"zupt21", "bn_ekf_update_zupt", 1, c_zupt21, 100000, "ZUPT (3 scalar updates), 21 states"},
    {"zaru21", "bn_ekf_update_zaru", 1, c_zaru21, 100000, "ZARU (3 scalar updates), 21 states"},
    {"height21", "bn_ekf_update_height", 1, c_height21, 200000, "height (1 scalar update), 21 states"},
    {"axial21", "bn_ekf_update_body_velocity_dir", 1, c_axial21, 200000, "axial speed (1 scalar update), 21 states"},
    {"predict19", "bn_ekf_predict", 1, c_predict19, 10000, "bn_ekf_predict, 19 states (15 + along-hole + hole line)"},
    {"predict26", "bn_ekf_predict", 1, c_predict26, 10000, "bn_ekf_predict, 26 states (all)"},
    {"zupt19", "bn_ekf_update_zupt", 1, c_zupt19, 100000, "ZUPT (3 scalar updates), 19 states"},
    {"depth19", "bn_ekf_update_along_hole", 1, c_depth19, 200000, "depth reading (1 scalar update), 19 states"},
    {"hole_line19", "bn_ekf_update_hole_line", 1, c_hole_line19, 100000, "hole line (3 scalar updates), 19 states"},
    {"feedback", "bn_ekf_feedback", 1, c_feedback, 200000, "bn_ekf_feedback, 15 states"},
    {"nav_step", "bn_nav_step", 1, c_nav_step, 400000, "bn_nav_step at rest (400 Hz, 10 Hz predict, ZUPT+ZARU), per sample"},
};
#define NCASES (sizeof kCases / sizeof kCases[0])

int main(int argc, char **argv)
{
  unsigned i;
  int r;
#if BN_REAL_IS_FLOAT && defined(__SSE__)
  _mm_setcsr(_mm_getcsr() | 0x8040); /* FTZ | DAZ, as cli/main.cpp */
#endif
  srand(1);
  for (i = 0; i < 1024; ++i) g_in[i] = (bn_real)(1e-5 + 2e-5 * ((double)rand() / RAND_MAX - 0.5));
  if (argc > 1 && strcmp(argv[1], "--list") == 0) {
    for (i = 0; i < NCASES; ++i)
      printf("%s %s %g %s\n", kCases[i].name, kCases[i].fn, kCases[i].calls, kCases[i].what);
    return 0;
  }
  if (argc > 1) {
    long n = (argc > 2) ? atol(argv[2]) : 10000L;
    for (i = 0; i < NCASES; ++i)
      if (strcmp(argv[1], kCases[i].name) == 0) {
        kCases[i].run(n);
        return g_sink == 12345.678; /* keep the results alive */
      }
    fprintf(stderr, "bench_core: no case '%s' (bench_core --list)\n", argv[1]);
    return 2;
  }
  calibrate_clock();
  printf("bench_core: bn_real = %s; ns of CPU time per call, best of 5 runs "
         "(clock reading %.0f ns, taken off predict and feedback)\n",
         BN_REAL_IS_FLOAT ? "float" : "double", g_clock_s * 1e9);
  for (i = 0; i < NCASES; ++i) {
    double best = 1e30;
    for (r = 0; r < 5; ++r) {
      double t = kCases[i].run(kCases[i].n) / (double)kCases[i].n * 1e9;
      if (t < best) best = t;
    }
    printf("  %-17s %9.1f ns  %s\n", kCases[i].name, best, kCases[i].what);
  }
  printf("  (checksum %g)\n", g_sink);
  return 0;
}
