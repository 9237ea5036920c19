// calib_fit.h: what `borenav calibrate` computes from a static log
// (docs/calibration.md):
//  1. static windows FOUND FROM THE DATA: the log is cut into blocks
//     (default 1 s); a block is static when its mean rate is below a rate
//     tolerance and its mean specific force differs from the running window
//     mean by less than a force tolerance; runs of static blocks at least
//     min_static_s long are windows (their first and last block dropped as
//     transition margins);
//  2. each window's nominal orientation: the gravity direction's nearest
//     cube direction (faces, edges, corners: 26), within max_tilt_deg;
//  3. the thesis's up/down method (eq. 2.9, 2.10, 2.14) and a weighted
//     least-squares multi-position fit of accelerometer bias, scale factor
//     and misalignment (12 parameters) and gyro bias, with residuals and
//     parameter standard deviations, and an observability check that names
//     what a set of orientations cannot separate.
// Model (bn_calib.h): l_a = (I + S_a) f + b_a, l_w = w + b_g.
#ifndef BN_CLI_CALIB_FIT_H
#define BN_CLI_CALIB_FIT_H

#include <string>
#include <vector>

#include "calib_file.h"

namespace bn {

// Sums of one block (or window) of samples, in double.
struct calib_block {
  double t0 = 0, t1 = 0;      // start and end of the covered time (s)
  long line0 = 0, line1 = 0;  // first and last log line
  long n = 0;                 // samples
  double T = 0;               // total duration (s)
  double f[3] = {0, 0, 0};    // mean specific force (m/s^2) over the samples (each an interval mean)
  double w[3] = {0, 0, 0};    // mean rate (rad/s) over the samples
  double m2f[3] = {0, 0, 0};  // sum of squared deviations of per-sample f about the mean
  double m2w[3] = {0, 0, 0};  // same for w
};

// Streaming: add samples one at a time (mean rate and specific force over
// the sample's interval dt), blocks come out every block_n samples.
class block_builder {
 public:
  explicit block_builder(long block_n) : block_n_(block_n < 1 ? 1 : block_n) {}
  void add(double t_end, double dt, long line, const double w[3], const double f[3]);
  void finish();  // close the last, partial block (kept if >= half a block)
  const std::vector<calib_block> &blocks() const { return blocks_; }

 private:
  long block_n_;
  calib_block cur_;
  std::vector<calib_block> blocks_;
};

struct segment_options {
  double min_static_s = 60.0;   // shortest static window kept (s)
  double accel_tol_mps2 = 0.02; // block mean vs window mean (m/s^2)
  double rate_tol_rps = 0.5 * 3.14159265358979323846 / 180.0;  // block mean |w| (rad/s)
  double max_tilt_deg = 5.0;    // gravity vs nominal cube direction
};

struct static_window {
  calib_block s;            // merged sums of the window's blocks
  double sd_f[3], sd_w[3];  // per-sample standard deviations
  int nominal[3];           // nominal gravity direction in body axes, entries -1, 0, 1
  double tilt_deg = 0;      // angle between measured and nominal direction
};

// Find the static windows.  Returns false with a message when there is no
// static window at all (a non-stationary log) or when a window's gravity is
// not near any nominal cube direction.
bool find_static_windows(const std::vector<calib_block> &blocks, const segment_options &opt,
                         std::vector<static_window> &out, std::string &err);

// The least-squares result.
struct calib_fit_result {
  calib_values cal;
  double accel_bias_sd[3];      // m/s^2, from the within-window noise
  double accel_sm_sd[3][3];     // 1, same
  double gyro_bias_sd[3];       // rad/s, same
  double accel_rms_resid[3];    // RMS residual of the window means per axis (m/s^2)
  double accel_bias_sd_resid[3];// m/s^2, from the residuals (0 when no redundancy)
  double accel_sm_sd_resid[3][3];
  int dof = 0;                  // windows - 4
  double gyro_rms_resid[3];     // rad/s
  int windows = 0;
  std::vector<std::string> notes;  // e.g. which gyro axes used which windows
};

// Weighted (by samples) least squares.  g: local gravity (m/s^2), we: Earth
// rate (rad/s), lat_rad: latitude.  Returns false with a message naming the
// unobservable parameters (orientation set) or a missing gyro axis.
bool fit_multi_position(const std::vector<static_window> &win, double g, double we,
                        double lat_rad, calib_fit_result &r, std::string &err);

// The thesis's up/down method from the mean readings of axis k up and down.
//   accelerometer: b = (l_up + l_down)/2 (eq. 2.9), s = (l_up - l_down - 2g)/(2g) (eq. 2.10)
//   gyro:          d = (l_up + l_down)/2 (eq. 2.14)
struct updown_axis {
  double b, s, d;
};
updown_axis updown_from_means(double la_up, double la_down, double lw_up, double lw_down, double g);

// Up/down over the windows: for each axis the windows with that axis up
// and down (nominal +-e_k); false with a message if an axis lacks either.
bool fit_updown(const std::vector<static_window> &win, double g, calib_values &cal,
                std::string &err);

}  // namespace bn
#endif
