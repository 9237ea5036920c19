// imu_model.cpp: see imu_model.h and docs/imu_model.md.
#include "imu_model.h"

#include <algorithm>
#include <cmath>

namespace bn {

namespace {

const double kDegPerHourToRps = 3.14159265358979323846 / 180.0 / 3600.0;
const double kDegToRad = 3.14159265358979323846 / 180.0;
// streams of rng(seed, stream): 100 * triad + term
enum { S_BIAS = 1, S_SCALE, S_MISALIGN, S_GM, S_WHITE, S_SHIFT, S_OSC, S_BOARD = 900, S_STUCK = 901 };

std::uint64_t stream(int triad, int term)
{
  return static_cast<std::uint64_t>(100 * triad + term);
}

}  // namespace

double imu_model::bias_unit_si(int triad)
{
  return triad == 0 ? kDegPerHourToRps : 1e-6 * kG0;
}

double imu_model::rw_si(const imu_triad_spec &t, int triad, int axis)
{
  // ARW deg/sqrt(h) -> rad/sqrt(s): * (pi/180) / 60; VRW m/s/sqrt(h) -> / 60
  return t.random_walk[axis] * (triad == 0 ? kDegToRad : 1.0) / 60.0;
}

imu_model::triad_state::triad_state(std::uint64_t seed, int triad)
    : white(seed, stream(triad, S_WHITE)), gm(seed, stream(triad, S_GM)),
      shift(seed, stream(triad, S_SHIFT))
{
}

imu_model::imu_model(const imu_spec &spec, std::uint64_t seed)
    : spec_(spec), st_{triad_state(seed, 0), triad_state(seed, 1)},
      board_(seed, S_BOARD), stuck_rng_(seed, S_STUCK)
{
  for (int k = 0; k < 2; ++k) {
    const imu_triad_spec &t = k == 0 ? spec_.gyro : spec_.accel;
    imu_triad_truth &tr = tr_[k];
    triad_state &st = st_[k];
    const double bu = bias_unit_si(k);
    rng gb(seed, stream(k, S_BIAS)), gs(seed, stream(k, S_SCALE)),
        gmis(seed, stream(k, S_MISALIGN)), gosc(seed, stream(k, S_OSC));
    for (int i = 0; i < 3; ++i) {
      // drawn whether on or off, so that a term's values never depend on
      // another term's switch
      double nb = gb.normal(), ns = gs.normal(), ng = st.gm.normal();
      if (t.bias_on) tr.bias[i] = t.bias_sigma[i] * bu * nb;
      if (t.scale_on) tr.scale[i] = t.scale_sigma_ppm[i] * 1e-6 * ns;
      if (t.instability_on) st.gm_x[i] = t.instability_sigma[i] * bu * ng;
      for (int j = 0; j < 3; ++j) {
        if (j == i) continue;
        double nm = gmis.normal();
        if (t.misalign_on) tr.misalign[i][j] = t.misalign_sigma_urad[i] * 1e-6 * nm;
      }
      // the parasitic vibration oscillation: unit rms, scaled per sample
      st.osc[i] = bandlimited(gosc, 1.0, spec_.vib_band_hz[0], spec_.vib_band_hz[1]);
      st.osc_rms400[i] = st.osc[i].rms_of_average(1.0 / 400.0);
    }
  }
}

void imu_model::step_triad(int k, const double *x, double dt, double t, const imu_conditions &c,
                           double *y, bool &sat)
{
  const imu_triad_spec &s = k == 0 ? spec_.gyro : spec_.accel;
  imu_triad_truth &tr = tr_[k];
  triad_state &st = st_[k];
  const double bu = bias_unit_si(k);
  const double sqdt = std::sqrt(dt);
  double white_n[3], gm_n[3];
  for (int i = 0; i < 3; ++i) white_n[i] = st.white.normal();
  for (int i = 0; i < 3; ++i) gm_n[i] = st.gm.normal();
  for (int i = 0; i < 3; ++i) {
    double v = x[i];
    if (s.scale_on || s.misalign_on) {
      double e = tr.scale[i] * x[i];
      for (int j = 0; j < 3; ++j) e += tr.misalign[i][j] * x[j];
      v += e;
    }
    double b = 0.0;
    if (s.bias_on) b += tr.bias[i];
    tr.gm[i] = s.instability_on ? st.gm_x[i] : 0.0;
    b += tr.gm[i];
    const double L = c.vibrating ? c.vib_g_pp[i] : 0.0;
    tr.vib_shift[i] = 0.0;
    if (s.vib_on && c.vibrating)
      tr.vib_shift[i] = s.vib_shift_sigma[i] * bu * (L / s.vib_shift_ref_g_pp[i]) * st.shift_n[i];
    b += tr.vib_shift[i];
    tr.temp_bias[i] = s.temp_on ? s.temp_bias_per_degC_per_min[i] * bu * c.temp_rate_degC_per_min
                                : 0.0;
    b += tr.temp_bias[i];
    v += b * dt;
    const double rw = rw_si(s, k, i);
    if (s.white_on) {
      double kt = 1.0;
      if (s.temp_on) kt += s.temp_noise_per_degC[i] * std::max(0.0, c.temp_degC - s.temp_ref_degC);
      v += kt * rw * sqdt * white_n[i];
    }
    if (s.vib_on && c.vibrating && s.white_on && L > 0.0) {
      // rms of the oscillation's 400 Hz samples (each the average over
      // 2.5 ms, as the LN-200's output): sqrt(G^2 - 1) sigma_400 L / L_ref,
      // with sigma_400 = rw * sqrt(400 Hz) the white noise's per-sample sd
      // as a rate; divided by the unit oscillation's 2.5 ms-average rms
      // (about 0.9: the sinc loss of a ~100 Hz signal averaged over 2.5 ms)
      const double G = s.vib_gain[i];
      const double amp = std::sqrt(G * G - 1.0) * rw * 20.0 * (L / s.vib_gain_ref_g_pp[i]) /
                         st.osc_rms400[i];
      // v(t - dt) is the previous sample's v(t) when samples are contiguous
      // (to 1 ns: t - dt and the previous t differ by rounding); reusing it
      // also makes the increments telescope exactly
      const double t0 = t - dt;
      const double v0 = std::fabs(st.osc_t[i] - t0) < 1e-9 ? st.osc_v[i] : st.osc[i].v(t0);
      const double v1 = st.osc[i].v(t);
      st.osc_t[i] = t;
      st.osc_v[i] = v1;
      v += amp * (v1 - v0);
    }
    if (s.range_on) {
      const double r = s.range[i] * (k == 0 ? kDegToRad : kG0) * dt;
      if (v > r) {
        v = r;
        sat = true;
      } else if (v < -r) {
        v = -r;
        sat = true;
      }
    }
    if (s.quant_on) {
      const double acc = v + st.resid[i];
      const double q = std::nearbyint(acc / s.lsb[i]) * s.lsb[i];
      st.resid[i] = acc - q;
      v = q;
    }
    y[i] = v;
    // advance the Gauss-Markov state to the next sample (exact discretisation)
    if (s.instability_on)
      st.gm_x[i] = phi_[k][i] * st.gm_x[i] + q_[k][i] * gm_n[i];
  }
}

imu_output imu_model::apply(const double exact_dtheta[3], const double exact_dv[3], double dt,
                            double t, const imu_conditions &c)
{
  imu_output out;
  if (dt != phi_dt_) {
    for (int k = 0; k < 2; ++k) {
      const imu_triad_spec &s = k == 0 ? spec_.gyro : spec_.accel;
      for (int i = 0; i < 3; ++i) {
        const double tau = s.instability_tau_s[i];
        const double phi = tau > 0.0 ? std::exp(-dt / tau) : 0.0;
        phi_[k][i] = phi;
        // sqrt(q), q = sigma^2 (1 - phi^2)
        q_[k][i] = s.instability_sigma[i] * bias_unit_si(k) * std::sqrt(1.0 - phi * phi);
      }
    }
    phi_dt_ = dt;
  }
  if (c.vibrating && !was_vibrating_) {
    // a new vibrating segment: new, uncorrelated per-axis mean shifts
    for (int k = 0; k < 2; ++k)
      for (int i = 0; i < 3; ++i) st_[k].shift_n[i] = st_[k].shift.normal();
  }
  was_vibrating_ = c.vibrating;
  step_triad(0, exact_dtheta, dt, t, c, out.dtheta, out.saturated);
  step_triad(1, exact_dv, dt, t, c, out.dv, out.saturated);
  // acquisition board: the draws happen every sample (fixed stream use)
  const double u_drop = board_.uniform(), u_spike = board_.uniform();
  const std::uint64_t which = board_.next_u64();
  if (spec_.spike_on && u_spike < spec_.spike_rate) {
    const int ch = static_cast<int>((which >> 1) % 6);
    const double sign = (which & 1) ? 1.0 : -1.0;
    const bool gyro = ch < 3;
    const int i = ch % 3;
    const imu_triad_spec &s = gyro ? spec_.gyro : spec_.accel;
    double amp = (gyro ? spec_.spike_gyro_dps * kDegToRad : spec_.spike_accel_mps2) * dt;
    if (s.quant_on) amp = std::nearbyint(amp / s.lsb[i]) * s.lsb[i];  // stays on the LSB grid
    if (amp != 0.0) {
      (gyro ? out.dtheta : out.dv)[i] += sign * amp;
      out.spike = true;
    }
  }
  if (spec_.drop_on && u_drop < spec_.drop_rate) out.dropped = true;
  // a stuck channel: the board repeats the channel's last word for
  // stuck_samples samples (its own stream, drawn every sample)
  const double u_stuck = stuck_rng_.uniform();
  const std::uint64_t ch = stuck_rng_.next_u64() % 6;
  if (spec_.stuck_on && stuck_left_ == 0 && u_stuck < spec_.stuck_rate) {
    stuck_left_ = std::max(1L, static_cast<long>(spec_.stuck_samples));
    stuck_ch_ = static_cast<int>(ch);
    stuck_val_ = last_out_[stuck_ch_];
    out.stuck_start = true;
  }
  if (stuck_left_ > 0) {
    if (stuck_ch_ < 3)
      out.dtheta[stuck_ch_] = stuck_val_;
    else
      out.dv[stuck_ch_ - 3] = stuck_val_;
    out.stuck = true;
    --stuck_left_;
  }
  for (int i = 0; i < 3; ++i) {
    last_out_[i] = out.dtheta[i];
    last_out_[i + 3] = out.dv[i];
  }
  return out;
}

}  // namespace bn
