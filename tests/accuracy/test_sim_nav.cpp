// test_sim_nav: navigating each error-free preset of `borenav simulate`
// with the mechanization (bn_mech_step), from the true initial state,
// reproduces the simulator's truth.  The simulator computes its readings from
// the motion's analytic derivatives (cli/sim_motion.cpp, cli/sim_sensor.cpp)
// and never calls the mechanization, so this checks both against each other.
//
// Per preset, the largest error over the run of position (m, horizontal and
// vertical apart), velocity (m/s) and attitude (rad) is compared with a
// limit stated next to it (why that limit: the mechanization's own
// discretisation at the log rate, see docs/mechanization.md and
// docs/simulator.md).  The vertical channel is unstable (a height error
// grows as exp(t sqrt(2g/R)), time constant about 570 s), so the well is
// navigated with the true height imposed each step, as the thesis's pipe
// aiding does.
#include <cmath>
#include <cstdio>
#include <string>

#include "borenav/bn_math.h"
#include "borenav/bn_mech.h"
#include "check.h"
#include "scenario.h"
#include "sim_sensor.h"

using namespace bn::sim;

namespace {

struct limits {
  double horiz_m, vert_m, vel_mps, att_rad;
};

struct result {
  double horiz = 0, vert = 0, vel = 0, att = 0;
};

void to_real(const mat3 &C, bn_real R[3][3])
{
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R[i][j] = static_cast<bn_real>(C.m[i][j]);
}

// rotation angle of C_a^T C_b (rad)
double angle_between(const bn_real q[4], const mat3 &C)
{
  bn_real Rn[3][3];
  bn_q_to_dcm(q, Rn);
  double tr = 0;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) tr += static_cast<double>(Rn[k][i]) * C.m[k][i];
  // skew part for small angles (acos loses precision near 0)
  double s[3] = {0, 0, 0};
  for (int k = 0; k < 3; ++k) {
    s[0] += static_cast<double>(Rn[k][1]) * C.m[k][2] - static_cast<double>(Rn[k][2]) * C.m[k][1];
    s[1] += static_cast<double>(Rn[k][2]) * C.m[k][0] - static_cast<double>(Rn[k][0]) * C.m[k][2];
    s[2] += static_cast<double>(Rn[k][0]) * C.m[k][1] - static_cast<double>(Rn[k][1]) * C.m[k][0];
  }
  double sn = 0.5 * std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
  return std::atan2(sn, 0.5 * (tr - 1.0));
}

result navigate(const scenario &sc, bool impose_height)
{
  sensor sn(*sc.traj, *bn_earth_wgs84(), sc.lat_rad, sc.lon_rad, sc.h_m);
  truth t0;
  sn.state(0.0, t0);
  bn_mech_cfg cfg = bn_mech_cfg_default();
  bn_nav_state x0;
  bn_real v0[3] = {static_cast<bn_real>(t0.v_l.x), static_cast<bn_real>(t0.v_l.y),
                   static_cast<bn_real>(t0.v_l.z)};
  bn_nav_state_set(&x0, static_cast<bn_real>(t0.lat_rad), static_cast<bn_real>(t0.lon_rad),
                   static_cast<bn_real>(t0.h_m), v0, 0, 0, 0);
  // the attitude from the DCM (no Euler angles: cal-yup is at pitch 90)
  bn_real R[3][3];
  to_real(t0.C_b2l, R);
  bn_dcm_to_q(R, x0.q_b2l);
  // the float build rounds the start position; give it the residual
  x0.lat_lo = static_cast<bn_real>(t0.lat_rad - static_cast<double>(x0.lat_rad));
  x0.lon_lo = static_cast<bn_real>(t0.lon_rad - static_cast<double>(x0.lon_rad));
  x0.h_lo = static_cast<bn_real>(t0.h_m - static_cast<double>(x0.h_m));
  bn_mech m;
  if (bn_mech_init(&m, &cfg, &x0) != BN_OK) {
    check_true("bn_mech_init", 0);
    return result{};
  }
  const double lr = sc.log_rate_hz;
  const long n = static_cast<long>(std::floor(sc.duration_s * lr + 1e-9));
  result r;
  double M = 0, N = 0;
  {
    bn_real Mr, Nr;
    bn_earth_radii(bn_earth_wgs84(), static_cast<bn_real>(sc.lat_rad), &Mr, &Nr);
    M = static_cast<double>(Mr), N = static_cast<double>(Nr);
  }
  for (long k = 1; k <= n; ++k) {
    double ta = static_cast<double>(k - 1) / lr, tb = static_cast<double>(k) / lr;
    increments inc;
    sn.integrate(ta, tb, inc);
    bn_sample s;
    s.dt_s = static_cast<bn_real>(tb - ta);
    const double th[3] = {inc.dtheta_b.x, inc.dtheta_b.y, inc.dtheta_b.z},
                 dv[3] = {inc.dv_b.x, inc.dv_b.y, inc.dv_b.z};
    for (int i = 0; i < 3; ++i) {
      s.dtheta_b[i] = static_cast<bn_real>(th[i]);
      s.dv_b[i] = static_cast<bn_real>(dv[i]);
    }
    if (bn_mech_step(&m, &s) != BN_OK) {
      check_true("bn_mech_step", 0);
      return r;
    }
    truth tr;
    sn.state(tb, tr);
    if (impose_height) {
      m.x.h_m = static_cast<bn_real>(tr.h_m);
      m.x.h_lo = static_cast<bn_real>(tr.h_m - static_cast<double>(m.x.h_m));
      m.x.v_l[2] = static_cast<bn_real>(tr.v_l.z);
    }
    double dn = (bn_nav_state_lat(&m.x) - tr.lat_rad) * (M + tr.h_m);
    double de = (bn_nav_state_lon(&m.x) - tr.lon_rad) * (N + tr.h_m) * std::cos(tr.lat_rad);
    double dh = bn_nav_state_h(&m.x) - tr.h_m;
    double dvx = static_cast<double>(m.x.v_l[0]) - tr.v_l.x,
           dvy = static_cast<double>(m.x.v_l[1]) - tr.v_l.y,
           dvz = static_cast<double>(m.x.v_l[2]) - tr.v_l.z;
    bn_real q[4];
    bn_nav_state_attitude(&m.x, q);
    r.horiz = std::fmax(r.horiz, std::sqrt(dn * dn + de * de));
    r.vert = std::fmax(r.vert, std::fabs(dh));
    r.vel = std::fmax(r.vel, std::sqrt(dvx * dvx + dvy * dvy + dvz * dvz));
    r.att = std::fmax(r.att, angle_between(q, tr.C_b2l));
  }
  return r;
}

result run(const char *name, bool impose_height, const limits &lim, double log_rate_hz = 0)
{
  const preset_info *p = find_preset(name);
  scenario sc;
  std::string err;
  if (!p || !parse_scenario(p->text, name, ".", sc, err)) {
    check_true((std::string(name) + ": " + err).c_str(), 0);
    return result{};
  }
  if (log_rate_hz > 0) sc.log_rate_hz = log_rate_hz;
  result r = navigate(sc, impose_height);
  char b[64];
  std::snprintf(b, sizeof b, "%s at %g Hz: max ", name, sc.log_rate_hz);
  std::string l = b;
  check_near((l + "horizontal position error (m)").c_str(), r.horiz, 0.0, lim.horiz_m, 0.0);
  check_near((l + "vertical position error (m)").c_str(), r.vert, 0.0, lim.vert_m, 0.0);
  check_near((l + "velocity error (m/s)").c_str(), r.vel, 0.0, lim.vel_mps, 0.0);
  check_near((l + "attitude error (rad)").c_str(), r.att, 0.0, lim.att_rad, 0.0);
  return r;
}

}  // namespace

int main()
{
#if BN_REAL_IS_FLOAT
  // float: the increments are rounded to 6e-8 relative (a 1 Hz dv of
  // 9.8 m/s to 6e-7 m/s, an accelerometer "bias" of up to 6e-7 m/s^2 that
  // tilts the solution by 6e-8 rad, a Schuler amplitude of 0.4 m) and the
  // float mechanization keeps attitude to about 1e-6 rad
  // (docs/mechanization.md); the 1 Hz discretisation of the double build
  // below comes on top for the lab and the well.
  // Measured at rest: up to 6 cm horizontal, 0.82 m vertical (with g along
  // a horizontal body axis the vertical dv's rounding is a bias of about
  // half an ulp of 9.8 m/s per second, amplified by the free vertical
  // channel), 1.8e-3 m/s, 1e-7 rad; the lab run 6.9 cm, 4.4 cm, 4.9e-3 m/s,
  // 8.6e-7 rad.  Limits about 1.5x.
  const limits rest{0.1, 1.2, 2.7e-3, 1.6e-7};
  const limits lab{0.1, 0.07, 7.5e-3, 1.3e-6};
  // The well over 64 min: measured 0.52 m, 1.4 mm/s, 3.7e-7 rad at 1 Hz; a
  // tilt of 3.7e-7 rad has a Schuler amplitude of R * 3.7e-7 = 2.4 m, so the
  // position follows from the float attitude.  (At 10 Hz the float attitude
  // drifts further, to 2.7e-6 rad and 10 m: more steps, each rounded; a
  // finding for the float mechanization, docs/simulator.md.)  Limits 1.5x.
  const limits well{0.8, 1e-2, 2.2e-3, 5.6e-7};
  // rotary: measured 0.17 mm, 53 um, 8.1e-5 m/s, 3.1e-6 rad; limits 2x
  const limits rotary{3.5e-4, 1.1e-4, 1.7e-4, 6.3e-6};
#else
  // double, at rest (1 Hz, 20 min): the readings are constant and exact;
  // what remains is rounding in the mechanization: measured 6e-8 m,
  // 8e-11 m/s, 1.5e-14 rad; limits 1e-5 m, 1e-8 m/s, 1e-12 rad.
  const limits rest{1e-5, 1e-5, 1e-8, 1e-12};
  // the lab run at 1 Hz (21 min): 1 deg/s rotations with 2 s cosine blends;
  // the mechanization's two-sample coning and sculling corrections are
  // exact for constant and linearly changing rates, not for the blends, and
  // at 1 Hz that leaves a 6e-7 rad attitude error whose tilt drives the
  // position: measured 4.4 cm horizontal, 15 cm vertical (free vertical
  // channel), 4.9 mm/s.  Limits: 1.5x that.
  const limits lab{0.07, 0.22, 7.5e-3, 1e-6};
  // the well at 1 Hz (64 min), true height imposed: sliding at 180 m/h
  // through a 7.5 deg/30 m build, 5 connections with 30 deg toolface
  // indexing at 2 deg/s: measured 0.35 m, 1.2 mm/s, 7.8e-8 rad (a tilt of
  // 7.8e-8 rad has a Schuler amplitude of R * 7.8e-8 = 0.5 m).  Limits 1.5x.
  const limits well{0.52, 1e-6, 1.8e-3, 1.2e-7};
  // the rotary section at 400 Hz (8.6 s, 120 rpm, 2 cm lever arm, 3.2 m/s^2
  // centripetal, whose 0.25 m/s tangential velocity the navigator must
  // follow): measured 3.7 um, 6e-7 m/s, 2.7e-10 rad; limits 1e-4 m,
  // 1e-5 m/s, 1e-8 rad (a missing lever-arm term would be centimetres).
  const limits rotary{1e-4, 1e-4, 1e-5, 1e-8};
#endif
  for (const char *p : {"static", "cal-xup", "cal-xdown", "cal-yup", "cal-ydown", "cal-zup",
                        "cal-zdown"})
    run(p, false, rest);
  result lab1 = run("lab", false, lab);
  result well1 = run("well", true, well);
  run("rotary", false, rotary);
  // The 1 Hz errors of the lab run and the well are the mechanization's
  // discretisation, not the simulator's: at 10 Hz they fall by far more
  // than 10x (second order: 100x), which an error in the readings would not
  // do.  Checked on the attitude, the error that drives the rest.
  limits loose{1e3, 1e3, 1e3, 1e3};
  result lab10 = run("lab", false, loose, 10.0);
  result well10 = run("well", true, loose, 10.0);
#if BN_REAL_IS_FLOAT
  (void)lab1, (void)well1, (void)lab10, (void)well10;  // float rounding hides the order
#else
  check_true("lab: attitude error at 1 Hz / at 10 Hz > 30", lab1.att > 30 * lab10.att);
  check_true("well: attitude error at 1 Hz / at 10 Hz > 30", well1.att > 30 * well10.att);
  check_true("well: horizontal error at 1 Hz / at 10 Hz > 30", well1.horiz > 30 * well10.horiz);
#endif
  return check_failures();
}
