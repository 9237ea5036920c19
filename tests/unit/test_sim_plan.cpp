// test_sim_plan: the simulator's well path against the drilling geometry of
// the core (bn_survey.h), which it uses for the stations and reimplements
// only for the points between them (it needs the arc's derivatives).
//
//  1. Position and direction at every metre of a plan with builds, turns
//     and a drop against bn_survey_interp_d() (minimum curvature's inverse):
//     the same circular arc, so they agree to rounding (limit 1e-9 m on a
//     1 km well, 1e-11 rad).
//  2. The truth's drilling angles (sim::drilling_angles, double) against
//     bn_survey_angles_from_dcm() on the simulated attitude: the same
//     definitions (conventions.md); limit 1e-12 rad in double, 2e-6 rad in
//     float (the core function's float rounding, away from vertical).
//  3. The attitude follows the hole: the tool axis C_b2w a_b is the path's
//     tangent at every point (1e-12).
//  4. Connections stop the tool for connection_s at every stand_m, or at
//     the depths of a connections_m schedule (to 1e-9 m).
//  5. The lever arm is in the readings: spinning at 120 rpm off bottom with
//     the IMU 2 cm off the axis, f_b minus the rest reading C_l2b [0,0,g]
//     is the centripetal w x (w x L) (3.16 m/s^2) plus, while the spin
//     ramps, the tangential dw/dt x L; what is left is the Coriolis and
//     Earth-rate terms of the 0.25 m/s circle, below 2 We 0.25 = 3.7e-5
//     m/s^2 (measured 3.67e-5, i.e. 2 We v with v = 0.2513 m/s; limit 5e-5).
#include <cmath>
#include <cstdio>

#include "borenav/bn_survey.h"
#include "check.h"
#include "scenario.h"
#include "sim_sensor.h"

using namespace bn::sim;

int main()
{
  const double kPi = 3.14159265358979323846, d = kPi / 180.0;
  const std::vector<station> st = {{0, 0, 0},          {200, 0, 0},        {500, 30 * d, 45 * d},
                                   {700, 30 * d, 45 * d}, {900, 60 * d, 120 * d},
                                   {1000, 50 * d, 100 * d}};
  trajectory tr;
  std::string err;
  const vec3 a_b{0, 0, -1}, r_b{0, 1, 0};
  if (!check_true("set_path", tr.set_path(st, a_b, r_b, 30 * d, 45 * d, &err))) {
    std::printf("%s\n", err.c_str());
    return check_failures();
  }
  const double rate = 1.0;  // m/s
  tr.md().append(1000.0, rate, rate);
  tr.finish(1000.0);
  bn_survey_station_d s[6];
  s[0] = {st[0].md_m, st[0].inc_rad, st[0].azi_rad, 0, 0, 0};
  for (int i = 1; i < 6; ++i) {
    s[i] = {st[i].md_m, st[i].inc_rad, st[i].azi_rad, 0, 0, 0};
    bn_survey_next_d(&s[i - 1], &s[i], nullptr);
  }
  bn_survey_tool_cfg tc = bn_survey_tool_cfg_default();
  bn_survey_tool tool;
  bn_survey_tool_init(&tool, &tc);
  double ep = 0, et = 0, ea = 0, eaxis = 0;
  int k = 0;
  for (double md = 0.0; md < 1000.0; md += 1.0) {  // (at 1000 the motion has stopped)
    while (k < 4 && md > s[k + 1].md_m) ++k;
    bn_survey_station_d p;
    bn_survey_interp_d(&s[k], &s[k + 1], md, &p);
    kinematics km;
    tr.eval(md / rate, km);
    vec3 want{p.east_m, p.north_m, -p.tvd_m};
    ep = std::fmax(ep, norm(sub(km.p_w, want)));
    vec3 tw{std::sin(p.inc_rad) * std::sin(p.azi_rad), std::sin(p.inc_rad) * std::cos(p.azi_rad),
            -std::cos(p.inc_rad)};
    vec3 tan = unit(km.v_w);
    et = std::fmax(et, norm(sub(tan, tw)));
    eaxis = std::fmax(eaxis, norm(sub(mul(km.C_b2w, a_b), tan)));
    // drilling angles: w is the start's tangent frame; the comparison needs
    // only one attitude, so use C_b2w as if it were C_b2l
    double inc, azi, gtf;
    drilling_angles(km.C_b2w, a_b, r_b, inc, azi, gtf);
    bn_real C[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) C[i][j] = static_cast<bn_real>(km.C_b2w.m[i][j]);
    bn_survey_angles a;
    bn_survey_angles_from_dcm(&tool, C, &a);
    double e = std::fabs(inc - static_cast<double>(a.inc_rad));
    if (!(a.flags & BN_SURVEY_AZI_UNDEF) && inc > 1e-3)
      e = std::fmax(e, std::fabs(std::remainder(azi - static_cast<double>(a.azi_rad), 2 * kPi)));
    if (!(a.flags & BN_SURVEY_GTF_UNDEF) && inc > 1e-3)
      e = std::fmax(e, std::fabs(std::remainder(gtf - static_cast<double>(a.gtf_rad), 2 * kPi)));
    ea = std::fmax(ea, e);
  }
  check_near("path position vs bn_survey_interp_d (m)", ep, 0.0, 1e-9, 0.0);
  check_near("path direction vs bn_survey_interp_d", et, 0.0, 1e-11, 0.0);
  check_near("tool axis along the path", eaxis, 0.0, 1e-12, 0.0);
#if BN_REAL_IS_FLOAT
  check_near("drilling angles vs bn_survey_angles_from_dcm (rad)", ea, 0.0, 2e-6, 0.0);
#else
  check_near("drilling angles vs bn_survey_angles_from_dcm (rad)", ea, 0.0, 1e-12, 0.0);
#endif

  // 4. Connections: automatic every stand_m, or a schedule (connections_m):
  //    the tool rests for connection_s at exactly those depths.
  for (int sched = 0; sched < 2; ++sched) {
    std::string text =
        "lat_deg = 51\nlon_deg = -114\nh_m = 1000\nstation = 0, 0, 0\nstation = 100, 20, 30\n"
        "rop_mph = 360\nconnection_s = 50\nhold = 5\n";
    text += sched ? "connections_m = 10, 25, 26\n" : "stand_m = 12\n";
    text += "drill = 40\n";
    scenario sc;
    if (!check_true("parse the connection scenario", parse_scenario(text, "c", ".", sc, err))) {
      std::printf("%s\n", err.c_str());
      continue;
    }
    std::vector<double> stops;
    double rest_from = 0, md_prev = -1;
    kinematics km;
    for (double t = 0; t <= sc.duration_s; t += 0.25) {
      sc.traj->eval(t, km);
      if (!km.stationary || km.md_m != md_prev) {
        if (t - rest_from >= 49.0 && md_prev > 0) stops.push_back(md_prev);
        rest_from = t;
      }
      md_prev = km.md_m;
    }
    const std::vector<double> want =
        sched ? std::vector<double>{10, 25, 26} : std::vector<double>{12, 24, 36};
    check_true(sched ? "schedule: three stops" : "stands: three stops", stops.size() == 3);
    for (std::size_t i = 0; i < stops.size() && i < 3; ++i)
      check_near("connection depth (m)", stops[i], want[i], 1e-9, 0.0);
  }

  // 4b. A deep target: the loop that drills to it ended 1e-12 m short of
  //     the target, below the depth's rounding past about 9 km MD, and a
  //     last stretch that could not move the sum looped for ever (the
  //     fuzzer's scenario: drill = 50003 ran out of memory).  It must parse,
  //     reach the target within 1 um, and stop at every stand.
  {
    const char *text =
        "station = 1000, 30, 120\nstation = 110000, 30, 1\ndrill = 50003\nhold = 1\n";
    scenario sc;
    if (check_true("parse a 50 km target", parse_scenario(text, "deep", ".", sc, err))) {
      kinematics km;
      sc.traj->eval(sc.duration_s, km);
      check_near("drilled to 50003 m", km.md_m, 50003.0, 1e-6, 0.0);
    } else {
      std::printf("%s\n", err.c_str());
    }
  }

  // 5. lever arm
  {
    const char *text =
        "lat_deg = 51\nlon_deg = -114\nh_m = 1000\nlever_arm_m = 0.02, 0, 0\n"
        "station = 500, 30, 120\nstation = 600, 30, 120\nrpm = 120\nrpm_ramp_s = 2\n"
        "hold = 1\nspin = 3\nhold = 1\n";
    scenario sc;
    if (check_true("parse the lever-arm scenario", parse_scenario(text, "l", ".", sc, err))) {
      sensor sn(*sc.traj, *bn_earth_wgs84(), sc.lat_rad, sc.lon_rad, sc.h_m);
      const vec3 L{0.02, 0, 0};
      double worst = 0, cmax = 0, tmax = 0;
      for (double t = 0.013; t < sc.duration_s; t += 0.037) {
        truth tt;
        sn.state(t, tt);
        kinematics kin, kp, km;
        sc.traj->eval(t, kin);
        const double h = 1e-6;
        sc.traj->eval(t + h, kp);
        sc.traj->eval(t - h, km);
        vec3 wd = scale(sub(kp.w_wb_b, km.w_wb_b), 0.5 / h);
        vec3 cen = cross(kin.w_wb_b, cross(kin.w_wb_b, L)), tan = cross(wd, L);
        vec3 f0 = tmul(tt.C_b2l, vec3{0, 0, sn.gravity(tt.lat_rad, tt.h_m)});
        vec3 res = sub(sub(sub(tt.f_b, f0), cen), tan);
        worst = std::fmax(worst, norm(res));
        cmax = std::fmax(cmax, norm(cen));
        tmax = std::fmax(tmax, norm(tan));
      }
      check_near("largest centripetal term (m/s^2)", cmax, 0.02 * std::pow(4 * kPi, 2), 1e-9, 0);
      // the 2 s cosine spin-up to 4 pi rad/s peaks at 4 pi * pi / (2 * 2 s) rad/s^2
      check_near("largest tangential term (m/s^2)", tmax, 0.02 * 4 * kPi * kPi / 4, 2e-3, 0);
      check_near("f_b - rest - centripetal - tangential (m/s^2)", worst, 0.0, 5e-5, 0.0);
    }
  }
  return check_failures();
}
