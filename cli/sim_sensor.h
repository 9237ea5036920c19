// sim_sensor.h: exact IMU increments and truth from a trajectory
// (sim_motion.h); docs/simulator.md.
//
// For one sample interval (ta, tb]:
//   dtheta_b = integral of w_ib_b dt,   dv_b = integral of f_b dt
// (what a rate-integrating gyro and a pulse-integrating accelerometer
// output, in the body axes of each instant; bn_sample of bn_config.h), with
//   w_ib_b = w_wb_b + C_b2e^T [0, 0, We]       (w is fixed to the Earth)
//   f_b    = C_b2e^T (r_e'' + 2 W_ie x r_e' - g_e)
//   g_e    = C_l2e [0, 0, -g(lat, h)]          (normal gravity of bn_earth.h,
//                                               evaluated in double)
// r_e = r0_e + C_w2e p_w the IMU's ECEF position, r_e' and r_e'' from the
// trajectory's analytic velocity and acceleration.  This is the same
// physics as f_l = dv_l/dt + (2 w_ie_l + w_el_l) x v_l - g_l, written in the
// Earth frame so that no transport rate is needed.  The integrals are
// Gauss-Legendre quadrature (6 nodes, exact for polynomials of degree 11)
// on sub-intervals split at every knot of the trajectory (where a rate or
// an acceleration may jump) and short enough that the body turns by at most
// 0.25 rad in each: the quadrature error is then far below double rounding
// (tests/unit/test_sim_coning.cpp: 1e-12 rad on closed-form coning).
#ifndef BN_CLI_SIM_SENSOR_H
#define BN_CLI_SIM_SENSOR_H

#include "borenav/bn_earth.h"
#include "sim_motion.h"

namespace bn {
namespace sim {

// One sample's increments over (t0_s, t1_s].
struct increments {
  double t0_s = 0, t1_s = 0;
  vec3 dtheta_b;  // rad
  vec3 dv_b;      // m/s
};

// The hook for sensor errors (the next issue's error model): takes the exact
// increments of one sample, in time order, and returns the measured ones.
class imu_model {
 public:
  virtual ~imu_model() = default;
  virtual void measure(const increments &exact, increments &measured) = 0;
};

// --imu ideal: the measured increments are the exact ones.
class ideal_imu : public imu_model {
 public:
  void measure(const increments &exact, increments &measured) override { measured = exact; }
};

// The start point (lat0, lon0, h0) is the IMU's position at t = 0: w's
// origin is moved there (with a lever arm the spin axis is beside it).
//
// The true state at one instant, in the trajectory CSV's terms.
struct truth {
  double t_s = 0;
  double lat_rad = 0, lon_rad = 0, h_m = 0;
  vec3 enu_m;    // from the start point in its tangent plane (= p_w)
  vec3 v_l;      // ENU velocity (m/s) in the local-level frame at the point
  mat3 C_b2l;    // attitude
  double md_m = 0;
  bool stationary = false;
  vec3 w_ib_b, f_b;  // instantaneous rate (rad/s) and specific force (m/s^2)
};

class sensor {
 public:
  // E: Earth model (copied); start point geodetic (rad, rad, m)
  sensor(const trajectory &traj, const bn_earth &E, double lat0_rad, double lon0_rad,
         double h0_m);
  // exact increments over (ta, tb]
  void integrate(double ta, double tb, increments &out) const;
  // the state at t
  void state(double t, truth &out) const;
  // instantaneous w_ib_b and f_b at t
  void rates(double t, vec3 &w_ib_b, vec3 &f_b) const;
  // normal gravity (m/s^2) of the Earth model, in double
  double gravity(double lat_rad, double h_m) const;

 private:
  const trajectory &traj_;
  bn_earth E_;
  double r0_e_[3];
  mat3 C_w2e_;
  vec3 p0_w_;  // the IMU's position at t = 0 in w (the lever arm), the origin of enu_m
};

// pitch, roll, azimuth (rad) of C_b2l as bn_dcm_to_euler() gives them, in
// double; returns true when pitch is within tol_rad of +-90 deg (roll set
// to 0 there).
bool euler_from_dcm(const mat3 &C_b2l, double tol_rad, double &pitch, double &roll,
                    double &azimuth);

// Drilling angles of conventions.md from C_b2l (double): inclination,
// borehole azimuth, gravity toolface (rad; azimuth and toolface 0 when the
// tool is within 1e-3 rad of vertical).
void drilling_angles(const mat3 &C_b2l, const vec3 &a_b, const vec3 &r_b, double &inc,
                     double &azi, double &gtf);

}  // namespace sim
}  // namespace bn
#endif
