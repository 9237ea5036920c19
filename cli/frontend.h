// frontend.h: the sensor front end of `borenav replay` (docs/frontend.md),
// kept out of replay.cpp so the replay loop stays short:
//   calibration  bn_calib_apply on every sample (--calibration FILE)
//   low-pass     bn_lpf_imu on every sample after calibration
//                (--lowpass-cutoff RAD_S); warns where the tool turns faster
//                than the cut-off (it would erase the cross-axial gravity)
//   alignment    bn_align_coarse on the mean of the first N seconds
//                (--align-seconds N), optionally after a forward linear
//                predictor per channel (--flp-order M, --flp-mu MU: NLMS);
//                the first M samples are the FLP's warm-up and not averaged
#ifndef BN_CLI_FRONTEND_H
#define BN_CLI_FRONTEND_H

#include <string>
#include <vector>

#include "borenav/bn_calib.h"
#include "borenav/bn_flp.h"
#include "borenav/bn_lpf.h"
#include "calib_file.h"

namespace bn {

struct frontend_options {
  std::string calibration;     // file, empty = none
  double lowpass_cutoff = 0;   // rad/s, 0 = off
  double align_seconds = 0;    // s, 0 = use the given attitude
  int flp_order = 0;           // 0 = no FLP
  double flp_mu = 0.01;        // NLMS step, 0 < mu < 2
};

class frontend {
 public:
  // false with a message (bad calibration file, bad cut-off for the rate)
  bool setup(const frontend_options &o, double rate_hz, std::string &err);

  // calibrate and low-pass one sample in place; returns false (sample
  // untouched) if the core refuses it, with err naming the status.
  // fast_rotation is set when the low-passed rate exceeds the cut-off.
  bool process(bn_sample &s, bool &fast_rotation, std::string &err, bool apply_lowpass = true);
  // the low-pass instance for the facade (bn_nav.lpf), NULL without --lowpass-cutoff
  bn_lpf_imu *lowpass() { return o_.lowpass_cutoff > 0 ? &lpf_ : nullptr; }

  // alignment: feed processed samples; ready when align_seconds are in
  bool aligning() const { return o_.align_seconds > 0 && !aligned_; }
  void add_alignment_sample(const bn_sample &s);
  bool alignment_window_full() const { return T_ >= o_.align_seconds * (1.0 - 1e-9); }
  // C_b2l from the averaged window; false with a message
  bool align(bn_real C_b2l[3][3], std::string &err);
  long alignment_samples() const { return n_; }
  long averaged_samples() const { return n_avg_; }

 private:
  frontend_options o_;
  bn_calib cal_;
  bool use_cal_ = false;
  bn_lpf_imu lpf_;
  bool aligned_ = false;
  std::vector<bn_real> taps_, hist_;
  bn_flp flp_[6];
  double sum_[6] = {0, 0, 0, 0, 0, 0};
  double T_ = 0.0;
  long n_ = 0, n_avg_ = 0;
};

}  // namespace bn
#endif
