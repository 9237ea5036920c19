// bench_flp_thesis: the thesis's section 3.1.2 (FLP on static LN-200 data)
// reproduced on simulated 1 Hz data, measured honestly (docs/flp.md).
//
// Data: a level LN-200 at the thesis's lab (lat 51.0794278 deg, azimuth
// 97.675 deg), 48 h of 1 Hz averages: gyro = Earth rate + bias + white
// noise of ARW 0.07 deg/sqrt(h) (2.04e-5 rad/s per 1 s sample);
// accelerometer = gravity + bias + white noise of 0.001 m/s^2 per 1 s sample
// (Table 3.1's standard deviations).  The simulator and IMU-model branches
// had not landed on main: the noise here is white only (no bias
// instability, no quantisation spikes).
//
// Filters: M = 50 and 300;
//   thesis: LMS, no mean removal, mu = 1/(lambda_max + lambda_min) of the
//           tap-input autocorrelation estimated from the first 1200 s
//           (flp_tools.h);
//   nlms:   borenav's default form: NLMS mu = 0.01, running mean removed.
// Measured over the last 40 h: per-sample standard deviation in and out
// (what the thesis's "ARW" and "uncertainty" figures most likely were), the
// Allan-deviation ARW sigma_A(tau) sqrt(tau) at tau = 1 s and 3000 s, the
// weight sum (DC gain), and what the filtered means do to gyrocompassing.
// Then learning curves (ensemble-mean squared prediction error) for mu,
// 0.2 mu and 0.1 mu at M = 50 (thesis Fig. 3.4), and alignment accuracy
// against the prediction of bn_align_predict.
// A second table repeats the FLP part on the project's LN-200 error model
// (cli/imu_model.h: with Gauss-Markov instability and quantization).
// Run: cmake --build build/dbl --target bench   (or build/dbl/tests/bench_flp_thesis; 25 s)
#include <cmath>
#include <cstdio>
#include <vector>

#include "borenav/bn_align.h"
#include "borenav/bn_flp.h"
#include "flp_tools.h"
#include "imu_model.h"
#include "test_rng.h"

namespace {

const double kPi = 3.14159265358979323846, kDeg = kPi / 180.0, kWe = 7.292115e-5;
const double kLat = 51.0794278 * kDeg, kAz = 97.675 * kDeg, kG = 9.8082498;
const double kSdGyro = 0.07 * kDeg / 60.0;  // rad/s per 1 s sample
const double kSdAcc = 0.001;                // m/s^2 per 1 s sample
const long kN = 48 * 3600, kEst = 1200;
long kSkip = 8 * 3600;  // statistics start here (the IMU-model run is shorter)

struct channel {
  const char *name;
  double mean, sd;
  bool gyro;
};

struct result {
  double sd_in, sd_out, mean_in, mean_out, adev1_in, adev1_out, adevL_in, adevL_out, adevX_in,
      adevX_out, wsum, mu;
  bool diverged;
};

std::vector<double> make(const channel &c, unsigned long long seed)
{
  test_rng r;
  test_rng_seed(&r, seed);
  std::vector<double> x(kN);
  for (double &v : x) v = c.mean + c.sd * test_rng_normal(&r);
  return x;
}

void stats(const std::vector<double> &x, long from, double &mean, double &sd)
{
  double s = 0, s2 = 0;
  long n = 0;
  for (long k = from; k < static_cast<long>(x.size()); ++k) {
    s += x[k];
    ++n;
  }
  mean = s / n;
  for (long k = from; k < static_cast<long>(x.size()); ++k) s2 += (x[k] - mean) * (x[k] - mean);
  sd = std::sqrt(s2 / (n - 1));
}

result run(const std::vector<double> &x, int M, bool thesis, double mu_scale = 1.0)
{
  result r{};
  std::vector<bn_real> w(M), h(2 * M);
  bn_flp f;
  bn_flp_cfg c = bn_flp_cfg_default(static_cast<uint16_t>(M));
  if (thesis) {
    std::vector<double> head(x.begin(), x.begin() + kEst);
    bn::flp_eigen e = bn::flp_estimate(head, M, false);
    c.normalized = 0;
    c.mean_mode = BN_FLP_MEAN_NONE;
    c.mu = static_cast<bn_real>(e.mu_thesis * mu_scale);
    r.mu = e.mu_thesis * mu_scale;
  } else {
    c.mu = static_cast<bn_real>(0.01 * mu_scale);
    c.mean_window = 3600;
    r.mu = 0.01 * mu_scale;
  }
  bn_flp_init(&f, &c, w.data(), h.data());
  std::vector<double> y(x.size());
  double ws = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    bn_real o;
    if (bn_flp_step(&f, static_cast<bn_real>(x[k]), &o, nullptr) == BN_E_STATE) r.diverged = true;
    y[k] = static_cast<double>(o);
    if (static_cast<long>(k) >= kSkip) ws += static_cast<double>(bn_flp_weight_sum(&f));
  }
  r.wsum = ws / static_cast<double>(static_cast<long>(x.size()) - kSkip);
  stats(x, kSkip, r.mean_in, r.sd_in);
  if (r.diverged) return r;
  stats(y, kSkip, r.mean_out, r.sd_out);
  std::vector<double> xs(x.begin() + kSkip, x.end()), ys(y.begin() + kSkip, y.end());
  r.adev1_in = bn::allan_deviation(xs, 1.0, 1);
  r.adev1_out = bn::allan_deviation(ys, 1.0, 1);
  r.adevL_in = bn::allan_deviation(xs, 1.0, 3000) * std::sqrt(3000.0);
  r.adevL_out = bn::allan_deviation(ys, 1.0, 3000) * std::sqrt(3000.0);
  r.adevX_in = bn::allan_deviation(xs, 1.0, 20000) * std::sqrt(20000.0);
  r.adevX_out = bn::allan_deviation(ys, 1.0, 20000) * std::sqrt(20000.0);
  return r;
}

// rad/s/sqrt(Hz) -> deg/sqrt(h): x [rad/s * sqrt(s)] / kDeg * 60
double arw(double rad_rs) { return rad_rs / kDeg * 60.0; }

}  // namespace

int main()
{
  const channel ch[4] = {
      {"gyro x", -kWe * std::cos(kLat) * std::sin(kAz) + 0.5 * kDeg / 3600, kSdGyro, true},
      {"gyro y", kWe * std::cos(kLat) * std::cos(kAz) - 0.3 * kDeg / 3600, kSdGyro, true},
      {"accel x", 0.0018, kSdAcc, false},
      {"accel z", kG + 0.0017, kSdAcc, false}};
  std::printf("# FLP on simulated static LN-200 1 Hz data, 48 h, statistics over the last 40 h\n");
  std::printf("| channel | M | form | mu | per-sample sd in | out | ratio | thesis metric | "
              "Allan sigma(tau) sqrt(tau), in -> out, tau = 1 s | 3000 s | 20000 s | "
              "mean weight sum | mean out - mean in |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  const char *forms[3] = {"thesis LMS, mu", "thesis LMS, 0.1 mu", "NLMS 0.01, mean removed"};
  result keep[4][2][3];
  for (int c = 0; c < 4; ++c) {
    std::vector<double> x = make(ch[c], 100 + c);
    int Ms[2] = {50, 300};
    for (int mi = 0; mi < 2; ++mi)
      for (int form = 0; form < 3; ++form) {
        result r = run(x, Ms[mi], form < 2, form == 1 ? 0.1 : 1.0);
        keep[c][mi][form] = r;
        if (r.diverged) {
          std::printf("| %s | %d | %s | %.3g | %.3g | diverged (BN_E_STATE) | | | | | | | |\n", ch[c].name,
                      Ms[mi], forms[form], r.mu, ch[c].sd);
          continue;
        }
        double ratio = r.sd_out / r.sd_in;
        char metric[64], a1[64], aL[64], aX[64];
        if (ch[c].gyro) {
          std::snprintf(metric, sizeof metric, "\"ARW\" %.4f deg/sqrt(h)", 0.07 * ratio);
          std::snprintf(a1, sizeof a1, "%.4f -> %.4f deg/sqrt(h)", arw(r.adev1_in), arw(r.adev1_out));
          std::snprintf(aL, sizeof aL, "%.4f -> %.4f", arw(r.adevL_in), arw(r.adevL_out));
          std::snprintf(aX, sizeof aX, "%.4f -> %.4f", arw(r.adevX_in), arw(r.adevX_out));
        } else {
          std::snprintf(metric, sizeof metric, "reduced %.0f %%", 100.0 * (1.0 - ratio));
          std::snprintf(a1, sizeof a1, "%.3g -> %.3g m/s/sqrt(s)", r.adev1_in, r.adev1_out);
          std::snprintf(aL, sizeof aL, "%.3g -> %.3g", r.adevL_in, r.adevL_out);
          std::snprintf(aX, sizeof aX, "%.3g -> %.3g", r.adevX_in, r.adevX_out);
        }
        std::printf("| %s | %d | %s | %.3g | %.3g | %.3g | %.3f | %s | %s | %s | %s | %.4f | %.2g |\n",
                    ch[c].name, Ms[mi], forms[form], r.mu, r.sd_in, r.sd_out, ratio, metric, a1, aL, aX,
                    r.wsum, r.mean_out - r.mean_in);
      }
  }
  // gyrocompassing with the filtered means (level IMU: psi = atan2(-wx, wy))
  std::printf("\n# gyrocompassing from the window means (level IMU, psi = atan2(-wx, wy)); true %.4f deg\n",
              kAz / kDeg);
  for (int mi = 0; mi < 2; ++mi)
    for (int form = 0; form < 3; ++form) {
      const result &gx = keep[0][mi][form], &gy = keep[1][mi][form];
      if (gx.diverged || gy.diverged) {
        std::printf("M = %d %-24s a channel diverged: no azimuth\n", mi ? 300 : 50, forms[form]);
        continue;
      }
      double raw = std::atan2(-gx.mean_in, gy.mean_in) / kDeg;
      double fil = std::atan2(-gx.mean_out, gy.mean_out) / kDeg;
      if (raw < 0) raw += 360;
      if (fil < 0) fil += 360;
      std::printf("M = %d %-24s azimuth raw %.4f deg, filtered %.4f deg, FLP-induced change %.4f deg "
                  "(mean weight sums x %.4f, y %.4f)\n",
                  mi ? 300 : 50, forms[form], raw, fil, fil - raw, gx.wsum, gy.wsum);
    }

  // thesis's mu with the mean removed (its eq. 2.23 on the mean-free data)
  {
    std::vector<double> x = make(ch[0], 100);
    std::vector<double> head(x.begin(), x.begin() + kEst);
    bn::flp_eigen e = bn::flp_estimate(head, 50, true);
    std::printf("\n# gyro x, M = 50, mean removed: lambda_min %.3g, lambda_max %.3g, mu_thesis %.3g, "
                "mean-square bound 2/(M r0) %.3g: mu_thesis M r0 = %.1f (> 2: unstable)\n",
                e.lambda_min, e.lambda_max, e.mu_thesis, e.mu_ms_bound, e.mu_thesis * 50 * e.power);
    bn::flp_eigen e2 = bn::flp_estimate(head, 50, false);
    std::printf("# gyro x, M = 50, mean kept: lambda_min %.3g, lambda_max %.3g, mu_thesis %.3g, "
                "mu_thesis M r0 = %.2f\n", e2.lambda_min, e2.lambda_max, e2.mu_thesis,
                e2.mu_thesis * 50 * e2.power);
  }

  // The same on the project's LN-200 error model (cli/imu_model.h, built-in
  // ln200: turn-on bias, Gauss-Markov instability 0.1 deg/h / 300 s and
  // 50 ug / 600 s, white noise, quantization, scale factor, misalignment),
  // 400 Hz averaged to 1 Hz as the thesis did, 12 h, statistics over the
  // last 10 h (Allan at 3000 s from 12 clusters: +-20 %).
  {
    bn::imu_spec spec;
    bn::imu_spec_builtin("ln200", spec);
    bn::imu_model m(spec, 2028);
    bn::imu_conditions still;
    const double dt = 1.0 / 400.0;
    const double C_az[2] = {std::cos(kAz), std::sin(kAz)};
    // level, heading kAz: body x = East cos - North sin ... w_b = C^T w_l
    const double wl[3] = {0, kWe * std::cos(kLat), kWe * std::sin(kLat)}, fl[3] = {0, 0, kG};
    // C_b2l for pitch = roll = 0: rows [cps, sps, 0; -sps, cps, 0; 0, 0, 1]
    double C[3][3] = {{C_az[0], C_az[1], 0}, {-C_az[1], C_az[0], 0}, {0, 0, 1}};
    double xth[3], xv[3];
    for (int j = 0; j < 3; ++j) {
      xth[j] = (C[0][j] * wl[0] + C[1][j] * wl[1] + C[2][j] * wl[2]) * dt;
      xv[j] = (C[0][j] * fl[0] + C[1][j] * fl[1] + C[2][j] * fl[2]) * dt;
    }
    const long n1 = 12 * 3600;
    std::vector<double> ch6[6];
    for (auto &v : ch6) v.reserve(n1);
    double t = 0;
    for (long k = 0; k < n1; ++k) {
      double sw[3] = {0, 0, 0}, sf[3] = {0, 0, 0};
      for (int j = 0; j < 400; ++j) {
        t += dt;
        bn::imu_output o = m.apply(xth, xv, dt, t, still);
        for (int i = 0; i < 3; ++i) { sw[i] += o.dtheta[i]; sf[i] += o.dv[i]; }
      }
      for (int i = 0; i < 3; ++i) { ch6[i].push_back(sw[i]); ch6[3 + i].push_back(sf[i]); }
    }
    kSkip = 2 * 3600;
    std::printf("\n# the same on the ln200 error model (12 h, 400 Hz averaged to 1 Hz, statistics over the last 10 h)\n"
                "| channel | M | form | per-sample sd in | out | thesis metric | Allan sigma(tau) sqrt(tau), in -> out, tau = 1 s | 3000 s | mean weight sum |\n"
                "|---|---|---|---|---|---|---|---|---|\n");
    const int idx[4] = {0, 1, 3, 5};
    const char *names[4] = {"gyro x", "gyro y", "accel x", "accel z"};
    for (int c = 0; c < 4; ++c) {
      const std::vector<double> &x = ch6[idx[c]];
      const bool gyro = idx[c] < 3;
      int Ms[2] = {50, 300};
      for (int mi = 0; mi < 2; ++mi)
        for (int form = 0; form < 3; ++form) {
          result r = run(x, Ms[mi], form < 2, form == 1 ? 0.1 : 1.0);
          if (r.diverged) {
            std::printf("| %s | %d | %s | %.3g | diverged (BN_E_STATE) | | | | |\n", names[c], Ms[mi], forms[form], r.sd_in);
            continue;
          }
          double ratio = r.sd_out / r.sd_in;
          if (gyro)
            std::printf("| %s | %d | %s | %.3g | %.3g | \"ARW\" %.4f deg/sqrt(h) | %.4f -> %.4f deg/sqrt(h) | %.4f -> %.4f | %.4f |\n",
                        names[c], Ms[mi], forms[form], r.sd_in, r.sd_out, 0.07 * ratio, arw(r.adev1_in),
                        arw(r.adev1_out), arw(r.adevL_in), arw(r.adevL_out), r.wsum);
          else
            std::printf("| %s | %d | %s | %.3g | %.3g | reduced %.0f %% | %.3g -> %.3g m/s/sqrt(s) | %.3g -> %.3g | %.4f |\n",
                        names[c], Ms[mi], forms[form], r.sd_in, r.sd_out, 100.0 * (1.0 - ratio), r.adev1_in,
                        r.adev1_out, r.adevL_in, r.adevL_out, r.wsum);
        }
    }
  }

  // learning curves, thesis form, M = 50, gyro x: ensemble of 200 runs
  {
    const int M = 50, runs = 200, L = 6000;
    const double scales[3] = {1.0, 0.2, 0.1};
    const int at[] = {51, 60, 100, 200, 500, 1000, 2000, 4000, 6000};
    std::vector<double> mse[3];
    std::vector<double> x0 = make(ch[0], 100);
    std::vector<double> head(x0.begin(), x0.begin() + kEst);
    double mu = bn::flp_estimate(head, M, false).mu_thesis;
    for (int s = 0; s < 3; ++s) {
      mse[s].assign(L, 0.0);
      for (int k = 0; k < runs; ++k) {
        test_rng r;
        test_rng_seed(&r, 5000 + k);
        std::vector<bn_real> w(M), h(2 * M);
        bn_flp f;
        bn_flp_cfg c = bn_flp_cfg_default(M);
        c.normalized = 0;
        c.mean_mode = BN_FLP_MEAN_NONE;
        c.mu = static_cast<bn_real>(mu * scales[s]);
        bn_flp_init(&f, &c, w.data(), h.data());
        for (int n = 0; n < L; ++n) {
          bn_real e;
          bn_flp_step(&f, static_cast<bn_real>(ch[0].mean + ch[0].sd * test_rng_normal(&r)), nullptr, &e);
          mse[s][n] += static_cast<double>(e) * static_cast<double>(e) / runs;
        }
      }
    }
    std::printf("\n# learning curve, gyro x, M = 50, thesis LMS (no mean removal), mu = %.3g: "
                "ensemble-mean e^2 / sigma^2 over %d runs (1 = white-noise floor; before n = 51 the "
                "filter is in warm-up, e = 0)\n| n | mu | 0.2 mu | 0.1 mu |\n|---|---|---|---|\n", mu, runs);
    for (int n : at) {
      // average over a short neighbourhood to tame the ensemble noise
      double v[3];
      for (int s = 0; s < 3; ++s) {
        double a = 0;
        int cnt = 0;
        for (int j = n - 5; j <= n + 4 && j < L; ++j)
          if (j >= M) { a += mse[s][j]; ++cnt; }
        v[s] = a / cnt / (ch[0].sd * ch[0].sd);
      }
      std::printf("| %d | %.3f | %.3f | %.3f |\n", n, v[0], v[1], v[2]);
    }
  }

  // alignment accuracy vs prediction (600 trials per T; random attitude,
  // biases N(0, 0.002 m/s^2) and N(0, 0.5 deg/h) per axis, white noise)
  {
    std::printf("\n# alignment accuracy (bn_align_coarse), 600 trials per T, lat 51.08 deg, residual biases "
                "0.002 m/s^2 and 0.5 deg/h, VRW 0.07 m/s/sqrt(h), ARW 0.07 deg/sqrt(h)\n"
                "| T (s) | tilt predicted (mrad) | tilt RMS (mrad) | azimuth predicted (deg) | azimuth RMS (deg) |\n"
                "|---|---|---|---|---|\n");
    const double ba = 0.002, bg = 0.5 * kDeg / 3600, vrw = 0.07 / 60, arwv = 0.07 * kDeg / 60;
    const double Ts[4] = {60, 300, 600, 1200};
    for (double T : Ts) {
      bn_align_spec sp = {static_cast<bn_real>(ba), static_cast<bn_real>(vrw), static_cast<bn_real>(bg),
                          static_cast<bn_real>(arwv)};
      bn_align_accuracy acc;
      bn_align_predict(&sp, static_cast<bn_real>(T), static_cast<bn_real>(kLat), static_cast<bn_real>(kG),
                       static_cast<bn_real>(kWe), &acc);
      test_rng r;
      test_rng_seed(&r, 77);
      double st = 0, sa = 0;
      const int trials = 600;
      for (int k = 0; k < trials; ++k) {
        // random attitude from a random unit quaternion
        double q[4], qn = 0;
        for (double &v : q) { v = test_rng_normal(&r); qn += v * v; }
        for (double &v : q) v /= std::sqrt(qn);
        double C[3][3] = {{1 - 2 * (q[2] * q[2] + q[3] * q[3]), 2 * (q[1] * q[2] - q[0] * q[3]), 2 * (q[1] * q[3] + q[0] * q[2])},
                          {2 * (q[1] * q[2] + q[0] * q[3]), 1 - 2 * (q[1] * q[1] + q[3] * q[3]), 2 * (q[2] * q[3] - q[0] * q[1])},
                          {2 * (q[1] * q[3] - q[0] * q[2]), 2 * (q[2] * q[3] + q[0] * q[1]), 1 - 2 * (q[1] * q[1] + q[2] * q[2])}};
        double fl[3] = {0, 0, kG}, wl[3] = {0, kWe * std::cos(kLat), kWe * std::sin(kLat)};
        bn_real f[3], w[3], Ce[3][3];
        for (int j = 0; j < 3; ++j) {
          double fb = C[0][j] * fl[0] + C[1][j] * fl[1] + C[2][j] * fl[2];
          double wb = C[0][j] * wl[0] + C[1][j] * wl[1] + C[2][j] * wl[2];
          // the mean of T white 1 s samples is exactly N(0, sd^2/T)
          f[j] = static_cast<bn_real>(fb + ba * test_rng_normal(&r) + vrw / std::sqrt(T) * test_rng_normal(&r));
          w[j] = static_cast<bn_real>(wb + bg * test_rng_normal(&r) + arwv / std::sqrt(T) * test_rng_normal(&r));
        }
        bn_align_coarse(f, w, Ce);
        double E[3][3];
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            E[i][j] = static_cast<double>(Ce[i][0]) * C[j][0] + static_cast<double>(Ce[i][1]) * C[j][1] +
                      static_cast<double>(Ce[i][2]) * C[j][2];
        double ex = 0.5 * (E[2][1] - E[1][2]), ey = 0.5 * (E[0][2] - E[2][0]), ez = 0.5 * (E[1][0] - E[0][1]);
        st += 0.5 * (ex * ex + ey * ey);
        sa += ez * ez;
      }
      std::printf("| %.0f | %.3f | %.3f | %.3f | %.3f |\n", T, 1e3 * static_cast<double>(acc.tilt_rad),
                  1e3 * std::sqrt(st / trials), static_cast<double>(acc.azimuth_rad) / kDeg,
                  std::sqrt(sa / trials) / kDeg);
    }
  }
  return 0;
}
