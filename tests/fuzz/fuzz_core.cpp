// fuzz_core.cpp: the core's per-sample step fed arbitrary bytes as samples
// (dt and the six increments from the bytes: near nominal, or NaN, +-Inf,
// huge, tiny, denormal, zero, negative, any 8-byte double).  Built twice:
// BN_FUZZ_CORE 0 runs bn_mech_step, 1 runs bn_nav_step (with the aids --
// height, axial speed, borehole, and with header bits 6-7 = 01 the depth reading
// and the hole line -- and the forced stationary decision also driven by
// the bytes).
// Checked, per step (the contracts of bn_mech.h / bn_nav.h): no crash or
// undefined behaviour; a rejected sample leaves the instance bit-identical
// (bn_mech: any error status; bn_nav: BN_E_ARG / BN_E_NANINF / BN_E_RANGE,
// the guard's refusals, the whole bn_nav), so the next good sample continues
// as if the bad one had not come; whatever the status, the state stays
// finite (position, velocity, attitude; for bn_nav the 1-sigmas are finite
// and >= 0 while every sample taken was physically possible, see
// plausible()); bn_nav takes no sample beyond the guard's limits
// (bn_guard_limit: an absurd but finite dv = 1e300 is refused there).
// bn_mech_step alone integrates absurd samples (the state becomes absurd,
// then every later step fails with BN_E_STATE, the state kept): refusing
// them is the guard's job, in front of it in bn_nav_step.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "borenav/bn_mech.h"
#include "borenav/bn_nav.h"
#include "fuzz_common.h"

namespace {

[[maybe_unused]] bool finite_state(const bn_nav_state &x)
{
  const bn_real v[] = {x.lat_rad, x.lon_rad, x.h_m, x.lat_lo, x.lon_lo, x.h_lo,
                       x.v_l[0], x.v_l[1], x.v_l[2], x.q_b2l[0], x.q_b2l[1], x.q_b2l[2],
                       x.q_b2l[3], x.q_lo[0], x.q_lo[1], x.q_lo[2]};
  for (bn_real e : v)
    if (!std::isfinite(e)) return false;
  return true;
}

void read_sample(bn_fuzz::bytes &in, double rate, bn_sample &s)
{
  const double dt = 1.0 / rate;
  s.dt_s = static_cast<bn_real>(in.value(dt));
  for (int i = 0; i < 3; ++i) s.dtheta_b[i] = static_cast<bn_real>(in.value(7.29e-5 * dt));
  s.dv_b[0] = static_cast<bn_real>(in.value(0.0));
  s.dv_b[1] = static_cast<bn_real>(in.value(0.0));
  s.dv_b[2] = static_cast<bn_real>(in.value(9.81 * dt));
}

[[maybe_unused]] double max_abs(const bn_real M[BN_EKF_NMAX][BN_EKF_NMAX], int n)
{
  double mx = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (!(std::fabs(double(M[i][j])) <= mx)) mx = std::fabs(double(M[i][j]));
  return mx;
}

// BN_FUZZ_TRACE_P: the filter's matrices around each prediction
[[maybe_unused]] void trace_hook(void *, const bn_ekf *f, int phase)
{
  if (phase == BN_EKF_HOOK_BEFORE_PREDICT)
    std::fprintf(stderr, "  predict: T %g f_l_dt %g %g %g C_dt00 %g max|P| %g\n",
                 double(f->acc.T_s), double(f->acc.f_l_dt[0]), double(f->acc.f_l_dt[1]),
                 double(f->acc.f_l_dt[2]), double(f->acc.C_dt[0][0]), max_abs(f->P, f->n));
  else
    std::fprintf(stderr, "  after: max|Phi| %g max|W| %g max|P| %g\n", max_abs(f->Phi, f->n),
                 max_abs(f->W, f->n), max_abs(f->P, f->n));
}

// A sample a real IMU could give: dt in [1e-6, 10] s, |f| <= 1e4 m/s^2
// (1000 g), |w| <= 1e3 rad/s.  The filter's 1-sigmas are held finite only
// while every sample taken was such: bn_nav_step takes absurd but finite
// samples (dv = 1e300), and the covariance then overflows (refusing them is
// the sensor-stream guard's job, issue 11).
[[maybe_unused]] bool plausible(const bn_sample &s)
{
  const double dt = double(s.dt_s);
  if (!(dt >= 1e-6 && dt <= 10.0)) return false;
  for (int i = 0; i < 3; ++i)
    if (!(std::fabs(double(s.dv_b[i])) <= 1e4 * dt) ||
        !(std::fabs(double(s.dtheta_b[i])) <= 1e3 * dt))
      return false;
  return true;
}

// Every channel's mean rate over its own interval inside bn_guard_limit
// (the interval: one nominal one for a gap sample in the increment form).
[[maybe_unused]] bool within_limits(const bn_guard_cfg &c, const bn_sample &s)
{
  const double dt = double(s.dt_s), nom = double(c.dt_nom_s);
  const double own = (dt > double(c.gap_ratio) * nom && c.inc_nominal) ? nom : dt;
  for (int i = 0; i < 6; ++i) {
    const double x = double(i < 3 ? s.dtheta_b[i] : s.dv_b[i - 3]);
    if (!(std::fabs(x / own) <= double(bn_guard_limit(&c, i)) * (1.0 + 1e-6))) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  bn_fuzz::bytes in(data, size);
  static const bool trace = std::getenv("BN_FUZZ_TRACE") != nullptr;  // per-step log
  static const double rates[] = {400.0, 100.0, 1.0, 2000.0};
  const uint8_t hdr = in.u8();
  const double rate = rates[hdr & 3];
  bn_nav_state x0;
  const bn_real v0[3] = {BN_R(0.0), BN_R(0.0), BN_R(0.0)};
  bn_nav_state_set(&x0, BN_R(0.0), BN_R(0.0), BN_R(0.0), v0, BN_R(0.0), BN_R(0.0),
                   BN_R(0.0));
  bn_nav_state_set_position(&x0, 51.08 * 0.017453292519943295, -114.13 * 0.017453292519943295,
                            1106.6);
#if BN_FUZZ_CORE == 0
  bn_mech_cfg cfg = bn_mech_cfg_default();
  cfg.coning = (hdr >> 2) & 1;
  cfg.sculling = (hdr >> 3) & 1;
  cfg.first_order = (hdr >> 4) & 1;
  cfg.hold_height = (hdr >> 5) & 1;
  cfg.hold_height_m = BN_R(1106.6);
  bn_mech m;
  BN_FUZZ_CHECK(bn_mech_init(&m, &cfg, &x0) == BN_OK);
  for (int k = 0; k < 4096 && !in.empty(); ++k) {
    bn_sample s;
    read_sample(in, rate, s);
    const bn_mech before = m;
    const bn_status st = bn_mech_step(&m, &s);
    if (trace)
      std::fprintf(stderr, "%d: dt %g dth %g %g %g dv %g %g %g -> %d; lat %g h %g v %g %g %g\n", k,
                   double(s.dt_s), double(s.dtheta_b[0]), double(s.dtheta_b[1]),
                   double(s.dtheta_b[2]), double(s.dv_b[0]), double(s.dv_b[1]), double(s.dv_b[2]),
                   int(st), double(m.x.lat_rad), double(m.x.h_m), double(m.x.v_l[0]),
                   double(m.x.v_l[1]), double(m.x.v_l[2]));
    if (st < 0) BN_FUZZ_CHECK(std::memcmp(&before, &m, sizeof before) == 0);
    BN_FUZZ_CHECK(finite_state(m.x));
  }
#else
  bn_nav_cfg cfg = bn_nav_cfg_default(static_cast<bn_real>(rate));
  cfg.filter = ((hdr >> 2) & 1) == 0;
  cfg.zupt_on = ((hdr >> 3) & 1) == 0;
  cfg.zaru = ((hdr >> 4) & 1) == 0;
  cfg.adapt_noise = ((hdr >> 5) & 1) == 0;
  // header bits 6-7 = 01: the drilling states (the along-hole distance and
  // the hole line, bn_ekf.h); then ops 246 and 247 are a depth reading and
  // a hole-line update instead of axial speeds (the corpus of before has no
  // header with those bits, and runs as it did)
  const bool drilling = ((hdr >> 6) & 3) == 1;
  if (drilling) {
    cfg.ekf.along_hole = 1;
    cfg.ekf.hole_line = 1;
  }
  static bn_nav n;  // large: not on the stack
  BN_FUZZ_CHECK(bn_nav_init(&n, &cfg, &x0) == BN_OK);
  if (trace && std::getenv("BN_FUZZ_TRACE_P")) n.ekf.hook = trace_hook;
  bn_nav_solution sol;
  // every sample taken so far was physically possible (see plausible())
  bool plausible_only = true;
  auto check = [&] {
    bn_nav_get_solution(&n, &sol);
    BN_FUZZ_CHECK(std::isfinite(sol.lat_rad) && std::isfinite(sol.lon_rad) &&
                  std::isfinite(sol.h_m));
    for (int i = 0; i < 3; ++i) {
      BN_FUZZ_CHECK(std::isfinite(sol.v_l[i]));
      if (!plausible_only) continue;
      BN_FUZZ_CHECK(sol.sigma_pos_m[i] >= 0 && std::isfinite(sol.sigma_pos_m[i]));
      BN_FUZZ_CHECK(sol.sigma_vel_mps[i] >= 0 && std::isfinite(sol.sigma_vel_mps[i]));
      BN_FUZZ_CHECK(sol.sigma_att_rad[i] >= 0 && std::isfinite(sol.sigma_att_rad[i]));
    }
    for (int i = 0; i < 4; ++i) BN_FUZZ_CHECK(std::isfinite(sol.q_b2l[i]));
  };
  for (int k = 0; k < 4096 && !in.empty(); ++k) {
    const uint8_t op = in.u8();
    if (op < 240) {
      bn_sample s;
      read_sample(in, rate, s);
      static bn_nav before;
      before = n;
      const bn_status st = bn_nav_step(&n, &s);
      const bool refused = st == BN_E_ARG || st == BN_E_NANINF || st == BN_E_RANGE;
      if (!refused && !plausible(s)) plausible_only = false;
      // the guard's limits (bn_guard_limit) are inside plausible(): an
      // accepted sample beyond them is a guard that let a corrupt word in
      if (!refused) BN_FUZZ_CHECK(within_limits(n.guard.cfg, s));
      if (trace)
        std::fprintf(stderr, "%d: dt %g dth %g %g %g dv %g %g %g -> %d; lat %g h %g v %g %g %g\n",
                     k, double(s.dt_s), double(s.dtheta_b[0]), double(s.dtheta_b[1]),
                     double(s.dtheta_b[2]), double(s.dv_b[0]), double(s.dv_b[1]),
                     double(s.dv_b[2]), int(st), double(n.mech.x.lat_rad), double(n.mech.x.h_m),
                     double(n.mech.x.v_l[0]), double(n.mech.x.v_l[1]), double(n.mech.x.v_l[2]));
      if (trace)
        std::fprintf(stderr, "   P00 %g P33 %g P66 %g qa %g qg %g flags %u\n", double(n.ekf.P[0][0]),
                     double(n.ekf.P[3][3]), double(n.ekf.P[6][6]), double(n.ekf.q_scale_a),
                     double(n.ekf.q_scale_g), n.flags);
      if (trace && std::getenv("BN_FUZZ_TRACE_P")) {
        for (int i = 0; i < n.ekf.n; ++i) std::fprintf(stderr, " %.3g", double(n.ekf.P[i][i]));
        double mx = 0;
        for (int i = 0; i < n.ekf.n; ++i)
          for (int j = 0; j < n.ekf.n; ++j)
            if (!(std::fabs(double(n.ekf.P[i][j])) <= mx)) mx = std::fabs(double(n.ekf.P[i][j]));
        std::fprintf(stderr, "  T %g max|P| %g x0 %g\n", double(n.ekf.acc.T_s), mx, double(n.ekf.x[0]));
      }
      if (refused) BN_FUZZ_CHECK(std::memcmp(&before, &n, sizeof before) == 0);
    } else if (op < 244) {
      const double h = in.value(1106.6);
      const bn_real sig = static_cast<bn_real>(in.value(0.1));
      const bn_status st = bn_nav_aid_height(&n, h, sig);
      if (trace) std::fprintf(stderr, "%d: height %g sigma %g -> %d\n", k, h, double(sig), int(st));
    } else if (drilling && op == 246) {
      const double md = in.value(100.0);
      const bn_real sig = static_cast<bn_real>(in.value(0.02));
      const bn_status st = bn_nav_aid_depth(&n, md, sig);
      if (trace) std::fprintf(stderr, "%d: depth %g sigma %g -> %d\n", k, md, double(sig), int(st));
    } else if (drilling && op == 247) {
      const bn_real lever[3] = {static_cast<bn_real>(in.value(0.01)), BN_R(0.0), BN_R(0.0)};
      const bn_real sig = static_cast<bn_real>(in.value(0.01));
      const bn_status st = bn_nav_aid_hole_line(&n, lever, sig);
      if (trace)
        std::fprintf(stderr, "%d: hole line lever %g sigma %g -> %d\n", k, double(lever[0]),
                     double(sig), int(st));
    } else if (op < 248) {
      const bn_real a[3] = {BN_R(0.0), BN_R(0.0), BN_R(1.0)};
      const bn_real v = static_cast<bn_real>(in.value(0.0));
      const bn_real sig = static_cast<bn_real>(in.value(0.01));
      const bn_status st = bn_nav_aid_axial_speed(&n, a, v, sig);
      if (trace) std::fprintf(stderr, "%d: axial %g sigma %g -> %d\n", k, double(v), double(sig), int(st));
    } else if (op < 252) {
      const bn_real xt[3] = {BN_R(1.0), BN_R(0.0), BN_R(0.0)};
      const bn_real yt[3] = {BN_R(0.0), BN_R(1.0), BN_R(0.0)};
      const bn_real lever[3] = {static_cast<bn_real>(in.value(0.01)), BN_R(0.0), BN_R(0.0)};
      const bn_real sig = static_cast<bn_real>(in.value(0.05));
      const bn_status st = bn_nav_aid_borehole(&n, xt, yt, lever, sig);
      if (trace)
        std::fprintf(stderr, "%d: borehole lever %g sigma %g -> %d\n", k, double(lever[0]),
                     double(sig), int(st));
    } else {
      bn_nav_force_stationary(&n, static_cast<uint8_t>(op - 252));  // 0..3 (3: out of range)
      if (trace) std::fprintf(stderr, "%d: force %d\n", k, op - 252);
    }
    check();
  }
#endif
  return 0;
}
