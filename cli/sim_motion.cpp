// sim_motion.cpp: trajectory models of the simulator (sim_motion.h).
// All in double whatever bn_real is: the simulator is the navigator's oracle.
#include "sim_motion.h"

#include <algorithm>
#include <cmath>

#include "borenav/bn_survey.h"

namespace bn {
namespace sim {

namespace {
const double kPi = 3.14159265358979323846;
}

vec3 add(const vec3 &a, const vec3 &b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
vec3 sub(const vec3 &a, const vec3 &b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
vec3 scale(const vec3 &a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(const vec3 &a, const vec3 &b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
vec3 cross(const vec3 &a, const vec3 &b)
{
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
double norm(const vec3 &a) { return std::sqrt(dot(a, a)); }
vec3 unit(const vec3 &a)
{
  double n = norm(a);
  return n > 0 ? scale(a, 1.0 / n) : a;
}
vec3 mul(const mat3 &A, const vec3 &v)
{
  return {A.m[0][0] * v.x + A.m[0][1] * v.y + A.m[0][2] * v.z,
          A.m[1][0] * v.x + A.m[1][1] * v.y + A.m[1][2] * v.z,
          A.m[2][0] * v.x + A.m[2][1] * v.y + A.m[2][2] * v.z};
}
vec3 tmul(const mat3 &A, const vec3 &v)
{
  return {A.m[0][0] * v.x + A.m[1][0] * v.y + A.m[2][0] * v.z,
          A.m[0][1] * v.x + A.m[1][1] * v.y + A.m[2][1] * v.z,
          A.m[0][2] * v.x + A.m[1][2] * v.y + A.m[2][2] * v.z};
}
mat3 mul(const mat3 &A, const mat3 &B)
{
  mat3 C;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      C.m[i][j] = A.m[i][0] * B.m[0][j] + A.m[i][1] * B.m[1][j] + A.m[i][2] * B.m[2][j];
  return C;
}
mat3 transpose(const mat3 &A)
{
  mat3 C;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) C.m[i][j] = A.m[j][i];
  return C;
}
mat3 rotation(const vec3 &k, double a)
{
  // Rodrigues: R = I + sin a [k x] + (1 - cos a) [k x]^2, written with the
  // half angle (1 - cos a = 2 sin^2(a/2)) to keep small angles accurate.
  mat3 R;
  if (a == 0.0 || (k.x == 0.0 && k.y == 0.0 && k.z == 0.0)) return R;
  double s = std::sin(a), h = std::sin(0.5 * a), c1 = 2.0 * h * h;
  double K[3][3] = {{0, -k.z, k.y}, {k.z, 0, -k.x}, {-k.y, k.x, 0}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double kk = K[i][0] * K[0][j] + K[i][1] * K[1][j] + K[i][2] * K[2][j];
      R.m[i][j] += s * K[i][j] + c1 * kk;
    }
  return R;
}
mat3 dcm_from_euler(double th, double ph, double ps)
{
  double cth = std::cos(th), sth = std::sin(th), cph = std::cos(ph), sph = std::sin(ph),
         cps = std::cos(ps), sps = std::sin(ps);
  mat3 C;
  C.m[0][0] = cps * cph + sps * sth * sph;
  C.m[0][1] = sps * cth;
  C.m[0][2] = cps * sph - sps * sth * cph;
  C.m[1][0] = -sps * cph + cps * sth * sph;
  C.m[1][1] = cps * cth;
  C.m[1][2] = -sps * sph - cps * sth * cph;
  C.m[2][0] = -cth * sph;
  C.m[2][1] = sth;
  C.m[2][2] = cth * cph;
  return C;
}

// ---- profiles --------------------------------------------------------------

double piece::end_value() const
{
  return q0 + 0.5 * (r0 + r1) * (tb - ta);
}

void piece::eval(double t, double &q, double &qd, double &qdd) const
{
  double T = tb - ta;
  double tau = std::min(std::max(t - ta, 0.0), T);
  if (T <= 0.0) {
    q = q0, qd = r0, qdd = 0.0;
    return;
  }
  double x = kPi * tau / T, dr = r1 - r0;
  q = q0 + r0 * tau + 0.5 * dr * (tau - T / kPi * std::sin(x));
  qd = r0 + 0.5 * dr * (1.0 - std::cos(x));
  qdd = 0.5 * dr * kPi / T * std::sin(x);
}

void profile::append(double T, double r0, double r1)
{
  if (!(T > 0.0)) return;
  piece p;
  p.ta = end_time();
  p.tb = p.ta + T;
  p.q0 = q_end_;
  p.r0 = r0;
  p.r1 = r1;
  if (!pieces_.empty()) p.q0 = pieces_.back().end_value();
  pieces_.push_back(p);
  q_end_ = p.end_value();
}

double profile::move(double dq, double rate, double ramp_s)
{
  if (dq == 0.0 || !(rate > 0.0)) return 0.0;
  double R = dq > 0 ? rate : -rate, ad = std::fabs(dq);
  if (ramp_s <= 0.0) {
    append(ad / rate, R, R);
    return ad / rate;
  }
  if (ad >= rate * ramp_s) {
    // two blends of ramp_s (each covers R ramp_s / 2) and a cruise between
    double cruise = (ad - rate * ramp_s) / rate;
    append(ramp_s, 0.0, R);
    append(cruise, R, R);
    append(ramp_s, R, 0.0);
    return 2.0 * ramp_s + cruise;
  }
  // short move: keep the blends' acceleration (rate/ramp) and lower the peak
  double Tr = std::sqrt(ad * ramp_s / rate), Rp = R * Tr / ramp_s;
  append(Tr, 0.0, Rp);
  append(Tr, Rp, 0.0);
  return 2.0 * Tr;
}

std::size_t profile::find(double t) const
{
  std::size_t n = pieces_.size();
  if (cur_ < n && pieces_[cur_].ta <= t && t < pieces_[cur_].tb) return cur_;
  if (cur_ + 1 < n && pieces_[cur_ + 1].ta <= t && t < pieces_[cur_ + 1].tb) return ++cur_;
  // binary search: first piece with tb > t
  std::size_t lo = 0, hi = n;
  while (lo < hi) {
    std::size_t mid = (lo + hi) / 2;
    if (pieces_[mid].tb <= t)
      lo = mid + 1;
    else
      hi = mid;
  }
  if (lo >= n) lo = n - 1;
  cur_ = lo;
  return lo;
}

void profile::eval(double t, double &q, double &qd, double &qdd) const
{
  qd = qdd = 0.0;
  if (pieces_.empty()) {
    q = q_start_;
    return;
  }
  if (t < pieces_.front().ta) {
    q = pieces_.front().q0;
    return;
  }
  if (t >= pieces_.back().tb) {
    q = q_end_;
    return;
  }
  pieces_[find(t)].eval(t, q, qd, qdd);
}

double profile::max_rate(double ta, double tb) const
{
  double r = 0.0;
  if (pieces_.empty() || tb < pieces_.front().ta || ta >= pieces_.back().tb) return 0.0;
  for (std::size_t i = find(std::max(ta, pieces_.front().ta)); i < pieces_.size(); ++i) {
    const piece &p = pieces_[i];
    if (p.ta > tb) break;
    r = std::max(r, std::max(std::fabs(p.r0), std::fabs(p.r1)));
  }
  return r;
}

// ---- the trajectory ----------------------------------------------------------

namespace {

vec3 direction_w(double inc, double azi)
{
  // tool axis (downhole) in ENU
  return {std::sin(inc) * std::sin(azi), std::sin(inc) * std::cos(azi), -std::cos(inc)};
}

// point, tangent and normal of an arc at u metres from its start
void arc_point(const arc &A, double u, vec3 &p, vec3 &t, vec3 &n)
{
  if (A.kappa == 0.0) {
    p = add(A.p0, scale(A.t0, u));
    t = A.t0;
    n = vec3{};
    return;
  }
  double x = A.kappa * u, s = std::sin(x), c = std::cos(x), h = std::sin(0.5 * x);
  p = add(A.p0, add(scale(A.t0, s / A.kappa), scale(A.n0, 2.0 * h * h / A.kappa)));
  t = add(scale(A.t0, c), scale(A.n0, s));
  n = add(scale(A.t0, -s), scale(A.n0, c));
}

}  // namespace

bool trajectory::set_path(const std::vector<station> &st, const vec3 &a_b, const vec3 &r_b,
                          double gtf0, double ref_azi, std::string *err)
{
  arcs_.clear();
  if (st.empty()) {
    if (err) *err = "the well plan has no station";
    return false;
  }
  // tool axes in body: z_t = a_b, y_t = r_b made perpendicular, x_t = y_t x z_t
  vec3 zt = unit(a_b), yt = unit(sub(r_b, scale(zt, dot(r_b, zt)))), xt = cross(yt, zt);
  // tool frame in w at the first station
  vec3 t = direction_w(st[0].inc_rad, st[0].azi_rad), up{0, 0, 1};
  vec3 h = sub(up, scale(t, dot(up, t)));
  if (norm(h) < 1e-9)
    h = {std::sin(ref_azi), std::cos(ref_azi), 0.0};
  h = unit(h);
  vec3 rho = cross(t, h);
  vec3 r = add(scale(h, std::cos(gtf0)), scale(rho, std::sin(gtf0)));
  vec3 x = cross(r, t);
  // C_b2w = C_t2w C_t2b^T
  mat3 Ct2w, Ct2b;
  const vec3 cw[3] = {x, r, t}, cb[3] = {xt, yt, zt};
  for (int j = 0; j < 3; ++j) {
    Ct2w.m[0][j] = cw[j].x, Ct2w.m[1][j] = cw[j].y, Ct2w.m[2][j] = cw[j].z;
    Ct2b.m[0][j] = cb[j].x, Ct2b.m[1][j] = cb[j].y, Ct2b.m[2][j] = cb[j].z;
  }
  mat3 C = mul(Ct2w, transpose(Ct2b));
  // station positions by minimum curvature (bn_survey.h, double), the
  // survey listing's TVD/north/east: w is (east, north, -TVD) from station 1
  bn_survey_station_d s1{st[0].md_m, st[0].inc_rad, st[0].azi_rad, 0.0, 0.0, 0.0};
  md_ = profile(st[0].md_m);
  if (st.size() == 1) {
    arc A;
    A.md0 = A.md1 = st[0].md_m;
    A.t0 = t;
    A.C0 = C;
    arcs_.push_back(A);
  }
  for (std::size_t i = 0; i + 1 < st.size(); ++i) {
    double L = st[i + 1].md_m - st[i].md_m;
    vec3 t1 = direction_w(st[i].inc_rad, st[i].azi_rad),
         t2 = direction_w(st[i + 1].inc_rad, st[i + 1].azi_rad);
    double beta = 2.0 * std::atan2(norm(sub(t2, t1)), norm(add(t2, t1)));
    if (!(L > 0.0)) {
      if (L == 0.0 && beta < 1e-12) continue;
      if (err)
        *err = "station " + std::to_string(i + 2) + ": measured depth does not increase";
      return false;
    }
    if (beta > kPi - 1e-6) {
      if (err) *err = "station " + std::to_string(i + 2) + ": direction reverses (no unique arc)";
      return false;
    }
    bn_survey_station_d s2{st[i + 1].md_m, st[i + 1].inc_rad, st[i + 1].azi_rad, 0, 0, 0};
    if (bn_survey_next_d(&s1, &s2, nullptr) != BN_OK) {
      if (err) *err = "station " + std::to_string(i + 2) + ": no minimum-curvature course";
      return false;
    }
    arc A;
    A.md0 = st[i].md_m;
    A.md1 = st[i + 1].md_m;
    A.p0 = {s1.east_m, s1.north_m, -s1.tvd_m};
    A.t0 = t1;
    A.C0 = C;
    if (beta > 1e-12) {
      A.kappa = beta / L;
      A.n0 = unit(sub(t2, scale(t1, std::cos(beta))));
      A.b = unit(cross(t1, A.n0));
    }
    C = mul(rotation(A.b, beta), C);
    s1 = s2;
    arcs_.push_back(A);
  }
  if (arcs_.empty()) {
    if (err) *err = "the well plan has no course";
    return false;
  }
  body_.clear();
  begin_body_segment(0.0, vec3{0, 0, 1});
  return true;
}

void trajectory::set_point(const mat3 &C_b2w)
{
  arcs_.clear();
  arc A;
  A.t0 = {0, 0, -1};
  A.C0 = C_b2w;
  arcs_.push_back(A);
  md_ = profile(0.0);
  body_.clear();
  begin_body_segment(0.0, vec3{0, 0, 1});
}

body_segment &trajectory::begin_body_segment(double ta, const vec3 &axis)
{
  mat3 B;
  if (!body_.empty()) {
    body_segment &prev = body_.back();
    prev.tb = ta;
    B = mul(prev.B, rotation(prev.axis, prev.phi.end_value()));
  }
  body_segment s;
  s.ta = ta;
  s.tb = ta;
  s.axis = unit(axis);
  s.phi = profile(0.0);
  s.phi.set_start_time(ta);
  s.B = B;
  body_.push_back(s);
  return body_.back();
}

void trajectory::finish(double t_end)
{
  t_end_ = t_end;
  kmax_ = 0.0;
  for (const arc &A : arcs_) kmax_ = std::max(kmax_, A.kappa);
  body_.back().tb = std::max(t_end, body_.back().phi.end_time());
  knots_.clear();
  for (const piece &p : md_.pieces()) knots_.push_back(p.ta), knots_.push_back(p.tb);
  for (const body_segment &s : body_) {
    knots_.push_back(s.ta);
    for (const piece &p : s.phi.pieces()) knots_.push_back(p.ta), knots_.push_back(p.tb);
  }
  // times where md crosses an interior station (the curvature jumps there)
  for (std::size_t i = 1; i < arcs_.size(); ++i) {
    double m = arcs_[i].md0;
    for (const piece &p : md_.pieces()) {
      double qa = p.q0, qb = p.end_value();
      if (!((qa < m && m < qb) || (qb < m && m < qa))) continue;
      double lo = p.ta, hi = p.tb, q, qd, qdd;
      for (int it = 0; it < 200 && hi - lo > 0.0; ++it) {
        double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi) break;
        p.eval(mid, q, qd, qdd);
        if ((q < m) == (qa < m))
          lo = mid;
        else
          hi = mid;
      }
      knots_.push_back(hi);
    }
  }
  std::sort(knots_.begin(), knots_.end());
  knots_.erase(std::unique(knots_.begin(), knots_.end()), knots_.end());
}

const arc &trajectory::find_arc(double md) const
{
  std::size_t n = arcs_.size();
  if (arc_cur_ >= n) arc_cur_ = 0;
  while (arc_cur_ + 1 < n && md >= arcs_[arc_cur_].md1) ++arc_cur_;
  while (arc_cur_ > 0 && md < arcs_[arc_cur_].md0) --arc_cur_;
  return arcs_[arc_cur_];
}

const body_segment *trajectory::find_body(double t) const
{
  std::size_t n = body_.size();
  if (body_cur_ >= n) body_cur_ = 0;
  while (body_cur_ + 1 < n && t >= body_[body_cur_ + 1].ta) ++body_cur_;
  while (body_cur_ > 0 && t < body_[body_cur_].ta) --body_cur_;
  return &body_[body_cur_];
}

void trajectory::eval(double t, kinematics &k) const
{
  double md, mdd, mddd;
  md_.eval(t, md, mdd, mddd);
  const arc &A = find_arc(md);
  vec3 p, tan, nrm;
  arc_point(A, md - A.md0, p, tan, nrm);
  vec3 v_ax = scale(tan, mdd);
  vec3 a_ax = add(scale(tan, mddd), scale(nrm, A.kappa * mdd * mdd));
  double s = A.kappa * (md - A.md0), sd = A.kappa * mdd, sdd = A.kappa * mddd;

  const body_segment *bs = find_body(t);
  double phi, phid, phidd;
  bs->phi.eval(t, phi, phid, phidd);
  mat3 Cin = mul(mul(A.C0, bs->B), rotation(bs->axis, phi));
  mat3 C = A.kappa != 0.0 ? mul(rotation(A.b, s), Cin) : Cin;
  vec3 c = tmul(Cin, A.b);
  vec3 w = add(scale(c, sd), scale(bs->axis, phid));
  vec3 wd = add(add(scale(c, sdd), scale(cross(bs->axis, c), -sd * phid)), scale(bs->axis, phidd));

  k.t_s = t;
  k.md_m = md;
  k.md_rate_mps = mdd;
  k.C_b2w = C;
  k.w_wb_b = w;
  k.p_w = add(p, mul(C, L_b_));
  k.v_w = add(v_ax, mul(C, cross(w, L_b_)));
  k.a_w = add(a_ax, mul(C, add(cross(wd, L_b_), cross(w, cross(w, L_b_)))));
  k.stationary = mdd == 0.0 && mddd == 0.0 && phid == 0.0 && phidd == 0.0;
}

double trajectory::max_rate(double ta, double tb) const
{
  double r = kmax_ * md_.max_rate(ta, tb);
  // body segments are contiguous in time: from the one holding ta onwards
  find_body(ta);
  for (std::size_t i = body_cur_; i < body_.size() && body_[i].ta <= tb; ++i)
    r += body_[i].phi.max_rate(ta, tb);
  return r;
}

bool trajectory::has_rotary() const
{
  const double rotary_rps = 10.0 * 2.0 * kPi / 60.0;  // 10 rpm
  for (const body_segment &s : body_)
    for (const piece &p : s.phi.pieces())
      if (std::fabs(p.r0) > rotary_rps || std::fabs(p.r1) > rotary_rps) return true;
  return false;
}

}  // namespace sim
}  // namespace bn
