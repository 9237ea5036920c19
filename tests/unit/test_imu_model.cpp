// test_imu_model.cpp: each error term of cli/imu_model on its own, against
// the closed form of what the term must do (oracles: the exact stationary
// input of imu_static.h, the drawn per-run values the model reports, and the
// statistics of the configured distributions).  Statistical tolerances are
// stated as multiples of the estimator's standard error.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "bandlimited.h"
#include "check.h"
#include "imu_model.h"
#include "imu_static.h"

using bn::imu_conditions;
using bn::imu_model;
using bn::imu_output;
using bn::imu_spec;

static const double kDph = imu_test::kPi / 180.0 / 3600.0;  // deg/h in rad/s
static const double kUg = 1e-6 * 9.80665;                      // ug in m/s^2

struct stats {
  double n = 0, s = 0, s2 = 0;
  void add(double x) { n += 1, s += x, s2 += x * x; }
  double mean() const { return s / n; }
  double sd() const { return std::sqrt(s2 / n - mean() * mean()); }
};

int main()
{
  bn_check_verbose = 1;
  double C[3][3];
  imu_test::level_north(C);
  const double lat = 51.0794278 * imu_test::kPi / 180.0;
  const imu_test::static_input in = imu_test::stationary(C, lat, 1106.6);
  double xth[3], xv[3];
  const double dt = 0.0025;
  for (int i = 0; i < 3; ++i) xth[i] = in.w_b[i] * dt, xv[i] = in.f_b[i] * dt;
  imu_conditions still;

  // ideal: the exact increments, bit for bit.
  {
    imu_spec s;
    imu_model m(s, 1);
    bool same = true;
    for (int k = 0; k < 1000; ++k) {
      imu_output o = m.apply(xth, xv, dt, (k + 1) * dt, still);
      same = same && !std::memcmp(o.dtheta, xth, sizeof xth) && !std::memcmp(o.dv, xv, sizeof xv) &&
             !o.dropped && !o.spike && !o.saturated;
    }
    check_true("ideal spec passes the exact increments unchanged", same);
  }

  // determinism and stream independence on the full ln200 spec
  {
    imu_spec ln;
    bn::imu_spec_builtin("ln200", ln);
    imu_model a(ln, 99), b(ln, 99), c(ln, 100);
    bool same = true, differ = false;
    for (int k = 0; k < 2000; ++k) {
      imu_output oa = a.apply(xth, xv, dt, (k + 1) * dt, still);
      imu_output ob = b.apply(xth, xv, dt, (k + 1) * dt, still);
      imu_output oc = c.apply(xth, xv, dt, (k + 1) * dt, still);
      same = same && !std::memcmp(oa.dtheta, ob.dtheta, sizeof oa.dtheta) &&
             !std::memcmp(oa.dv, ob.dv, sizeof oa.dv);
      // NOLINTNEXTLINE(bugprone-suspicious-string-compare): nonzero = the bytes differ, as meant
      differ = differ || std::memcmp(oa.dtheta, oc.dtheta, sizeof oa.dtheta);
    }
    check_true("same seed: same bytes", same);
    check_true("other seed: other noise", differ);
    // white noise off: the turn-on bias and the Gauss-Markov path unchanged
    imu_spec nw = ln;
    nw.gyro.white_on = false;
    imu_model d(ln, 99), e(nw, 99);
    bool gm_same = true;
    for (int k = 0; k < 500; ++k) {
      d.apply(xth, xv, dt, (k + 1) * dt, still);
      e.apply(xth, xv, dt, (k + 1) * dt, still);
      gm_same = gm_same && d.gyro_truth().gm[0] == e.gyro_truth().gm[0];
    }
    check_true("switching white noise off leaves the GM path unchanged",
               gm_same && d.gyro_truth().bias[1] == e.gyro_truth().bias[1]);
  }

  // turn-on bias: output - exact = b0 dt; b0 ~ N(0, sigma^2) over seeds
  // (2000 seeds: the sample sd has a standard error of 1.6 %; 5 % allowed)
  {
    imu_spec s;
    s.gyro.bias_on = s.accel.bias_on = true;
    s.gyro.bias_sigma[0] = s.gyro.bias_sigma[1] = s.gyro.bias_sigma[2] = 1.0;
    for (double &v : s.accel.bias_sigma) v = 300.0;
    stats gb, ab;
    double worst = 0;
    for (int seed = 0; seed < 2000; ++seed) {
      imu_model m(s, static_cast<std::uint64_t>(seed));
      imu_output o = m.apply(xth, xv, dt, dt, still);
      for (int i = 0; i < 3; ++i) {
        gb.add(m.gyro_truth().bias[i] / kDph);
        ab.add(m.accel_truth().bias[i] / kUg);
        worst = std::fmax(worst, std::fabs(o.dtheta[i] - xth[i] - m.gyro_truth().bias[i] * dt));
      }
    }
    check_near("turn-on bias applied as b0 dt (rad)", worst, 0, 1e-18, 0);
    check_near("gyro turn-on bias sd over seeds (deg/h)", gb.sd(), 1.0, 0, 0.05);
    check_near("gyro turn-on bias mean over seeds (deg/h)", gb.mean(), 0, 5 * 1.0 / std::sqrt(6000.0), 0);
    check_near("accel turn-on bias sd over seeds (ug)", ab.sd(), 300.0, 0, 0.05);
  }

  // scale factor and misalignment: y = (I + S + M) x exactly
  {
    imu_spec s;
    s.gyro.scale_on = s.gyro.misalign_on = s.accel.scale_on = s.accel.misalign_on = true;
    for (int i = 0; i < 3; ++i) {
      s.gyro.scale_sigma_ppm[i] = 100;
      s.accel.scale_sigma_ppm[i] = 500;
      s.gyro.misalign_sigma_urad[i] = s.accel.misalign_sigma_urad[i] = 50;
    }
    imu_model m(s, 7);
    const double x[3] = {0.01, -0.02, 0.03}, f[3] = {0.5, 0.2, -9.8 * dt};
    imu_output o = m.apply(x, f, dt, dt, still);
    double eg = 0, ea = 0;
    for (int i = 0; i < 3; ++i) {
      double yg = x[i] * (1 + m.gyro_truth().scale[i]), ya = f[i] * (1 + m.accel_truth().scale[i]);
      for (int j = 0; j < 3; ++j) {
        yg += m.gyro_truth().misalign[i][j] * x[j];
        ya += m.accel_truth().misalign[i][j] * f[j];
      }
      eg = std::fmax(eg, std::fabs(o.dtheta[i] - yg));
      ea = std::fmax(ea, std::fabs(o.dv[i] - ya));
    }
    check_near("gyro (I+S+M)x (rad)", eg, 0, 1e-17, 0);
    check_near("accel (I+S+M)x (m/s)", ea, 0, 1e-16, 0);
    check_true("diagonal of M is zero", m.gyro_truth().misalign[1][1] == 0.0);
  }

  // white noise: per-sample sd of the increment = ARW sqrt(dt) (10^5
  // samples: standard error of the sd 0.22 %; 1 % allowed)
  {
    imu_spec s;
    s.gyro.white_on = s.accel.white_on = true;
    for (int i = 0; i < 3; ++i) s.gyro.random_walk[i] = 0.07, s.accel.random_walk[i] = 0.07;
    imu_model m(s, 3);
    stats g, a;
    for (int k = 0; k < 100000; ++k) {
      imu_output o = m.apply(xth, xv, dt, (k + 1) * dt, still);
      g.add(o.dtheta[0] - xth[0]);
      a.add(o.dv[2] - xv[2]);
    }
    const double want_g = 0.07 * imu_test::kPi / 180.0 / 60.0 * std::sqrt(dt);
    check_near("gyro white: sd of dtheta (rad)", g.sd(), want_g, 0, 0.01);
    check_near("accel white: sd of dv (m/s)", a.sd(), 0.07 / 60.0 * std::sqrt(dt), 0, 0.01);
    // the thesis's Table 3.1 form: sd of 1 s averages = VRW/60 = 0.00117 m/s^2
    check_near("accel white: sd of 1 s averages (m/s^2)", a.sd() / std::sqrt(dt), 0.07 / 60.0, 0, 0.01);
  }

  // Gauss-Markov: steady-state sd sigma, lag-1 correlation phi = exp(-dt/tau)
  // (dt = 1 s, tau = 10 s, 2*10^5 samples: ~10^4 correlation times, sd
  // standard error ~1 %; 4 % allowed; phi standard error ~0.001)
  {
    imu_spec s;
    s.gyro.instability_on = true;
    for (int i = 0; i < 3; ++i) s.gyro.instability_sigma[i] = 2.0, s.gyro.instability_tau_s[i] = 10.0;
    imu_model m(s, 5);
    stats b;
    double c1 = 0, prev = 0;
    const int n = 200000;
    for (int k = 0; k < n; ++k) {
      imu_output o = m.apply(xth, xv, 1.0, k + 1.0, still);
      double x = (o.dtheta[1] - xth[1]) / kDph;  // the bias over the 1 s sample
      b.add(x);
      if (k) c1 += x * prev;
      prev = x;
    }
    check_near("GM steady-state sd (deg/h)", b.sd(), 2.0, 0, 0.04);
    check_near("GM lag-1 correlation", (c1 / (n - 1) - b.mean() * b.mean()) / (b.sd() * b.sd()),
               std::exp(-0.1), 0.01, 0);
  }

  // quantization with the residual carried: outputs on the LSB grid, the
  // cumulative output within LSB/2 of the cumulative input at every sample
  {
    imu_spec s;
    s.gyro.quant_on = s.accel.quant_on = true;
    for (int i = 0; i < 3; ++i) s.gyro.lsb[i] = std::ldexp(1.0, -19), s.accel.lsb[i] = std::ldexp(1.0, -14);
    imu_model m(s, 1);
    double cum_in = 0, cum_out = 0, worst = 0, cum_naive = 0;
    bool grid = true;
    for (int k = 0; k < 400 * 600; ++k) {
      imu_output o = m.apply(xth, xv, dt, (k + 1) * dt, still);
      cum_in += xth[1];
      cum_out += o.dtheta[1];
      cum_naive += std::nearbyint(xth[1] / s.gyro.lsb[1]) * s.gyro.lsb[1];
      worst = std::fmax(worst, std::fabs(cum_out - cum_in));
      double q = o.dv[2] / s.accel.lsb[2];
      grid = grid && q == std::nearbyint(q);
    }
    check_near("quantized angle: max |sum out - sum in| / LSB", worst / s.gyro.lsb[1], 0, 0.5 + 1e-6, 0);
    check_true("accel output on the LSB grid", grid);
    // without the carried residual the error would grow (here by the
    // rounding of each 1.2e-7 rad increment to 0 or 1 LSB): the model's must not
    std::printf("   10 min: residual-carried error %.3g LSB, naive rounding error %.3g LSB\n",
                worst / s.gyro.lsb[1], std::fabs(cum_naive - cum_in) / s.gyro.lsb[1]);
    check_true("naive rounding drifts by > 100 LSB (the error a carried residual avoids)",
               std::fabs(cum_naive - cum_in) / s.gyro.lsb[1] > 100);
  }

  // saturation at 1000 deg/s and 40 g
  {
    imu_spec s;
    bn::imu_spec_builtin("ln200", s);
    imu_spec sat;
    sat.gyro.range_on = sat.accel.range_on = true;
    for (int i = 0; i < 3; ++i) sat.gyro.range[i] = 1000, sat.accel.range[i] = 40;
    imu_model m(sat, 1);
    const double big[3] = {1500.0 * imu_test::kPi / 180 * dt, -2000.0 * imu_test::kPi / 180 * dt, 0.1 * dt};
    const double f[3] = {50 * 9.80665 * dt, 1.0 * dt, -45 * 9.80665 * dt};
    imu_output o = m.apply(big, f, dt, dt, still);
    check_true("saturated flag", o.saturated);
    check_near("gyro x clipped to +1000 deg/s", o.dtheta[0] / dt * 180 / imu_test::kPi, 1000, 1e-9, 0);
    check_near("gyro y clipped to -1000 deg/s", o.dtheta[1] / dt * 180 / imu_test::kPi, -1000, 1e-9, 0);
    check_near("gyro z in range, unchanged", o.dtheta[2], big[2], 0, 0);
    check_near("accel x clipped to 40 g", o.dv[0] / dt / 9.80665, 40, 1e-9, 0);
    check_near("accel z clipped to -40 g", o.dv[2] / dt / 9.80665, -40, 1e-9, 0);
    imu_output o2 = m.apply(xth, xv, dt, 2 * dt, still);
    check_true("in range: no flag", !o2.saturated);
  }

  // Vibration on the ln200 defaults: at the reference level (4 g p-p on X)
  // the 400 Hz output sd grows by 800 (noise only, quantization off so the
  // reference is the white noise's sd; the parasitic oscillation is
  // 80-120 Hz, its integral bounded); the mean shift of each onset is
  // N(0, (40 deg/h * L / 20 g)^2) and is gone when the vibration stops.
  {
    imu_spec s;
    bn::imu_spec_builtin("ln200", s);
    s.gyro.quant_on = s.accel.quant_on = false;
    s.gyro.bias_on = s.gyro.instability_on = s.gyro.scale_on = s.gyro.misalign_on = false;
    s.accel.bias_on = s.accel.instability_on = s.accel.scale_on = s.accel.misalign_on = false;
    imu_conditions vib;
    vib.vibrating = true;
    vib.vib_g_pp[0] = 4.0, vib.vib_g_pp[1] = 4.0, vib.vib_g_pp[2] = 22.0;
    imu_model m(s, 11);
    stats st[2], vb[2];
    for (int k = 0; k < 400 * 60; ++k) {  // 60 s still
      imu_output o = m.apply(xth, xv, dt, (k + 1) * dt, still);
      st[0].add(o.dtheta[0] / dt);
      st[1].add(o.dv[2] / dt);
    }
    double shift0 = 0;
    for (int k = 400 * 60; k < 400 * 120; ++k) {  // 60 s vibrating
      imu_output o = m.apply(xth, xv, dt, (k + 1) * dt, vib);
      vb[0].add(o.dtheta[0] / dt);
      vb[1].add(o.dv[2] / dt);
      shift0 = m.gyro_truth().vib_shift[0];
    }
    // sd of 400 Hz samples: standard error ~0.5 % each; 800 allowed +-5 %
    // (the band-limited oscillation's sample rms over 60 s is within ~1 %)
    check_near("vibrating / still gyro X sd at 400 Hz (4 g p-p)", vb[0].sd() / st[0].sd(), 800, 0, 0.05);
    check_near("vibrating / still accel Z sd at 400 Hz (22 g p-p)", vb[1].sd() / st[1].sd(), 210, 0, 0.05);
    check_near("mean shift during vibration = its drawn value (deg/h)", (vb[0].mean() - in.w_b[0]) / kDph,
               shift0 / kDph, 2.0 * 800 * 4.2 / std::sqrt(60.0 * 400) / 20 + 1.0, 0);
    imu_output after = m.apply(xth, xv, dt, 120.0025, still);
    (void)after;
    check_near("shift gone after vibration", m.gyro_truth().vib_shift[0], 0, 0, 0);
    // mean shifts over many onsets: sd = 40 deg/h * L / 20 g p-p
    stats sh[3];
    imu_model m2(s, 12);
    imu_conditions lat_vib;
    lat_vib.vibrating = true;
    lat_vib.vib_g_pp[0] = lat_vib.vib_g_pp[1] = 20.0, lat_vib.vib_g_pp[2] = 40.0;
    double corr = 0;
    for (int seg = 0; seg < 3000; ++seg) {
      m2.apply(xth, xv, dt, seg * 2 * dt + dt, lat_vib);
      for (int i = 0; i < 3; ++i) sh[i].add(m2.gyro_truth().vib_shift[i] / kDph);
      corr += m2.gyro_truth().vib_shift[0] * m2.gyro_truth().vib_shift[1] / (kDph * kDph);
      m2.apply(xth, xv, dt, seg * 2 * dt + 2 * dt, still);
    }
    // 3000 onsets: sd standard error 1.3 %; 5 % allowed
    check_near("gyro shift sd over onsets at 20 g p-p (deg/h)", sh[1].sd(), 40.0, 0, 0.05);
    check_near("gyro Z shift sd over onsets at 40 g p-p (deg/h)", sh[2].sd(), 40.0, 0, 0.05);
    check_near("X-Y shift correlation (uncorrelated)", corr / 3000 / (sh[0].sd() * sh[1].sd()), 0,
               5 / std::sqrt(3000.0), 0);
  }

  // Pitch and roll recover: the parasitic oscillation integrates to a
  // bounded velocity (and angle), it does not accumulate.  Same seed with the
  // vibration term on and off: the white noise streams are shared, so the
  // difference is the oscillation alone.  Bound on its integral:
  // amp * sqrt(2/K) * sum_k 2/w_k <= amp * sqrt(2/K) * K * 2 / (2 pi 80 Hz).
  {
    imu_spec s;
    bn::imu_spec_builtin("ln200", s);
    imu_spec off = s;
    off.accel.vib_on = off.gyro.vib_on = false;
    imu_model a(s, 21), b(off, 21);
    imu_conditions vib;
    vib.vibrating = true;
    vib.vib_g_pp[0] = vib.vib_g_pp[1] = 6, vib.vib_g_pp[2] = 20;
    double cum = 0, worst = 0, at_stop = 0, worst_after = 0;
    const int n_vib = 400 * 120, n_all = 400 * 240;
    for (int k = 0; k < n_all; ++k) {
      const imu_conditions &c = k < n_vib ? vib : still;
      imu_output oa = a.apply(xth, xv, dt, (k + 1) * dt, c), ob = b.apply(xth, xv, dt, (k + 1) * dt, c);
      cum += oa.dv[2] - ob.dv[2];
      if (k < n_vib) worst = std::fmax(worst, std::fabs(cum));
      if (k == n_vib - 1) at_stop = cum;
      if (k >= n_vib) worst_after = std::fmax(worst_after, std::fabs(cum - at_stop));
    }
    // rms of the 400 Hz parasitic samples at 20 g p-p: sqrt(G^2-1) sigma_400 L/L_ref
    const double sigma400 = 0.07 / 60.0 * 20.0;
    const double amp = std::sqrt(210.0 * 210.0 - 1) * sigma400 * 20.0 / 22.0 / 0.9;
    const double bound = amp * std::sqrt(2.0 / 32) * 32 * 2 / (2 * imu_test::kPi * 80) + 2 * 6.1e-5;
    std::printf("   parasitic accel z: max |integral| %.4g m/s over 2 min of vibration (bound %.3g)\n",
                worst, bound);
    check_near("accel z parasitic velocity stays bounded (m/s)", worst, 0, bound, 0);
    // after the vibration: nothing more accumulates (quantization of the
    // two runs' residuals differ by at most an LSB each)
    check_near("nothing accumulates after the vibration (m/s)", worst_after, 0, 2 * 6.1e-5, 0);
  }

  // Temperature: accelerometer bias = 100 ug per (deg C/min) of gradient
  // (the 10 and 1.5 deg C/min cases of thesis section 3.4); gyro noise sd
  // factor 1 + 0.01 (T - 22 deg C)
  {
    imu_spec s;
    bn::imu_spec_builtin("ln200", s);
    imu_spec t;  // the temperature terms alone, plus the gyro white noise
    t.accel.temp_on = t.gyro.temp_on = t.gyro.white_on = true;
    for (int i = 0; i < 3; ++i) {
      t.accel.temp_bias_per_degC_per_min[i] = s.accel.temp_bias_per_degC_per_min[i];
      t.gyro.temp_noise_per_degC[i] = s.gyro.temp_noise_per_degC[i];
      t.gyro.random_walk[i] = 0.07;
    }
    imu_model m(t, 2);
    for (double rate : {10.0, 1.5}) {
      imu_conditions c;
      c.temp_degC = 40;
      c.temp_rate_degC_per_min = rate;
      imu_output o = m.apply(xth, xv, dt, dt, c);
      char lab[96];
      std::snprintf(lab, sizeof lab, "accel bias at %.1f deg C/min (ug)", rate);
      check_near(lab, (o.dv[0] - xv[0]) / dt / kUg, 100.0 * rate, 1e-6, 0);
    }
    stats cold, hot;
    imu_conditions c22, c75;
    c22.temp_degC = 22;
    c75.temp_degC = 75;
    for (int k = 0; k < 100000; ++k) {
      cold.add(m.apply(xth, xv, dt, dt, c22).dtheta[2]);
      hot.add(m.apply(xth, xv, dt, dt, c75).dtheta[2]);
    }
    check_near("gyro noise sd 75 deg C / 22 deg C", hot.sd() / cold.sd(), 1.53, 0, 0.015);
  }

  // acquisition board: drop and spike rates (10^6 samples at p = 1e-3:
  // binomial sd 3 %; 15 % allowed), spike amplitude
  {
    imu_spec s;
    s.drop_on = s.spike_on = true;
    s.drop_rate = 1e-3;
    s.spike_rate = 1e-3;
    s.spike_gyro_dps = 5.0;
    s.spike_accel_mps2 = 2.0;
    imu_model m(s, 4);
    long drops = 0, spikes = 0;
    bool amp_ok = true;
    for (int k = 0; k < 1000000; ++k) {
      imu_output o = m.apply(xth, xv, dt, (k + 1) * dt, still);
      drops += o.dropped;
      if (o.spike) {
        ++spikes;
        double dg = 0, da = 0;
        for (int i = 0; i < 3; ++i)
          dg += std::fabs(o.dtheta[i] - xth[i]), da += std::fabs(o.dv[i] - xv[i]);
        amp_ok = amp_ok && (std::fabs(dg / dt - 5.0 * imu_test::kPi / 180) < 1e-9 ||
                            std::fabs(da / dt - 2.0) < 1e-9);
      }
    }
    check_near("drop rate", drops / 1e6, 1e-3, 0, 0.15);
    check_near("spike rate", spikes / 1e6, 1e-3, 0, 0.15);
    check_true("each spike is one channel at the configured amplitude", amp_ok);
  }

  // band-limited signal: v' = a (central difference), exact integral,
  // time rms, band
  {
    bn::rng g(8);
    bn::bandlimited b(g, 3.0, 80, 120);
    const double h = 1e-6;
    double worst = 0, ms = 0;
    const int n = 200000;
    for (int k = 0; k < n; ++k) {
      double t = k * 1e-3 + 0.123;
      worst = std::fmax(worst, std::fabs((b.v(t + h) - b.v(t - h)) / (2 * h) - b.a(t)));
      worst = std::fmax(worst, std::fabs((b.x(t + h) - b.x(t - h)) / (2 * h) - b.v(t)) * 600);
      ms += b.a(t) * b.a(t);
    }
    // central difference error h^2/6 |a'''| ~ 1e-12 * (2 pi 120)^2 * 3 rms * 4
    check_near("bandlimited: v' = a, x' = v", worst, 0, 1e-5, 0);
    check_near("bandlimited rms over 200 s", std::sqrt(ms / n), 3.0, 0, 0.03);
    check_near("rms_from_pp(2 sqrt 2)", bn::bandlimited::rms_from_pp(2 * std::sqrt(2.0)), 1.0, 1e-15, 0);
  }
  return check_failures();
}
