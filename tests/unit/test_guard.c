/*
 * test_guard: the sensor-stream guard (bn_guard.h) on closed-form cases, and
 * wired into bn_nav_step.  Oracles: hand-computed values of the stated
 * models (gap fill and its variance, the Hampel median, the range), a Monte
 * Carlo of the quantizer for the stuck count's repeat probability, and for
 * the navigation the run without the bad samples (bit equality of the whole
 * bn_nav: a refused sample must leave no trace).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "borenav/bn_guard.h"
#include "borenav/bn_nav.h"
#include "check.h"
#include "testrng.h"

#define PI 3.14159265358979323846

/* Relative tolerance of values computed once in bn_real: a few roundings. */
#if BN_REAL_IS_FLOAT
#define RTOL 1e-6
#else
#define RTOL 1e-14
#endif

static bn_sample mk(double dt, const double r[6])
{
  bn_sample s;
  int i;
  s.dt_s = (bn_real)dt;
  for (i = 0; i < 3; ++i) {
    s.dtheta_b[i] = (bn_real)(r[i] * dt);
    s.dv_b[i] = (bn_real)(r[i + 3] * dt);
  }
  return s;
}

static bn_guard_cfg cfg_plain(double rate)
{
  bn_guard_cfg c = bn_guard_cfg_default((bn_real)rate);
  return c;
}

static void test_validation(void)
{
  bn_guard g, g0;
  bn_guard_cfg c = cfg_plain(100.0);
  const double r[6] = {0.01, 0.02, 0.03, 0.1, 0.2, 9.8};
  bn_sample s = mk(0.01, r), o, bad;
  int i;
  memset(&g, 0, sizeof g);
  check_true("init", bn_guard_init(&g, &c) == BN_OK);
  check_true("first sample", bn_guard_step(&g, &s, &o) == BN_OK);
  memcpy(&g0, &g, sizeof g);
  for (i = 0; i < 7; ++i) {
    bad = s;
    if (i == 0)
      bad.dt_s = (bn_real)NAN;
    else if (i < 4)
      bad.dtheta_b[i - 1] = (bn_real)INFINITY;
    else
      bad.dv_b[i - 4] = (bn_real)NAN;
    check_true("NaN/Inf refused with BN_E_NANINF", bn_guard_step(&g, &bad, &o) == BN_E_NANINF);
  }
  bad = s;
  bad.dt_s = BN_R(0.0);
  check_true("dt = 0: BN_E_ARG", bn_guard_step(&g, &bad, &o) == BN_E_ARG);
  bad.dt_s = BN_R(-0.01);
  check_true("dt < 0: BN_E_ARG", bn_guard_step(&g, &bad, &o) == BN_E_ARG);
  bad.dt_s = BN_R(0.004); /* 0.4 nominal intervals */
  check_true("dt < 0.5 dt_nom: BN_E_RANGE", bn_guard_step(&g, &bad, &o) == BN_E_RANGE);
  bad.dt_s = BN_R(10.01); /* 1001 nominal intervals */
  check_true("dt > gap_max: BN_E_RANGE", bn_guard_step(&g, &bad, &o) == BN_E_RANGE);
  /* magnitudes: beyond 2 x range (LN-200 defaults: 1000 deg/s, 40 g0),
   * also inside a gap (whose counters must not move) */
  for (i = 0; i < 6; ++i) {
    const double lim = 2.0 * (i < 3 ? 1000.0 * PI / 180.0 : 40.0 * 9.80665);
    check_near("limit = 2 x range", (double)bn_guard_limit(&c, i), lim, lim * RTOL, 0);
    bad = s;
    if (i < 3)
      bad.dtheta_b[i] = (bn_real)(1.001 * lim * 0.01);
    else
      bad.dv_b[i - 3] = (bn_real)(-1.001 * lim * 0.01);
    check_true("a channel beyond 2 x range: BN_E_RANGE", bn_guard_step(&g, &bad, &o) == BN_E_RANGE);
    bad.dt_s = BN_R(0.05); /* a gap of 4 lost intervals; increments over one */
    check_true("... also in a gap", bn_guard_step(&g, &bad, &o) == BN_E_RANGE);
  }
  bad = s;
  bad.dtheta_b[1] = (bn_real)-2.897e306; /* the fuzzer's word (float: Inf) */
  check_true("an absurd finite increment is refused", bn_guard_step(&g, &bad, &o) < 0);
  check_true("refused samples leave the guard untouched", memcmp(&g, &g0, sizeof g) == 0);
  {
    bn_guard h;
    bn_guard_cfg c0 = c;
    for (i = 0; i < 6; ++i) c0.range[i] = BN_R(0.0);
    check_true("no range: gyro limit 1e4 rad/s", bn_guard_limit(&c0, 0) == BN_GUARD_RATE_MAX_RPS &&
                                                     bn_guard_limit(&c0, 5) == BN_GUARD_FORCE_MAX_MPS2);
    check_true("init without ranges", bn_guard_init(&h, &c0) == BN_OK);
    bad = s;
    bad.dtheta_b[0] = (bn_real)(0.99e4 * 0.01);
    check_true("no range: 0.99e4 rad/s taken", bn_guard_step(&h, &bad, &o) >= 0);
    bad.dtheta_b[0] = (bn_real)(1.01e4 * 0.01);
    check_true("no range: 1.01e4 rad/s refused", bn_guard_step(&h, &bad, &o) == BN_E_RANGE);
    bad = s;
    bad.dv_b[2] = (bn_real)(1.01e5 * 0.01);
    check_true("no range: 1.01e5 m/s^2 refused", bn_guard_step(&h, &bad, &o) == BN_E_RANGE);
  }
  check_true("NULL: BN_E_ARG", bn_guard_step(NULL, &s, &o) == BN_E_ARG);
  c.gap_ratio = BN_R(0.9);
  check_true("init refuses gap_ratio <= 1", bn_guard_init(&g, &c) == BN_E_ARG);
}

/* A gap of 3 nominal intervals (2 lost): the increments of the line cover
 * one nominal interval; the fill is r1 dt + (r0 + r1) T / 2, the variance
 * max (r1 - r0)^2 T^2 / 12 + (sigma T)^2. */
static void test_gap(void)
{
  const double dtn = 0.0025, T = 2 * dtn;
  const double r0[6] = {0.1, -0.2, 0.3, 1.0, -2.0, 9.8};
  const double r1[6] = {0.16, -0.2, 0.3, 1.0, -2.9, 9.8};
  bn_guard_cfg c = cfg_plain(400.0);
  bn_guard g;
  bn_sample s, o;
  int i, k;
  double want, ea = 0, ev = 0, sw, sf;
  c.spike_mode = BN_GUARD_SPIKE_OFF;
  bn_guard_init(&g, &c);
  for (k = 0; k < 5; ++k) {
    s = mk(dtn, r0);
    bn_guard_step(&g, &s, &o);
  }
  s = mk(dtn, r1);
  s.dt_s = (bn_real)(3 * dtn);
  check_true("gap flagged", bn_guard_step(&g, &s, &o) == BN_FLAGGED && (g.flags & BN_GUARD_GAP));
  for (i = 0; i < 6; ++i) {
    double got = (double)(i < 3 ? o.dtheta_b[i] : o.dv_b[i - 3]);
    double d = (r1[i] - r0[i]) * T;
    want = r1[i] * dtn + 0.5 * (r0[i] + r1[i]) * T;
    check_near("gap fill: r1 dt + (r0 + r1) T / 2", got, want, 1e-12, RTOL * 10);
    if (i < 3)
      ea = fmax(ea, d * d / 12);
    else
      ev = fmax(ev, d * d / 12);
  }
  sw = (double)c.gap_w_rps * T;
  sf = (double)c.gap_f_mps2 * T;
  check_near("gap attitude variance", (double)g.var_att_rad2, ea + sw * sw, 0, RTOL * 100);
  check_near("gap velocity variance", (double)g.var_vel_m2ps2, ev + sf * sf, 0, RTOL * 100);
  check_near("lost intervals counted", g.n_lost, 2, 0, 0);
  /* the rate form: the increments already cover dt (rate times dt) */
  c.inc_nominal = 0;
  bn_guard_init(&g, &c);
  for (k = 0; k < 5; ++k) {
    s = mk(dtn, r0);
    bn_guard_step(&g, &s, &o);
  }
  s = mk(3 * dtn, r1);
  bn_guard_step(&g, &s, &o);
  want = r1[4] * dtn + 0.5 * (r0[4] + r1[4]) * T;
  check_near("gap fill, rate form", (double)o.dv_b[1], want, 1e-12, RTOL * 10);
  /* flag only */
  c.gap_fill = 0;
  bn_guard_init(&g, &c);
  s = mk(dtn, r0);
  bn_guard_step(&g, &s, &o);
  s = mk(3 * dtn, r1);
  bn_guard_step(&g, &s, &o);
  check_true("gap_fill 0: flagged, passed unchanged, no variance",
             (g.flags & BN_GUARD_GAP) && o.dv_b[1] == s.dv_b[1] && g.var_vel_m2ps2 == 0);
}

/* The worst the limit allows: a suspect at 1.99 x range held back, then a
 * level change arriving with a gap at -1.99 x range, so the held excess and
 * the gap fill add up: what is passed on and the variances stay finite (the
 * fuzzer once found a 1e306 rad spike that overflowed to Inf here). */
static void test_bounded(void)
{
  const double dtn = 0.0025, lim = 2.0 * 1000.0 * PI / 180.0;
  bn_guard_cfg c = cfg_plain(400.0);
  bn_guard g;
  bn_sample s, o;
  double r[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 9.8};
  int k, i, finite = 1;
  bn_guard_init(&g, &c);
  for (k = 0; k < 12; ++k) {
    r[1] = 1e-4 * (k % 3);
    s = mk(dtn, r);
    bn_guard_step(&g, &s, &o);
  }
  r[1] = 0.995 * lim;
  s = mk(dtn, r);
  check_true("a 1.99 x range suspect is taken and held back",
             bn_guard_step(&g, &s, &o) == BN_FLAGGED && (g.flags & BN_GUARD_SPIKE));
  r[1] = -0.995 * lim;
  s = mk(dtn, r);
  s.dt_s = (bn_real)(900.0 * dtn); /* a gap of 899 lost intervals */
  check_true("then a gap at -1.99 x range", bn_guard_step(&g, &s, &o) == BN_FLAGGED);
  for (i = 0; i < 3; ++i) finite = finite && isfinite(o.dtheta_b[i]) && isfinite(o.dv_b[i]);
  check_true("what is passed on is finite", finite);
  check_true("the variances are finite",
             isfinite(g.var_att_rad2) && isfinite(g.var_vel_m2ps2) && g.var_att_rad2 > 0);
}

/* Spikes: a still sensor with a little deterministic dither, one spike, then
 * a step: the spike is removed (output = the window median), the step
 * passes with its integral kept. */
static void test_spike(void)
{
  const double dtn = 0.0025;
  bn_guard_cfg c = cfg_plain(400.0);
  bn_guard g;
  bn_sample s, o;
  double sum_in = 0, sum_out = 0, r[6];
  int k, i;
  for (i = 0; i < 6; ++i) c.noise[i] = BN_R(1e-3);
  bn_guard_init(&g, &c);
  for (k = 0; k < 60; ++k) {
    /* dither +-1e-3 rad/s: median 0.01, MAD 1e-3 */
    for (i = 0; i < 6; ++i) r[i] = (i == 2 ? 0.01 : 0.0) + ((k % 3) - 1) * 1e-3;
    r[5] += 9.8;
    if (k == 20) r[2] += 0.5;  /* a spike of 0.5 rad/s on gyro z (threshold 0.025) */
    if (k >= 40) r[2] += 0.2;  /* a real step of 0.2 rad/s from sample 40 on */
    s = mk(dtn, r);
    bn_guard_step(&g, &s, &o);
    sum_in += (double)s.dtheta_b[2];
    sum_out += (double)o.dtheta_b[2];
    if (k == 20) {
      check_true("spike flagged", (g.flags & BN_GUARD_SPIKE) != 0);
      check_near("spike replaced by the window median", (double)o.dtheta_b[2], 0.01 * dtn, 1e-12,
                 RTOL * 10);
    }
    if (k == 40) check_true("step held back once", (g.flags & BN_GUARD_SPIKE) != 0);
    if (k == 41) check_true("step's second sample passes", (g.flags & BN_GUARD_SPIKE) == 0);
  }
  check_near("spikes confirmed", g.n_spikes, 1, 0, 0);
  check_near("level changes", g.n_levels, 1, 0, 0);
  check_near("suspects", g.n_suspects, 2, 0, 0);
  /* the output lacks exactly the spike's excess over the median: 0.5 rad/s
   * plus that sample's dither (+1e-3 rad/s) over dtn */
  check_near("integral kept but for the spike", sum_out, sum_in - 0.501 * dtn, 1e-12, RTOL * 100);
}

static void test_saturation(void)
{
  const double dtn = 0.0025;
  bn_guard_cfg c = cfg_plain(400.0);
  bn_guard g;
  bn_sample s, o;
  double r[6] = {0, 0, 0, 0, 0, 9.8}, rg = 1000.0 * PI / 180.0, ra = 40 * 9.80665;
  c.spike_mode = BN_GUARD_SPIKE_OFF;
  bn_guard_init(&g, &c);
  s = mk(dtn, r);
  bn_guard_step(&g, &s, &o);
  r[1] = -rg; /* at the range */
  s = mk(dtn, r);
  check_true("gyro at its range: flagged", bn_guard_step(&g, &s, &o) == BN_FLAGGED &&
                                                (g.flags & BN_GUARD_SATURATED));
  check_near("attitude variance (range dt)^2", (double)g.var_att_rad2, rg * dtn * rg * dtn, 0,
             RTOL * 100);
  bn_guard_step(&g, &s, &o); /* clipped twice in a row: sd 2 range dt */
  check_near("second clipped sample adds 3 (range dt)^2", (double)g.var_att_rad2,
             3 * rg * dtn * rg * dtn, 0, RTOL * 100);
  r[1] = 0.0;
  r[3] = 0.999 * ra; /* 0.1 % below: 0.39 m/s^2, far more than 1.5 LSB/dt = 0.037 m/s^2 */
  s = mk(dtn, r);
  bn_guard_step(&g, &s, &o);
  check_true("accelerometer 0.1 % below its range: not flagged", g.flags == 0);
  r[3] = ra;
  s = mk(dtn, r);
  bn_guard_step(&g, &s, &o);
  check_near("velocity variance (range dt)^2", (double)g.var_vel_m2ps2, ra * dtn * ra * dtn, 0,
             RTOL * 100);
  check_near("saturated samples", g.n_saturated, 3, 0, 0);
}

/* The stuck count against a Monte Carlo of the quantizer that carries its
 * residual: at the LN-200 gyro's 400 Hz noise (0.53 LSB) and at 0.8 LSB,
 * offsets on and off the grid, the longest run of one output in 4e5 samples
 * stays below stuck_n at a false-alarm probability of 1e-6 per sample (over
 * 4e5 samples a false alarm would then come with probability 0.4 at most,
 * so the bound is tested where it bites: a model that assumed independent
 * repeats, erf(lsb / (2 sqrt(2 var d))) with var d = 2 sigma^2 + lsb^2/2,
 * gives n = 15 at 0.53 LSB, below the runs of 20 to 22 the Monte Carlo makes),
 * and the repeat frequency is within the bound p. */
static void test_stuck(void)
{
  bn_test_rng rg = {77u, 0, 0.0};
  const double sig[2] = {0.53, 0.8}, off[2] = {0.0, 0.3};
  long k, N = 400000;
  int a, b;
  uint16_t n;
  bn_guard_cfg c = cfg_plain(400.0);
  bn_guard g;
  bn_sample s, o;
  const double r[6] = {0.01, 0, 0, 0, 0, 9.8};
  for (a = 0; a < 2; ++a)
    for (b = 0; b < 2; ++b) {
      double resid = 0, prev = 1e9, n_rep = 0, p;
      long run = 1, longest = 1;
      char label[96];
      for (k = 0; k < N; ++k) {
        double v = off[b] + sig[a] * bn_test_randn(&rg) + resid, q = floor(v + 0.5);
        resid = v - q;
        if (q == prev) {
          n_rep += 1;
          if (++run > longest) longest = run;
        } else {
          run = 1;
        }
        prev = q;
      }
      p = erf(1.0 / (2.0 * sqrt(2.0) * sig[a]));
      n = bn_guard_stuck_count(sig[a], 1.0, 1e-6);
      snprintf(label, sizeof label, "sigma %.2f LSB, offset %.1f: longest run %ld < stuck_n %u",
               sig[a], off[b], longest, (unsigned)n);
      check_true(label, longest < (long)n);
      snprintf(label, sizeof label, "sigma %.2f LSB, offset %.1f: repeat frequency <= p", sig[a],
               off[b]);
      check_near(label, n_rep / (double)(N - 1), 0.5 * p, 0.5 * p, 0);
    }
  check_true("no noise: no test", bn_guard_stuck_count(0.0, 1.0, 1e-9) == 0);
  check_true("noise below half an LSB: no test", bn_guard_stuck_count(0.49, 1.0, 1e-9) == 0);
  c.spike_mode = BN_GUARD_SPIKE_OFF;
  c.stuck_n[3] = 5;
  bn_guard_init(&g, &c);
  for (k = 0; k < 12; ++k) { /* a smooth ramp, then a hold: not a frozen sensor */
    s = mk(0.0025, r);
    s.dv_b[0] = (bn_real)(1e-3 * (double)(k < 6 ? k : 6));
    bn_guard_step(&g, &s, &o);
  }
  check_true("a noise-free channel holding its value is not stuck", g.n_stuck == 0 && g.flags == 0);
  for (k = 0; k < 12; ++k) { /* noise: the sign of the difference alternates */
    s.dv_b[0] = (bn_real)(1e-3 * (double)(k % 2) + 1e-4 * (double)(k % 3));
    bn_guard_step(&g, &s, &o);
  }
  for (k = 1; k <= 8; ++k) {
    s.dv_b[0] = BN_R(0.5);
    bn_guard_step(&g, &s, &o);
    if (k == 4) check_true("4 repeats: not yet stuck", (g.flags & BN_GUARD_STUCK) == 0);
    if (k == 5) check_true("5 repeats: stuck", (g.flags & BN_GUARD_STUCK) != 0);
  }
  check_near("stuck episodes", g.n_stuck, 1, 0, 0);
  check_near("stuck samples", g.n_stuck_samples, 4, 0, 0);
}

/* Bad samples injected into a navigation run (filter, detector, ZUPT):
 * each is refused with its code and the run ends bit-identical to the run
 * without them. */
static bn_nav nav_a, nav_b;

static void test_nav_inject(void)
{
  const double rate = 100.0, dt = 1.0 / rate, lat = 51.0794278 * PI / 180.0, g = 9.8107;
  const double arw = 0.07 * PI / 180 / 60, vrw = 0.07 / 60, we = 7.292115e-5;
  bn_nav_cfg cfg = bn_nav_cfg_default((bn_real)rate);
  bn_nav_state x0;
  bn_real v0[3] = {BN_R(0.0), BN_R(0.0), BN_R(0.0)};
  bn_test_rng r = {99u, 0, 0.0};
  long k, bad_seen = 0, bad_ok = 0;
  int i;
  bn_nav_state_set(&x0, BN_R(0.0), BN_R(0.0), BN_R(1106.6), v0, BN_R(0.0), BN_R(0.0), BN_R(0.3));
  bn_nav_state_set_position(&x0, lat, -114.132858 * PI / 180.0, 1106.6);
  memset(&nav_a, 0, sizeof nav_a);
  memset(&nav_b, 0, sizeof nav_b);
  check_true("nav init", bn_nav_init(&nav_a, &cfg, &x0) == BN_OK &&
                             bn_nav_init(&nav_b, &cfg, &x0) == BN_OK);
  for (k = 0; k < 3000; ++k) {
    bn_sample s;
    double w[3] = {0.0, we * cos(lat), we * sin(lat)}, f[3] = {1e-3, -2e-3, g};
    s.dt_s = (bn_real)dt;
    for (i = 0; i < 3; ++i) {
      s.dtheta_b[i] = (bn_real)(w[i] * dt + arw * sqrt(dt) * bn_test_randn(&r));
      s.dv_b[i] = (bn_real)(f[i] * dt + vrw * sqrt(dt) * bn_test_randn(&r));
    }
    bn_nav_step(&nav_a, &s);
    if (k % 500 == 250) {
      bn_sample b = s;
      bn_status want = BN_E_NANINF;
      switch ((k / 500) % 6) {
        case 0: b.dv_b[2] = (bn_real)NAN; break;
        case 1: b.dtheta_b[0] = (bn_real)INFINITY; break;
        case 2: b.dt_s = BN_R(0.0); want = BN_E_ARG; break;
        case 3: b.dt_s = BN_R(-1.0); want = BN_E_ARG; break;
        case 4: b.dt_s = BN_R(3600.0); want = BN_E_RANGE; break;
        default: b.dtheta_b[1] = (bn_real)1e30; want = BN_E_RANGE; break;
      }
      ++bad_seen;
      if (bn_nav_step(&nav_b, &b) == want) ++bad_ok;
    }
    bn_nav_step(&nav_b, &s);
  }
  check_near("bad samples refused with their codes", (double)bad_ok, (double)bad_seen, 0, 0);
  check_true("ZUPTs ran", nav_a.n_zupt > 0);
  check_true("the run with bad samples equals the run without (bit for bit)",
             memcmp(&nav_a, &nav_b, sizeof nav_a) == 0);
}

int main(void)
{
  test_validation();
  test_gap();
  test_spike();
  test_bounded();
  test_saturation();
  test_stuck();
  test_nav_inject();
  return check_failures();
}
