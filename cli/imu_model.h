// imu_model.h: applies an IMU specification (imu_spec.h) to exact sensor
// increments, one sample at a time, in constant memory
// (docs/imu_model.md: the error equations, their order, defaults, sources).
//
//   imu_model m(spec, seed);
//   imu_output out = m.apply(exact_dtheta, exact_dv, dt, t, conditions);
//
// Per sample and axis, for each triad (gyro: rates in rad/s and increments
// in rad; accelerometer: m/s^2 and m/s), with x the exact increment over
// (t - dt, t]:
//   y = (I + S + M) x                          scale factor, misalignment
//     + (b0 + b_gm + b_vib + b_temp) dt        turn-on, Gauss-Markov, vibration
//                                              shift, temperature-rate bias
//     + k_T sigma_rw sqrt(dt) n                white noise (ARW / VRW)
//     + A(L) int_{t-dt}^{t} u(s) ds            parasitic vibration oscillation
//   y = clamp(y, -range dt, +range dt)         saturation (on the mean rate)
//   y = quantize(y + r), r = residual carried  quantization (pulse output)
//   + spike, dropped flag, stuck channel       acquisition-board artefacts
// The Gauss-Markov state advances after each sample with the exact
// discretisation b_gm <- phi b_gm + sqrt(sigma^2 (1 - phi^2)) n,
// phi = exp(-dt / tau); it starts in its steady state, N(0, sigma^2).
// Every random term draws from its own stream of rng(seed, stream), so a
// seed gives the same output on every run and switching a term off leaves
// the others' noise unchanged.
#ifndef BN_CLI_IMU_MODEL_H
#define BN_CLI_IMU_MODEL_H

#include <cstdint>

#include "bandlimited.h"
#include "imu_spec.h"
#include "rng.h"

namespace bn {

// What the scenario says about the current sample's segment.
struct imu_conditions {
  bool vibrating = false;
  double vib_g_pp[3] = {0, 0, 0};        // vibration level along body x, y, z (g0 p-p)
  double temp_degC = 22.0;               // sensor temperature (deg C)
  double temp_rate_degC_per_min = 0.0;   // its rate of change (deg C/min)
};

struct imu_output {
  double dtheta[3] = {0, 0, 0};  // measured angular increment (rad)
  double dv[3] = {0, 0, 0};      // measured velocity increment (m/s)
  bool dropped = false;          // the board lost this sample: do not write it
  bool spike = false;            // a spike was added to one channel
  bool saturated = false;        // a channel hit its range
  bool stuck_start = false;      // a stuck episode began at this sample
  bool stuck = false;            // a channel holds its last output (board.stuck)
};

// The values drawn for this run, in SI (for truth files and tests).
struct imu_triad_truth {
  double bias[3] = {0, 0, 0};        // turn-on bias (rad/s | m/s^2)
  double scale[3] = {0, 0, 0};       // scale factor error (1)
  double misalign[3][3] = {};        // off-diagonal small angles (rad), zero diagonal
  double gm[3] = {0, 0, 0};          // Gauss-Markov bias applied to the last sample
  double vib_shift[3] = {0, 0, 0};   // vibration mean shift applied to the last sample
  double temp_bias[3] = {0, 0, 0};   // temperature bias applied to the last sample
};

class imu_model {
 public:
  static constexpr double kG0 = 9.80665;  // standard gravity: ug and g0 (m/s^2)

  imu_model(const imu_spec &spec, std::uint64_t seed);

  // exact_dtheta (rad), exact_dv (m/s): the integrals over (t - dt, t];
  // dt > 0 (s); t: end of the interval (s).
  imu_output apply(const double exact_dtheta[3], const double exact_dv[3], double dt, double t,
                   const imu_conditions &c);

  const imu_triad_truth &gyro_truth() const { return tr_[0]; }
  const imu_triad_truth &accel_truth() const { return tr_[1]; }
  const imu_spec &spec() const { return spec_; }

  // The triad's white-noise density in SI (rad/sqrt(s) | m/s/sqrt(s)) and
  // the GM sigma (rad/s | m/s^2), as the model uses them.
  static double rw_si(const imu_triad_spec &t, int triad, int axis);
  static double bias_unit_si(int triad);  // (deg/h | ug) -> (rad/s | m/s^2)

 private:
  struct triad_state {
    rng white, gm, shift;
    double gm_x[3] = {0, 0, 0};
    double resid[3] = {0, 0, 0};
    double shift_n[3] = {0, 0, 0};  // standard normals drawn at the last onset
    bandlimited osc[3];
    double osc_rms400[3] = {1, 1, 1};  // rms of osc's 2.5 ms averages
    double osc_t[3] = {-1, -1, -1}, osc_v[3] = {0, 0, 0};  // last v(t) evaluated
    triad_state(std::uint64_t seed, int triad);
  };
  void step_triad(int k, const double *x, double dt, double t, const imu_conditions &c,
                  double *y, bool &sat);

  imu_spec spec_;
  imu_triad_truth tr_[2];
  triad_state st_[2];
  rng board_;
  rng stuck_rng_;               // its own stream: board.stuck leaves the other draws alone
  double last_out_[6] = {0, 0, 0, 0, 0, 0};  // the last output of each channel
  long stuck_left_ = 0;         // samples the stuck episode still lasts
  int stuck_ch_ = 0;            // its channel (0..2 gyro, 3..5 accelerometer)
  double stuck_val_ = 0.0;      // the value it holds
  bool was_vibrating_ = false;
  double phi_dt_ = -1.0, phi_[2][3] = {}, q_[2][3] = {};
};

}  // namespace bn
#endif
