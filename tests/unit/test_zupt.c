/*
 * test_zupt: the stationary detector on data whose truth is known by
 * construction (here; the simulator's datasets are checked in accuracy
 * tests):
 *  - at rest with LN-200 white noise (ARW 0.07 deg/sqrt(h), VRW 0.07
 *    m/s/sqrt(h)) and biases (1 deg/h, 300 ug), at 400 Hz and at 1 Hz:
 *    stationary from the second block on, no missed block in 10 min;
 *  - vibrating but static: 80-120 Hz sinusoidal acceleration of 1 g
 *    amplitude (the thesis tested 3-40 g p-p), zero mean motion: never
 *    stationary;
 *  - a slow rotation (1 deg/s) at rest otherwise: never stationary;
 *  - a forced schedule overrides the decision;
 *  - the measured noise (noise_f_mps2, noise_w_rps, what noise adaptation
 *    reads): white noise of known sigma on |f| and |w| gives that sigma
 *    (mean variance over 300 blocks within 4 %: its relative sd is
 *    sqrt(2 / (300 (W - 2))) = 0.8 %), and a smooth ramp in |w| and |f|
 *    (a toolface turn starting: 10 deg/s^2, and its lever-arm term) gives
 *    none: the noise is measured about the block's line, not its mean
 *    (the mean-removed estimate would be 0.29 x the ramp's rise).
 * The threshold is chi-square based (bn_zupt.h); the count of missed and
 * false decisions is printed.
 */
#include <math.h>
#include <stdio.h>

#include "borenav/bn_math.h"
#include "borenav/bn_zupt.h"
#include "check.h"
#include "testrng.h"

#define PI 3.14159265358979323846

typedef struct {
  double rate, vib_g, rot_rps;
} scenario;

/* returns the number of blocks declared stationary out of `blocks` */
static int run(const scenario *sc, double T, int *blocks, int *first_stationary)
{
  const double g = 9.81, lat = 51.08 * PI / 180, We = 7.292115e-5;
  const double arw = 0.07 * PI / 180 / 60, vrw = 0.07 / 60;
  const double bg[3] = {4.8e-6, -3e-6, 2e-6}, ba[3] = {2.9e-3, -2e-3, 1e-3};
  double dt = 1.0 / sc->rate;
  bn_zupt z;
  bn_zupt_cfg c = bn_zupt_cfg_default((bn_real)sc->rate, (bn_real)g);
  bn_test_rng r = {12345u, 0, 0.0};
  long k, n = (long)(T * sc->rate);
  int st = 0, nb = 0, i;
  bn_zupt_init(&z, &c);
  *first_stationary = -1;
  for (k = 0; k < n; ++k) {
    bn_sample s;
    double t0 = (double)k * dt, t1 = t0 + dt;
    /* body level, azimuth 0: f = [0,0,g], w = We [0, cos lat, sin lat] */
    double f[3] = {0.0, 0.0, g}, w[3] = {0.0, We * cos(lat), We * sin(lat)};
    s.dt_s = (bn_real)dt;
    for (i = 0; i < 3; ++i) {
      double dv = (f[i] + ba[i]) * dt + vrw * sqrt(dt) * bn_test_randn(&r);
      double dth = (w[i] + bg[i]) * dt + arw * sqrt(dt) * bn_test_randn(&r);
      s.dv_b[i] = (bn_real)dv;
      s.dtheta_b[i] = (bn_real)dth;
    }
    if (sc->vib_g > 0.0) {
      /* exact integral of A sin(2 pi fv t) over the interval, fv = 100 Hz
       * on the axis (z) and 80 Hz, 120 Hz laterally at a third of it */
      double fq[3] = {80.0, 120.0, 100.0}, A[3] = {sc->vib_g * g / 3, sc->vib_g * g / 3, sc->vib_g * g};
      for (i = 0; i < 3; ++i) {
        double om = 2 * PI * fq[i];
        s.dv_b[i] += (bn_real)(A[i] * (cos(om * t0) - cos(om * t1)) / om);
      }
    }
    if (sc->rot_rps > 0.0) s.dtheta_b[2] += (bn_real)(sc->rot_rps * dt);
    if (bn_zupt_step(&z, &s) == 1) {
      if (z.stationary) {
        ++st;
        if (*first_stationary < 0) *first_stationary = nb;
      }
      ++nb;
    }
  }
  *blocks = nb;
  return st;
}

/* Feeds `nblk` blocks of |f| = g + af j dt + sf n, |w| = w0 + aw j dt + sw n
 * (n unit normal, j the sample index in the block, restarting each block) and
 * returns the mean over blocks of noise_f^2 and noise_w^2. */
static void noise_run(double rate, int nblk, double af, double sf, double w0, double aw,
                      double sw, double *vf, double *vw)
{
  const double g = 9.81;
  double dt = 1.0 / rate;
  bn_zupt z;
  bn_zupt_cfg c = bn_zupt_cfg_default((bn_real)rate, (bn_real)g);
  bn_test_rng r = {2027u, 0, 0.0};
  int b = 0, j = 0;
  *vf = *vw = 0.0;
  bn_zupt_init(&z, &c);
  while (b < nblk) {
    bn_sample s;
    double f = g + af * j * dt + sf * bn_test_randn(&r);
    double w = w0 + aw * j * dt + sw * bn_test_randn(&r);
    s.dt_s = (bn_real)dt;
    s.dv_b[0] = s.dv_b[1] = BN_R(0.0);
    s.dtheta_b[0] = s.dtheta_b[1] = BN_R(0.0);
    s.dv_b[2] = (bn_real)(f * dt);
    s.dtheta_b[2] = (bn_real)(w * dt);
    ++j;
    if (bn_zupt_step(&z, &s) == 1) {
      *vf += (double)z.noise_f_mps2 * (double)z.noise_f_mps2;
      *vw += (double)z.noise_w_rps * (double)z.noise_w_rps;
      ++b;
      j = 0;
    }
  }
  *vf /= nblk;
  *vw /= nblk;
}

int main(void)
{
  int nb, first, st;
  scenario rest400 = {400.0, 0.0, 0.0}, rest1 = {1.0, 0.0, 0.0};
  scenario vib = {400.0, 1.0, 0.0}, rot = {400.0, 0.0, PI / 180.0};
  st = run(&rest400, 600.0, &nb, &first);
  printf("rest 400 Hz: %d of %d blocks stationary, first at block %d\n", st, nb, first);
  check_true("rest 400 Hz: stationary from block 1 (enter after 2 blocks)", first == 1);
  check_near("rest 400 Hz: missed stationary blocks (after entry)", (double)(nb - 1 - st), 0.0, 0.0, 0.0);
  st = run(&rest1, 600.0, &nb, &first);
  printf("rest 1 Hz (5-sample blocks): %d of %d blocks stationary, first at block %d\n", st, nb, first);
  check_true("rest 1 Hz: stationary from block 1", first == 1);
  /* at 1 Hz a 5-sample block is short; the z = 5 margin leaves a false
   * alarm probability far below 1/120 blocks */
  check_near("rest 1 Hz: missed stationary blocks", (double)(nb - 1 - st), 0.0, 0.0, 0.0);
  st = run(&vib, 600.0, &nb, &first);
  printf("vibrating 1 g at 80-120 Hz, static: %d of %d blocks stationary\n", st, nb);
  check_near("vibrating static: false stationary blocks", (double)st, 0.0, 0.0, 0.0);
  st = run(&rot, 120.0, &nb, &first);
  printf("rotating 1 deg/s: %d of %d blocks stationary\n", st, nb);
  check_near("rotating 1 deg/s: false stationary blocks", (double)st, 0.0, 0.0, 0.0);
  {
    /* white noise: 0.01 m/s^2 and 0.01 rad/s per sample at 400 Hz, about
     * g and 0.5 rad/s (a magnitude near zero would fold the noise) */
    double vf, vw, sf = 0.01, sw = 0.01;
    noise_run(400.0, 300, 0.0, sf, 0.5, 0.0, sw, &vf, &vw);
    printf("white noise: measured sigma f %.5f m/s^2, w %.5f rad/s (true %.5f, %.5f)\n",
           sqrt(vf), sqrt(vw), sf, sw);
    check_near("white noise: measured |f| variance / true", vf / (sf * sf), 1.0, 0.04, 0.0);
    check_near("white noise: measured |w| variance / true", vw / (sw * sw), 1.0, 0.04, 0.0);
  }
  {
    /* a ramp: |w| rising 10 deg/s^2 from the Earth rate (a 0.25 s block:
     * 2.5 deg/s), |f| 0.5 m/s^2/s. Without noise what is measured is
     * rounding only. Bound: 2 % of the detector's own per-sample sigma (what
     * noise adaptation divides by, nav.c; in quadrature with the sensor's
     * noise it adds 0.02 % to that ratio); float's one-pass sums leave
     * 0.12 % (|f|) and 1.07 % (|w|), double 1e-8. With the sensor's noise
     * added, the measured variance is the sensor's (4 %, as above). The
     * mean-removed estimate was 0.29 of the rise: 5x (|f|) and 31x (|w|)
     * the per-sample sigma, taken for vibration. */
    double vf, vw, aw = 10.0 * PI / 180.0, af = 0.5, Tb = 0.25, sfs, sws;
    bn_zupt_cfg c = bn_zupt_cfg_default(BN_R(400.0), BN_R(9.81));
    sfs = (double)c.sf_mps2;
    sws = (double)c.sw_rps;
    noise_run(400.0, 20, af, 0.0, 7.292115e-5, aw, 0.0, &vf, &vw);
    printf("ramp: measured sigma f %.3g m/s^2 (rise %.3g, sensor %.3g), w %.3g rad/s "
           "(rise %.3g, sensor %.3g)\n", sqrt(vf), af * Tb, sfs, sqrt(vw), aw * Tb, sws);
    check_near("ramp: measured |f| noise / sensor sigma", sqrt(vf) / sfs, 0.0, 0.02, 0.0);
    check_near("ramp: measured |w| noise / sensor sigma", sqrt(vw) / sws, 0.0, 0.02, 0.0);
    noise_run(400.0, 300, af, sfs, 0.1, aw, sws, &vf, &vw);
    printf("ramp + sensor noise: measured / sensor sigma f %.4f, w %.4f\n", sqrt(vf) / sfs,
           sqrt(vw) / sws);
    check_near("ramp + noise: measured |f| variance / sensor's", vf / (sfs * sfs), 1.0, 0.04, 0.0);
    check_near("ramp + noise: measured |w| variance / sensor's", vw / (sws * sws), 1.0, 0.04, 0.0);
  }
  {
    bn_zupt z;
    bn_zupt_cfg c = bn_zupt_cfg_default(BN_R(400.0), BN_R(9.81));
    bn_zupt_init(&z, &c);
    bn_zupt_force(&z, BN_ZUPT_FORCE_STATIONARY);
    check_true("schedule: forced stationary", z.stationary == 1);
    bn_zupt_force(&z, BN_ZUPT_FORCE_MOVING);
    check_true("schedule: forced moving", z.stationary == 0);
  }
  return check_failures();
}
