// frontend.cpp: calibration, low-pass, FLP and coarse alignment for replay
// (frontend.h).
#include "frontend.h"

#include <cmath>
#include <cstdio>

#include "borenav/bn_align.h"
#include "borenav/bn_math.h"

namespace bn {

bool frontend::setup(const frontend_options &o, double rate_hz, std::string &err)
{
  o_ = o;
  if (!o.calibration.empty()) {
    calib_values v;
    if (!read_calib_file(o.calibration, v, err)) return false;
    bn_calib_params p = bn_calib_params_zero();
    for (int i = 0; i < 3; ++i) {
      p.accel_bias_mps2[i] = static_cast<bn_real>(v.accel_bias_mps2[i]);
      p.gyro_bias_rps[i] = static_cast<bn_real>(v.gyro_bias_rps[i]);
      for (int j = 0; j < 3; ++j) {
        p.accel_sm[i][j] = static_cast<bn_real>(v.accel_sm[i][j]);
        p.gyro_sm[i][j] = static_cast<bn_real>(v.gyro_sm[i][j]);
      }
    }
    if (bn_calib_init(&cal_, &p) != BN_OK) {
      err = o.calibration + ": the calibration is not usable (I + S singular)";
      return false;
    }
    use_cal_ = true;
  }
  if (o.lowpass_cutoff > 0) {
    bn_lpf_cfg c = bn_lpf_cfg_default();
    c.omega_c_rps = static_cast<bn_real>(o.lowpass_cutoff);
    c.dt_s = static_cast<bn_real>(1.0 / rate_hz);
    if (bn_lpf_imu_init(&lpf_, &c) != BN_OK) {
      char m[160];
      std::snprintf(m, sizeof m, "--lowpass-cutoff: %g rad/s is not below the Nyquist frequency "
                    "pi x rate = %g rad/s", o.lowpass_cutoff, 3.14159265358979323846 * rate_hz);
      err = m;
      return false;
    }
  }
  if (o.flp_order > 0) {
    std::size_t M = static_cast<std::size_t>(o.flp_order);
    taps_.assign(6 * BN_FLP_TAPS_LEN(M), BN_R(0.0));
    hist_.assign(6 * BN_FLP_HIST_LEN(M), BN_R(0.0));
    long n_window = std::lround(o.align_seconds * rate_hz);
    for (int c = 0; c < 6; ++c) {
      bn_flp_cfg fc = bn_flp_cfg_default(static_cast<uint16_t>(M));
      fc.mu = static_cast<bn_real>(o.flp_mu);
      fc.normalized = 1;
      fc.mean_mode = BN_FLP_MEAN_RUNNING;
      fc.mean_window = static_cast<uint32_t>(n_window > 0 ? n_window : 1);
      if (bn_flp_init(&flp_[c], &fc, &taps_[c * BN_FLP_TAPS_LEN(M)], &hist_[c * BN_FLP_HIST_LEN(M)]) !=
          BN_OK) {
        err = "--flp-order / --flp-mu: not accepted by bn_flp_init (order 1..4096, 0 < mu < 2)";
        return false;
      }
    }
  }
  return true;
}

bool frontend::process(bn_sample &s, bool &fast_rotation, std::string &err, bool apply_lowpass)
{
  fast_rotation = false;
  if (use_cal_) {
    bn_status st = bn_calib_apply(&cal_, &s, &s);
    if (st != BN_OK) {
      err = "bn_calib_apply refused the sample";
      return false;
    }
  }
  if (o_.lowpass_cutoff > 0) {
    if (apply_lowpass) {
      bn_status st = bn_lpf_imu_step(&lpf_, &s, &s);
      if (st != BN_OK) {
        err = "bn_lpf_imu_step refused the sample";
        return false;
      }
    }
    double r = std::sqrt(static_cast<double>(bn_v3_dot(s.dtheta_b, s.dtheta_b))) /
               static_cast<double>(s.dt_s);
    fast_rotation = r > o_.lowpass_cutoff;
  }
  return true;
}

void frontend::add_alignment_sample(const bn_sample &s)
{
  bn_real u[6];
  for (int i = 0; i < 3; ++i) {
    u[i] = s.dtheta_b[i] / s.dt_s;
    u[3 + i] = s.dv_b[i] / s.dt_s;
  }
  bool warm = false;
  if (o_.flp_order > 0)
    for (int c = 0; c < 6; ++c)
      if (bn_flp_step(&flp_[c], u[c], &u[c], nullptr) == BN_FLAGGED) warm = true;
  ++n_;
  T_ += static_cast<double>(s.dt_s);
  if (warm) return;  // FLP warm-up: the output is the unfiltered input
  for (int c = 0; c < 6; ++c) sum_[c] += static_cast<double>(u[c]);
  ++n_avg_;
}

bool frontend::align(bn_real C_b2l[3][3], std::string &err)
{
  if (n_avg_ == 0) {
    err = "--align-seconds: no sample left to average after the FLP warm-up of --flp-order samples";
    return false;
  }
  bn_real w[3], f[3];
  for (int i = 0; i < 3; ++i) {
    w[i] = static_cast<bn_real>(sum_[i] / static_cast<double>(n_avg_));
    f[i] = static_cast<bn_real>(sum_[3 + i] / static_cast<double>(n_avg_));
  }
  bn_status st = bn_align_coarse(f, w, C_b2l);
  if (st != BN_OK) {
    char m[200];
    std::snprintf(m, sizeof m, "alignment failed: mean specific force %.4g m/s^2 and rate %.3g rad/s "
                  "do not define an attitude (not at rest, or at a pole)",
                  std::sqrt(static_cast<double>(bn_v3_dot(f, f))),
                  std::sqrt(static_cast<double>(bn_v3_dot(w, w))));
    err = m;
    return false;
  }
  aligned_ = true;
  return true;
}

}  // namespace bn
