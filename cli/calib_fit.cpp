// calib_fit.cpp: static windows, up/down and multi-position calibration
// (calib_fit.h; equations in docs/calibration.md).
#include "calib_fit.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "sym_eigen.h"

namespace bn {

namespace {

const double kR2D = 180.0 / 3.14159265358979323846;

// parallel (Chan et al.) combination of two sample sets' means and M2
void merge_into(calib_block &a, const calib_block &b)
{
  if (b.n == 0) return;
  if (a.n == 0) {
    a = b;
    return;
  }
  double na = static_cast<double>(a.n), nb = static_cast<double>(b.n), n = na + nb;
  for (int i = 0; i < 3; ++i) {
    double df = b.f[i] - a.f[i], dw = b.w[i] - a.w[i];
    a.f[i] += df * nb / n;
    a.w[i] += dw * nb / n;
    a.m2f[i] += b.m2f[i] + df * df * na * nb / n;
    a.m2w[i] += b.m2w[i] + dw * dw * na * nb / n;
  }
  a.n += b.n;
  a.T += b.T;
  a.t1 = b.t1;
  a.line1 = b.line1;
}

double norm3(const double v[3]) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

std::string fmt(const char *f, double a)
{
  char b[64];
  std::snprintf(b, sizeof b, f, a);
  return b;
}

std::string where(const calib_block &s)
{
  char b[160];
  std::snprintf(b, sizeof b, "lines %ld-%ld (t = %.1f-%.1f s)", s.line0, s.line1, s.t0, s.t1);
  return b;
}

std::string dir_name(const int d[3])
{
  std::string s;
  const char *ax[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i)
    if (d[i]) s += std::string(d[i] > 0 ? "+" : "-") + ax[i];
  return s + " up";
}

}  // namespace

void block_builder::add(double t_end, double dt, long line, const double w[3], const double f[3])
{
  if (cur_.n == 0) {
    cur_ = calib_block();
    cur_.t0 = t_end - dt;
    cur_.line0 = line;
  }
  ++cur_.n;
  double n = static_cast<double>(cur_.n);
  for (int i = 0; i < 3; ++i) {  // Welford
    double df = f[i] - cur_.f[i], dw = w[i] - cur_.w[i];
    cur_.f[i] += df / n;
    cur_.w[i] += dw / n;
    cur_.m2f[i] += df * (f[i] - cur_.f[i]);
    cur_.m2w[i] += dw * (w[i] - cur_.w[i]);
  }
  cur_.T += dt;
  cur_.t1 = t_end;
  cur_.line1 = line;
  if (cur_.n >= block_n_) {
    blocks_.push_back(cur_);
    cur_.n = 0;
  }
}

void block_builder::finish()
{
  if (cur_.n * 2 >= block_n_) blocks_.push_back(cur_);
  cur_.n = 0;
}

bool find_static_windows(const std::vector<calib_block> &blocks, const segment_options &opt,
                         std::vector<static_window> &out, std::string &err)
{
  out.clear();
  std::vector<const calib_block *> run;
  calib_block sum;
  double longest = 0.0, max_rate = 0.0;
  auto close_run = [&]() {
    if (run.size() >= 3) {
      calib_block inner;  // drop the first and last block: transitions
      for (std::size_t i = 1; i + 1 < run.size(); ++i) merge_into(inner, *run[i]);
      longest = std::max(longest, inner.T);
      if (inner.T >= opt.min_static_s) {
        static_window w;
        w.s = inner;
        for (int i = 0; i < 3; ++i) {
          double dof = inner.n > 1 ? static_cast<double>(inner.n - 1) : 1.0;
          w.sd_f[i] = std::sqrt(inner.m2f[i] / dof);
          w.sd_w[i] = std::sqrt(inner.m2w[i] / dof);
        }
        out.push_back(w);
      }
    }
    run.clear();
    sum = calib_block();
  };
  for (const calib_block &b : blocks) {
    double r = norm3(b.w);
    max_rate = std::max(max_rate, r);
    bool stat = r < opt.rate_tol_rps;
    if (stat && !run.empty()) {
      double d[3] = {b.f[0] - sum.f[0], b.f[1] - sum.f[1], b.f[2] - sum.f[2]};
      if (norm3(d) < opt.accel_tol_mps2) {
        run.push_back(&b);
        merge_into(sum, b);
        continue;
      }
    }
    close_run();
    if (stat) {
      run.push_back(&b);
      merge_into(sum, b);
    }
  }
  close_run();
  if (out.empty()) {
    err = "no static window of at least " + fmt("%g", opt.min_static_s) +
          " s found: the log is not stationary (longest static stretch " + fmt("%.1f", longest) +
          " s, largest 1-block mean rate " + fmt("%.3g", max_rate * kR2D) +
          " deg/s; static means rate < " + fmt("%.3g", opt.rate_tol_rps * kR2D) +
          " deg/s and specific force steady within " + fmt("%g", opt.accel_tol_mps2) + " m/s^2)";
    return false;
  }
  // nominal orientation: nearest of the 26 cube directions
  for (static_window &w : out) {
    double fn = norm3(w.s.f), best = -2.0;
    int bd[3] = {0, 0, 1};
    for (int x = -1; x <= 1; ++x)
      for (int y = -1; y <= 1; ++y)
        for (int z = -1; z <= 1; ++z) {
          if (!x && !y && !z) continue;
          double dn = std::sqrt(static_cast<double>(x * x + y * y + z * z));
          double c = (w.s.f[0] * x + w.s.f[1] * y + w.s.f[2] * z) / (fn * dn);
          if (c > best) {
            best = c;
            bd[0] = x; bd[1] = y; bd[2] = z;
          }
        }
    for (int i = 0; i < 3; ++i) w.nominal[i] = bd[i];
    w.tilt_deg = std::acos(std::min(1.0, best)) * kR2D;
    if (w.tilt_deg > opt.max_tilt_deg) {
      char m[400];
      std::snprintf(m, sizeof m,
                    "static window at %s: gravity in body axes (%.4f, %.4f, %.4f) is %.2f deg from "
                    "the nearest nominal orientation (%s); the multi-position fit needs each window "
                    "within %g deg of a cube face, edge or corner (--max-tilt)",
                    where(w.s).c_str(), w.s.f[0] / fn, w.s.f[1] / fn, w.s.f[2] / fn, w.tilt_deg,
                    dir_name(bd).c_str(), opt.max_tilt_deg);
      err = m;
      return false;
    }
  }
  return true;
}

updown_axis updown_from_means(double la_up, double la_down, double lw_up, double lw_down, double g)
{
  updown_axis r;
  r.b = 0.5 * (la_up + la_down);                     // eq. 2.9
  r.s = (la_up - la_down - 2.0 * g) / (2.0 * g);     // eq. 2.10
  r.d = 0.5 * (lw_up + lw_down);                     // eq. 2.14
  return r;
}

bool fit_updown(const std::vector<static_window> &win, double g, calib_values &cal, std::string &err)
{
  cal = calib_values();
  const char *ax[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    double su[2] = {0, 0}, sw[2] = {0, 0}, n[2] = {0, 0};
    for (const static_window &w : win) {
      bool face = (w.nominal[(k + 1) % 3] == 0 && w.nominal[(k + 2) % 3] == 0);
      if (!face || w.nominal[k] == 0) continue;
      int j = w.nominal[k] > 0 ? 0 : 1;
      double nn = static_cast<double>(w.s.n);
      su[j] += nn * w.s.f[k];
      sw[j] += nn * w.s.w[k];
      n[j] += nn;
    }
    if (n[0] == 0 || n[1] == 0) {
      err = std::string("up/down method: no static window with the ") + ax[k] + " axis " +
            (n[0] == 0 ? "up" : "down") + " (eq. 2.9, 2.10, 2.14 need each axis up and down)";
      return false;
    }
    updown_axis r = updown_from_means(su[0] / n[0], su[1] / n[1], sw[0] / n[0], sw[1] / n[1], g);
    cal.accel_bias_mps2[k] = r.b;
    cal.accel_sm[k][k] = r.s;
    cal.gyro_bias_rps[k] = r.d;
  }
  return true;
}

bool fit_multi_position(const std::vector<static_window> &win, double g, double we, double lat_rad,
                        calib_fit_result &r, std::string &err)
{
  r = calib_fit_result();
  r.windows = static_cast<int>(win.size());
  // normalised regressors a~ = [1, d] (d the unit nominal direction);
  // true specific force f = g d
  std::vector<double> Nn(16, 0.0);
  double ntot = 0.0;
  std::vector<std::array<double, 4>> reg;
  for (const static_window &w : win) {
    double dn = std::sqrt(static_cast<double>(w.nominal[0] * w.nominal[0] + w.nominal[1] * w.nominal[1] +
                                              w.nominal[2] * w.nominal[2]));
    std::array<double, 4> a = {1.0, w.nominal[0] / dn, w.nominal[1] / dn, w.nominal[2] / dn};
    reg.push_back(a);
    double nk = static_cast<double>(w.s.n);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) Nn[i * 4 + j] += nk * a[i] * a[j];
    ntot += nk;
  }
  for (double &x : Nn) x /= ntot;
  std::vector<double> V;
  std::vector<double> ev = sym_eigen(Nn, 4, &V);
  if (!(ev[0] > 1e-6 * ev[3])) {
    const char *names[4] = {"the biases b_a",
                            "the x-axis sensitivities (scale factor S_xx, misalignments S_yx, S_zx)",
                            "the y-axis sensitivities (scale factor S_yy, misalignments S_xy, S_zy)",
                            "the z-axis sensitivities (scale factor S_zz, misalignments S_xz, S_yz)"};
    // a parameter is unobservable when it has weight in the null space
    // (the eigenvectors of the negligible eigenvalues)
    std::string which;
    for (int j = 0; j < 4; ++j) {
      double wsum = 0.0;
      for (int k = 0; k < 4; ++k)
        if (!(ev[k] > 1e-6 * ev[3])) wsum += V[j * 4 + k] * V[j * 4 + k];
      if (wsum > 0.1) which += std::string(which.empty() ? "" : "; ") + names[j];
    }
    std::string pos;
    for (const static_window &w : win) pos += std::string(pos.empty() ? "" : ", ") + dir_name(w.nominal);
    err = "the " + std::to_string(win.size()) + " static orientations found (" + pos +
          ") leave the accelerometer calibration unobservable: " + which +
          " cannot be separated (gravity must point along enough different body directions: "
          "use at least six positions, each axis up and down)";
    return false;
  }
  // Ninv of the unnormalised system N = D ntot Nn D, D = diag(1, g, g, g)
  double Ninv[4][4];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      double s = 0.0;
      for (int k = 0; k < 4; ++k) s += V[i * 4 + k] * V[j * 4 + k] / ev[k];
      double di = i ? g : 1.0, dj = j ? g : 1.0;
      Ninv[i][j] = s / (ntot * di * dj);
    }
  r.dof = static_cast<int>(win.size()) - 4;
  for (int i = 0; i < 3; ++i) {
    double rhs[4] = {0, 0, 0, 0}, m2 = 0.0, nm1 = 0.0;
    for (std::size_t k = 0; k < win.size(); ++k) {
      double nk = static_cast<double>(win[k].s.n);
      double y = win[k].s.f[i] - g * reg[k][1 + i];
      double a[4] = {1.0, g * reg[k][1], g * reg[k][2], g * reg[k][3]};
      for (int j = 0; j < 4; ++j) rhs[j] += nk * a[j] * y;
      m2 += win[k].s.m2f[i];
      nm1 += nk - 1.0;
    }
    double th[4];
    for (int j = 0; j < 4; ++j) {
      th[j] = 0.0;
      for (int k = 0; k < 4; ++k) th[j] += Ninv[j][k] * rhs[k];
    }
    r.cal.accel_bias_mps2[i] = th[0];
    for (int j = 0; j < 3; ++j) r.cal.accel_sm[i][j] = th[1 + j];
    double sig2 = nm1 > 0 ? m2 / nm1 : 0.0;  // per-sample noise variance
    r.accel_bias_sd[i] = std::sqrt(sig2 * Ninv[0][0]);
    for (int j = 0; j < 3; ++j) r.accel_sm_sd[i][j] = std::sqrt(sig2 * Ninv[1 + j][1 + j]);
    double wr2 = 0.0, r2 = 0.0;
    for (std::size_t k = 0; k < win.size(); ++k) {
      double nk = static_cast<double>(win[k].s.n);
      double pred = th[0] + g * reg[k][1 + i];
      for (int j = 0; j < 3; ++j) pred += th[1 + j] * g * reg[k][1 + j];
      double res = win[k].s.f[i] - pred;
      r2 += res * res;
      wr2 += nk * res * res;
    }
    r.accel_rms_resid[i] = std::sqrt(r2 / static_cast<double>(win.size()));
    double s2 = r.dof > 0 ? wr2 / r.dof : 0.0;
    r.accel_bias_sd_resid[i] = std::sqrt(s2 * Ninv[0][0]);
    for (int j = 0; j < 3; ++j) r.accel_sm_sd_resid[i][j] = std::sqrt(s2 * Ninv[1 + j][1 + j]);
  }
  // gyro bias: windows with axis i vertical; the gyro then reads
  // +-We sin(lat) + b_g,i whatever the azimuth
  const char *ax[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    double sy = 0.0, n = 0.0, m2 = 0.0, nm1 = 0.0;
    int nup = 0, ndown = 0;
    for (const static_window &w : win) {
      if (w.nominal[(i + 1) % 3] || w.nominal[(i + 2) % 3] || !w.nominal[i]) continue;
      double nk = static_cast<double>(w.s.n);
      sy += nk * (w.s.w[i] - w.nominal[i] * we * std::sin(lat_rad));
      n += nk;
      m2 += w.s.m2w[i];
      nm1 += nk - 1.0;
      (w.nominal[i] > 0 ? nup : ndown)++;
    }
    if (n == 0) {
      err = std::string("gyro bias of the ") + ax[i] + " axis is unobservable: no static window "
            "with the " + ax[i] + " axis vertical (up or down); a horizontal gyro reads the "
            "Earth rate of an unknown azimuth";
      return false;
    }
    r.cal.gyro_bias_rps[i] = sy / n;
    r.gyro_bias_sd[i] = std::sqrt((nm1 > 0 ? m2 / nm1 : 0.0) / n);
    double rr = 0.0;
    int cnt = 0;
    for (const static_window &w : win) {
      if (w.nominal[(i + 1) % 3] || w.nominal[(i + 2) % 3] || !w.nominal[i]) continue;
      double res = w.s.w[i] - w.nominal[i] * we * std::sin(lat_rad) - r.cal.gyro_bias_rps[i];
      rr += res * res;
      ++cnt;
    }
    r.gyro_rms_resid[i] = std::sqrt(rr / cnt);
    if (!nup || !ndown)
      r.notes.push_back(std::string("gyro ") + ax[i] + ": only " + (nup ? "up" : "down") +
                        " windows; the bias relies on the latitude's We sin(lat)");
  }
  return true;
}

}  // namespace bn
