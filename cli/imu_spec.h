// imu_spec.h: the IMU specification (docs/formats.md "IMU specification file",
// docs/imu_model.md for every term, its default and its source).
//
// One struct holds every error term of cli/imu_model for the gyro triad and
// the accelerometer triad, in the file's units (deg/h, ug, ppm, ...); each
// term has an on/off switch.  The same file configures the filter's noise
// model later (issue 8), so it states the physical sensor, not the simulator.
//
// File: `key = value` lines, '#' starts a comment, blank lines skipped;
// per-axis values `x,y,z` (one value means the same for the three axes);
// switches `on` / `off`.  Unknown keys, repeated keys, bad numbers and wrong
// counts are refused with "file:line: reason".  A file starts from the
// built-in spec named by its optional first key `base = ln200|ideal`
// (default ideal) and overrides what it lists.
#ifndef BN_CLI_IMU_SPEC_H
#define BN_CLI_IMU_SPEC_H

#include <string>

#include "ln200_log.h"

namespace bn {

// Terms of one triad.  Units: gyro in deg/h (rates), deg/sqrt(h) (ARW),
// rad (LSB), deg/s (range); accelerometer in ug (1e-6 g0, g0 = 9.80665 m/s^2),
// m/s/sqrt(h) (VRW), m/s (LSB), g0 (range).
struct imu_triad_spec {
  // turn-on bias: drawn once per run, N(0, sigma^2) per axis
  bool bias_on = false;
  double bias_sigma[3] = {0, 0, 0};          // deg/h | ug
  // in-run bias instability: first-order Gauss-Markov
  bool instability_on = false;
  double instability_sigma[3] = {0, 0, 0};   // deg/h | ug  (steady-state 1-sigma)
  double instability_tau_s[3] = {0, 0, 0};   // correlation time (s), > 0
  // white noise on the rate / specific force
  bool white_on = false;
  double random_walk[3] = {0, 0, 0};         // ARW deg/sqrt(h) | VRW m/s/sqrt(h)
  // scale factor error: drawn once per run, N(0, sigma^2), ppm
  bool scale_on = false;
  double scale_sigma_ppm[3] = {0, 0, 0};
  // axis misalignment: each of the 6 off-diagonal small angles drawn once per
  // run, N(0, sigma_i^2) for row i (the sensitive axis i tilting toward the
  // other two axes), urad
  bool misalign_on = false;
  double misalign_sigma_urad[3] = {0, 0, 0};
  // quantization of the output increment (LSB), residual carried
  bool quant_on = false;
  double lsb[3] = {0, 0, 0};                 // rad | m/s
  // range: the rate / specific force saturates at +-range
  bool range_on = false;
  double range[3] = {0, 0, 0};               // deg/s | g0
  // vibration (docs/imu_model.md "Vibration"), L = the vibration level
  // along the axis (g0 peak-to-peak) given by the scenario:
  //  - a parasitic band-limited oscillation of the output (not motion), rms
  //    sqrt(vib_gain^2 - 1) * sigma_400 * L / vib_gain_ref_g_pp, where
  //    sigma_400 is the white noise's std per sample at 400 Hz, so that the
  //    output std at 400 Hz grows by vib_gain at the reference level;
  //  - a mean shift drawn at each vibration onset,
  //    N(0, (vib_shift_sigma * L / vib_shift_ref_g_pp)^2), gone afterwards.
  bool vib_on = false;
  double vib_gain[3] = {1, 1, 1};             // output std factor at the reference level
  double vib_gain_ref_g_pp[3] = {1, 1, 1};    // its reference level (g0 p-p), > 0
  double vib_shift_sigma[3] = {0, 0, 0};      // deg/h | ug, at the reference level
  double vib_shift_ref_g_pp[3] = {1, 1, 1};   // its reference level (g0 p-p), > 0
  // temperature (docs/imu_model.md "Temperature"): a bias proportional to
  // the temperature rate, and a white-noise growth above a reference
  // temperature: factor 1 + temp_noise_per_degC * max(0, T - temp_ref_degC)
  bool temp_on = false;
  double temp_bias_per_degC_per_min[3] = {0, 0, 0};  // deg/h | ug per (deg C/min)
  double temp_noise_per_degC[3] = {0, 0, 0};         // 1/deg C
  double temp_ref_degC = 22.0;
};

struct imu_spec {
  std::string name = "ideal";  // built-in name or the file's path
  imu_triad_spec gyro, accel;
  // acquisition-board artefacts (thesis section 2.3.2), per output sample
  bool drop_on = false;
  double drop_rate = 0.0;      // probability that a sample is lost, [0, 1)
  bool spike_on = false;
  double spike_rate = 0.0;     // probability of a spike on a sample, [0, 1)
  double spike_gyro_dps = 0.0; // spike amplitude on one gyro axis (deg/s), sign random
  double spike_accel_mps2 = 0.0;  // spike amplitude on one accelerometer axis (m/s^2)
  bool stuck_on = false;
  double stuck_rate = 0.0;     // probability that a stuck episode starts on a sample, [0, 1)
  double stuck_samples = 100;  // samples a stuck channel holds its last output, >= 1
  // band of the parasitic vibration oscillation (Hz), 0 < lo < hi
  double vib_band_hz[2] = {80.0, 120.0};
};

// The built-in specs: "ideal" (every term off) and "ln200" (the thesis's
// LN-200 as docs/imu_model.md states it).  Returns false for another name.
bool imu_spec_builtin(const std::string &name, imu_spec &spec);

// `ideal`, `ln200`, or a file path.  false with err = "file:line: reason".
bool imu_spec_load(const std::string &name_or_path, imu_spec &spec, std::string &err);

// Parse a spec from text (name used in messages).
bool imu_spec_parse(const std::string &text, const std::string &name, imu_spec &spec,
                    std::string &err);

// The spec's noise terms in SI, named as bn_ekf_cfg's fields (issue 8:
// `--imu FILE` configures the filter from the same file).  A term switched
// off gives 0.  The filter's bias states are first-order Gauss-Markov: the
// turn-on bias (a random constant) and the in-run instability are given
// apart; how the filter folds them into one state is the filter's choice
// (docs/imu_model.md "For the filter").
struct imu_noise_si {
  double arw_rad_rts[3];       // gyro angle random walk (rad/sqrt(s))
  double vrw_mps_rts[3];       // accel velocity random walk (m/s/sqrt(s))
  double bg_turn_on_rps[3];    // gyro turn-on bias sigma (rad/s)
  double ba_turn_on_mps2[3];   // accel turn-on bias sigma (m/s^2)
  double bg_sigma_rps[3];      // gyro in-run Gauss-Markov sigma (rad/s)
  double bg_tau_s[3];          // its correlation time (s)
  double ba_sigma_mps2[3];     // accel in-run Gauss-Markov sigma (m/s^2)
  double ba_tau_s[3];          // its correlation time (s)
  double sg_sigma[3];          // gyro scale factor sigma (1)
  double sa_sigma[3];          // accel scale factor sigma (1)
};
imu_noise_si imu_spec_noise_si(const imu_spec &spec);

// Writes the spec as a file that imu_spec_parse reads back to the same values
// (every key; each number in the shortest form that reads back exactly).
std::string imu_spec_format(const imu_spec &spec);

// The magnitude limits of a log read with this spec (docs/formats.md, "What
// the readers accept and refuse"): kLogLimitMargin times the sensor's range
// (the largest axis), plus the board's spike amplitude when spikes are on;
// no limit for a triad whose range is off or 0 (e.g. `ideal`).  name: how
// the spec was given (for the message).
constexpr double kLogLimitMargin = 2.0;
void imu_spec_log_limits(const imu_spec &spec, const std::string &name, ln200_options &lo);

// For the commands that read an LN-200 log without navigating (allan,
// calibrate): load --imu NAME_OR_PATH and set lo's magnitude limits from it
// (imu_spec_log_limits).  false with err (the loader's message) when it does
// not load.
bool imu_spec_set_log_limits(const std::string &name_or_path, ln200_options &lo, std::string &err);

}  // namespace bn
#endif
