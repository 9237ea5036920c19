// test_sim_coning: the simulator's exact increments and analytic derivatives.
//
//  1. Coning (closed form).  A tool spinning about its axis a at rate Ws
//     while its axis turns about a fixed axis b at rate Wc (here: a horizontal
//     circular arc flown at constant speed, so b = up) has the body rate
//     w(t) = Wc R(a, -Ws t) c + Ws a, c = C0^T b (the classical coning motion
//     when c is not along a).  Its integral over (ta, tb] is closed form:
//       int R(a,-Ws t) c dt = c_par T + (sin Ws tb - sin Ws ta)/Ws c_perp
//                             + (cos Ws tb - cos Ws ta)/Ws (a x c_perp)
//     with c_par = (a.c) a, c_perp = c - c_par.  The Earth rate is set to 0
//     for this part (its closed form would mix the frequencies).  Limit:
//     1e-12 rad per sample (the bound; double rounding of a
//     0.03 rad increment is 5e-18).
//  2. Analytic derivatives against central differences of the motion itself:
//     velocity vs position, acceleration vs velocity, body rate vs attitude
//     (skew part of C(t-h)^T C(t+h) / 2h), on a rotary run with a lever arm
//     through a build section.  Central differences with h = 1e-4 s err by
//     about h^2/6 times the third derivative: limits below are a few times
//     that.
//  3. Increments vs the rates: over a short interval the increment divided
//     by dt equals the mid-point rate to O(dt^2).
#include <cmath>
#include <cstdio>

#include "check.h"
#include "scenario.h"
#include "sim_sensor.h"

using namespace bn::sim;

namespace {
const double kPi = 3.14159265358979323846, kDeg = kPi / 180.0;

// set_path with the default tool frame
bool set_path_ok(trajectory &tr, const std::vector<station> &st, std::string &err)
{
  return tr.set_path(st, vec3{0, 0, -1}, vec3{0, 1, 0}, 0.0, 0.0, &err);
}

vec3 closed_form_dtheta(const vec3 &a, const vec3 &c, double Wc, double Ws, double ta, double tb)
{
  vec3 cpar = scale(a, dot(a, c)), cperp = sub(c, cpar), axc = cross(a, cperp);
  // R(a, -phi) v = v cos phi - sin phi (a x v) for v perpendicular to a
  // => int cos(Ws t) dt c_perp - int sin(Ws t) dt (a x c_perp)
  double Ic = (std::sin(Ws * tb) - std::sin(Ws * ta)) / Ws;
  double Is = -(std::cos(Ws * tb) - std::cos(Ws * ta)) / Ws;
  vec3 body = add(add(scale(cpar, tb - ta), scale(cperp, Ic)), scale(axc, -Is));
  return add(scale(body, Wc), scale(a, Ws * (tb - ta)));
}

void coning_case(const char *label, double rate_hz, double Ws, double Wc, double seconds)
{
  // horizontal arc: inclination 90, azimuth 0 -> 90 deg over L metres
  const double L = 1000.0, kappa = (kPi / 2) / L, V = Wc / kappa;
  std::vector<station> st = {{0.0, 90 * kDeg, 0.0}, {L, 90 * kDeg, 90 * kDeg}};
  trajectory tr;
  std::string err;
  if (!set_path_ok(tr, st, err)) {
    check_true(err.c_str(), 0);
    return;
  }
  tr.md().append(seconds, V, V);
  body_segment &b = tr.begin_body_segment(0.0, vec3{0, 0, -1});
  b.phi.append(seconds, Ws, Ws);
  tr.finish(seconds);
  bn_earth E = *bn_earth_wgs84();
  E.we_rps = 0.0;
  sensor sn(tr, E, 51.0 * kDeg, -114.0 * kDeg, 1000.0);
  // c = C0^T b: C0 the attitude at md 0, b the arc's binormal (up for a
  // right-hand turn seen from above... computed from the motion at t = 0)
  kinematics k0;
  tr.eval(0.0, k0);
  // The axis b (w frame) is t0 x n0: t0 = north, n0 = east -> b = north x east = -up
  vec3 bw = cross(vec3{0, 1, 0}, vec3{1, 0, 0});
  vec3 c = tmul(k0.C_b2w, bw);
  vec3 a{0, 0, -1};
  long n = static_cast<long>(seconds * rate_hz);
  double worst = 0.0;
  for (long i = 0; i < n; ++i) {
    double ta = i / rate_hz, tb = (i + 1) / rate_hz;
    increments inc;
    sn.integrate(ta, tb, inc);
    vec3 ref = closed_form_dtheta(a, c, Wc, Ws, ta, tb);
    worst = std::fmax(worst, norm(sub(inc.dtheta_b, ref)));
  }
  char l[160];
  std::snprintf(l, sizeof l, "%s: worst |dtheta - closed form| (rad)", label);
  check_near(l, worst, 0.0, 1e-12, 0.0);
}

}  // namespace

int main()
{
  // 1. coning: 400 Hz rotary (120 rpm) with a 0.5 rad/s cone; 1 Hz lab-like
  //    (1 deg/s spin, 0.5 deg/s cone); a fast case at the gyro range
  coning_case("coning 400 Hz, 120 rpm, cone 0.5 rad/s", 400.0, 4 * kPi, 0.5, 20.0);
  coning_case("coning 1 Hz, 1 deg/s, cone 0.5 deg/s", 1.0, 1 * kDeg, 0.5 * kDeg, 1200.0);
  coning_case("coning 400 Hz, 160 rpm, cone 2 rad/s", 400.0, 160 * 2 * kPi / 60, 2.0, 5.0);

  // 2. derivatives on a rotary preset-like scenario through a build
  {
    const char *text =
        "lat_deg = 51\nlon_deg = -114\nh_m = 1000\nrate_hz = 400\n"
        "lever_arm_m = 0.02, 0.01, 0\n"
        "station = 0, 10, 30\nstation = 30, 40, 80\nstation = 60, 40, 80\n"
        "gtf_deg = 20\nrop_mph = 900\nrop_ramp_s = 3\nrpm = 100\nrpm_ramp_s = 2\n"
        "stand_m = 0\nhold = 1\ndrill = 59\nhold = 1\n";
    scenario sc;
    std::string err;
    if (!check_true("parse the derivative scenario", parse_scenario(text, "t", ".", sc, err)))
      std::printf("%s\n", err.c_str());
    else {
      const trajectory &tr = *sc.traj;
      const double h = 1e-4;
      double ev = 0, ea = 0, ew = 0;
      for (double t = 0.37; t < sc.duration_s - 1; t += 0.731) {
        kinematics km, k0, kp;
        tr.eval(t - h, km);
        tr.eval(t, k0);
        tr.eval(t + h, kp);
        ev = std::fmax(ev, norm(sub(scale(sub(kp.p_w, km.p_w), 0.5 / h), k0.v_w)));
        ea = std::fmax(ea, norm(sub(scale(sub(kp.v_w, km.v_w), 0.5 / h), k0.a_w)));
        mat3 D = mul(transpose(km.C_b2w), kp.C_b2w);  // = exp([w x] 2h) to O(h^3)
        vec3 w{0.25 / h * (D.m[2][1] - D.m[1][2]), 0.25 / h * (D.m[0][2] - D.m[2][0]),
               0.25 / h * (D.m[1][0] - D.m[0][1])};
        // skew part of exp(2h[w x]) is sin(2h|w|)/(2h|w|) [w x]: correct it
        double wn = norm(k0.w_wb_b), x = 2 * h * wn;
        if (x > 0) w = scale(w, x / std::sin(x));
        ew = std::fmax(ew, norm(sub(w, k0.w_wb_b)));
      }
      // |v''| ~ w^2 |L| w (rotary, 10.5 rad/s, 2.2 cm): h^2/6 * 25 m/s^3 ~ 4e-8
      check_near("velocity = d position/dt (m/s)", ev, 0.0, 1e-6, 0.0);
      // |a''| ~ w^4 |L| ~ 270 m/s^4: h^2/6 * 270 ~ 5e-7
      check_near("acceleration = d velocity/dt (m/s^2)", ea, 0.0, 5e-6, 0.0);
      // rate: h^2 terms of the ramps and the cone, well below 1e-8 rad/s
      check_near("body rate = attitude derivative (rad/s)", ew, 0.0, 1e-7, 0.0);

      // 3. increment / dt vs the mid-point rate over 1e-4 s: O(dt^2 w'') ~ 1e-8 * 1e3
      sensor sn(tr, *bn_earth_wgs84(), sc.lat_rad, sc.lon_rad, sc.h_m);
      double ei = 0, ef = 0;
      for (double t = 0.5; t < sc.duration_s - 1; t += 1.37) {
        increments inc;
        const double d = 1e-4;
        sn.integrate(t - d / 2, t + d / 2, inc);
        vec3 w, f;
        sn.rates(t, w, f);
        ei = std::fmax(ei, norm(sub(scale(inc.dtheta_b, 1 / d), w)));
        ef = std::fmax(ef, norm(sub(scale(inc.dv_b, 1 / d), f)));
      }
      check_near("dtheta/dt = mid-point w_ib_b (rad/s)", ei, 0.0, 1e-6, 0.0);
      check_near("dv/dt = mid-point f_b (m/s^2)", ef, 0.0, 1e-5, 0.0);

      // a stationary point of a well reads f = C_l2b [0,0,g], |w_ib| = We
      truth tr0;
      sn.state(0.0, tr0);
      vec3 fl = mul(tr0.C_b2l, tr0.f_b);
      check_near("at rest: f up = g (m/s^2)", fl.z, sn.gravity(tr0.lat_rad, tr0.h_m), 1e-12, 0);
      check_near("at rest: f east (m/s^2)", fl.x, 0.0, 1e-12, 0);
      check_near("at rest: f north (m/s^2)", fl.y, 0.0, 1e-12, 0);
      check_near("at rest: |w_ib| = We (rad/s)", norm(tr0.w_ib_b), bn_earth_wgs84()->we_rps,
                 1e-18, 0);
      check_true("t = 0 is stationary", tr0.stationary);
    }
  }
  return check_failures();
}
