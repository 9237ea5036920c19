// sim_motion.h: the simulator's trajectory models (docs/simulator.md).
//
// A motion is position and attitude as analytic functions of time, with
// their first and second derivatives in closed form, so that the sensor
// readings (sim_sensor.h) come from the motion's own derivatives and never
// from the mechanization (src/mech.c).
//
// Frames: w is the East-North-Up tangent frame of the start point, fixed to
// the Earth (its origin is the start point, at the given geodetic position);
// b is the body frame of conventions.md.  The tool axis a_b and the toolface
// reference r_b are in body axes (default a_b = -z, r_b = +y).
//
// Model, evaluated at time t:
//   md(t)                  measured depth of the spin axis point (m), a
//                          piecewise profile (cosine-blended rates)
//   p_axis(md)             point on the well path in w (m): circular arcs
//                          between plan stations (minimum curvature), so
//                          dp/dmd = t(md) (unit tangent), dt/dmd = kappa n
//   C_b2w(t) = R(b_k, kappa_k (md - md_k)) * C_k * B_j * R(a_j, phi_j(t))
//              R(axis, angle) a rotation; the first factor turns the tool
//              along arc k about the arc's fixed binormal b_k (parallel
//              transport: no twist about the tool axis while sliding); C_k
//              the attitude at the arc's start; B_j the product of the
//              body rotations completed before body segment j; the last
//              factor the body rotation of segment j about its body axis
//              a_j (lab rotations, toolface indexing, string rotation).
//   w_wb_b = s' c + phi' a_j,  c = (C_k B_j R(a_j, phi))^T b_k, s = kappa (md - md_k)
//   dw_wb_b/dt = s'' c - s' phi' a_j x c + phi'' a_j
//   IMU position p = p_axis + C_b2w L_b (L_b the lever arm from the spin axis),
//   v = v_axis + C_b2w (w x L_b), a = a_axis + C_b2w (dw/dt x L_b + w x (w x L_b)).
#ifndef BN_CLI_SIM_MOTION_H
#define BN_CLI_SIM_MOTION_H

#include <cstddef>
#include <string>
#include <vector>

namespace bn {
namespace sim {

struct vec3 {
  double x = 0, y = 0, z = 0;
};
struct mat3 {
  double m[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
};

vec3 add(const vec3 &a, const vec3 &b);
vec3 sub(const vec3 &a, const vec3 &b);
vec3 scale(const vec3 &a, double s);
double dot(const vec3 &a, const vec3 &b);
vec3 cross(const vec3 &a, const vec3 &b);
double norm(const vec3 &a);
vec3 unit(const vec3 &a);
vec3 mul(const mat3 &A, const vec3 &v);    // A v
vec3 tmul(const mat3 &A, const vec3 &v);   // A^T v
mat3 mul(const mat3 &A, const mat3 &B);    // A B
mat3 transpose(const mat3 &A);
mat3 rotation(const vec3 &unit_axis, double angle_rad);  // Rodrigues, active
// R_b^l of conventions.md from pitch, roll, azimuth (rad)
mat3 dcm_from_euler(double pitch_rad, double roll_rad, double azimuth_rad);

// One piece of a scalar profile on [ta, tb]: the rate blends from r0 to r1
// by a half cosine, r(tau) = r0 + (r1 - r0)(1 - cos(pi tau/T))/2 (tau = t - ta,
// T = tb - ta), so the rate and the acceleration are continuous when pieces
// join at equal rates (the acceleration is zero at both ends of a blend).
//   q(tau)   = q0 + r0 tau + (r1 - r0)/2 (tau - T/pi sin(pi tau/T))
//   q'(tau)  = r(tau),   q''(tau) = (r1 - r0) pi/(2T) sin(pi tau/T)
struct piece {
  double ta = 0, tb = 0;  // interval (s)
  double q0 = 0;          // value at ta
  double r0 = 0, r1 = 0;  // rate at ta and at tb (unit/s)
  double end_value() const;
  void eval(double t, double &q, double &qd, double &qdd) const;
};

// A piecewise profile; pieces are contiguous and in time order.  Before the
// first piece and after the last the value is held.
class profile {
 public:
  explicit profile(double q_start = 0.0) : q_end_(q_start), q_start_(q_start) {}
  // append a piece of duration T (s) from the current end, rate r0 -> r1
  void append(double T, double r0, double r1);
  // append a move by dq at peak rate rate (> 0), blending up and down over
  // ramp_s each (shorter when the move is short); returns its duration (s)
  double move(double dq, double rate, double ramp_s);
  void hold(double T) { append(T, 0.0, 0.0); }
  double end_time() const { return pieces_.empty() ? t0_ : pieces_.back().tb; }
  double end_value() const { return q_end_; }
  void set_start_time(double t0) { t0_ = t0; }
  void eval(double t, double &q, double &qd, double &qdd) const;
  const std::vector<piece> &pieces() const { return pieces_; }
  // greatest |rate| over pieces overlapping [ta, tb] (unit/s)
  double max_rate(double ta, double tb) const;

 private:
  std::size_t find(double t) const;
  std::vector<piece> pieces_;
  double t0_ = 0.0;
  double q_end_, q_start_;
  mutable std::size_t cur_ = 0;
};

// A plan station in the w frame (md, direction)
struct station {
  double md_m = 0, inc_rad = 0, azi_rad = 0;
};

// A circular arc (or a straight line, kappa = 0) of the well path.
struct arc {
  double md0 = 0, md1 = 0;  // measured depth range (m)
  double kappa = 0;         // curvature (rad/m)
  vec3 p0, t0, n0, b;       // start point, unit tangent, unit normal, binormal t0 x n0 (w)
  mat3 C0;                  // tool attitude C_b2w at md0 (before body rotations)
};

// A body rotation segment: rotation about body axis a by phi(t).
struct body_segment {
  double ta = 0, tb = 0;  // its time span (s)
  vec3 axis;              // unit body axis
  profile phi;            // angle (rad) about it
  mat3 B;                 // product of the body rotations before it
};

// The full kinematic state at one time.
struct kinematics {
  double t_s = 0;
  double md_m = 0, md_rate_mps = 0;
  vec3 p_w, v_w, a_w;  // IMU position (m), velocity (m/s), acceleration (m/s^2) in w
  mat3 C_b2w;          // attitude
  vec3 w_wb_b;         // angular rate of b w.r.t. w (= w.r.t. the Earth), in b (rad/s)
  bool stationary = false;  // md and every rotation at rest (exactly)
};

// The trajectory: a well path (possibly a single point), an md profile, and
// body rotation segments.  eval() is const but keeps search cursors (samples
// come in time order), so one trajectory serves one thread.
class trajectory {
 public:
  // Build the path from stations (at least one); the first station is at the
  // origin of w.  gtf0_rad: gravity toolface at the first station;
  // ref_azi_rad: azimuth that stands for the high side where the path is
  // vertical.  a_b, r_b: tool axis and toolface reference (body).
  // Returns false with err set for a bad plan (md not increasing, opposite
  // directions).
  bool set_path(const std::vector<station> &st, const vec3 &a_b, const vec3 &r_b,
                double gtf0_rad, double ref_azi_rad, std::string *err);
  // A point path with a fixed attitude C_b2w (lab, static).
  void set_point(const mat3 &C_b2w);

  profile &md() { return md_; }
  const profile &md() const { return md_; }
  // Start a body rotation segment at time ta about body axis a (unit);
  // its profile starts at angle 0 and time ta.
  body_segment &begin_body_segment(double ta, const vec3 &axis);
  void set_lever_arm(const vec3 &L_b) { L_b_ = L_b; }
  const vec3 &lever_arm() const { return L_b_; }
  double path_end_md() const { return arcs_.empty() ? md_.end_value() : arcs_.back().md1; }
  double path_start_md() const { return arcs_.empty() ? md_.end_value() : arcs_.front().md0; }

  // Finish building: close the last body segment at t_end and compute the
  // knots (times where the motion is not smooth: piece ends, station
  // crossings).  Call before eval().
  void finish(double t_end);
  double end_time() const { return t_end_; }
  const std::vector<double> &knots() const { return knots_; }

  void eval(double t, kinematics &k) const;
  // upper bound of |w_wb_b| over [ta, tb] (rad/s), for quadrature spacing
  double max_rate(double ta, double tb) const;
  bool has_rotary() const;  // any body rotation faster than 10 rpm

 private:
  const arc &find_arc(double md) const;
  const body_segment *find_body(double t) const;
  std::vector<arc> arcs_;
  profile md_;
  std::vector<body_segment> body_;
  vec3 L_b_;
  mat3 C_point_;
  std::vector<double> knots_;
  double t_end_ = 0;
  double kmax_ = 0;  // largest curvature of the path (rad/m)
  mutable std::size_t arc_cur_ = 0, body_cur_ = 0;
};

}  // namespace sim
}  // namespace bn
#endif
