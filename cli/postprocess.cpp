// postprocess.cpp: see postprocess.h.
#include "postprocess.h"

#include <cerrno>
#include <cmath>
#include <cstring>

#include "borenav/bn_math.h"

namespace bn {

// ---- row_spool ---------------------------------------------------------------

row_spool::~row_spool()
{
  if (f_) std::fclose(f_);
}

bool row_spool::open(std::string &err)
{
  f_ = std::tmpfile();
  if (!f_) {
    err = std::string("cannot create a temporary file: ") + std::strerror(errno);
    return false;
  }
  return true;
}

bool row_spool::put(const nav_row &r)
{
  ++n_;
  return std::fwrite(&r, sizeof r, 1, f_) == 1;
}

bool row_spool::rewind()
{
  return std::fflush(f_) == 0 && std::fseek(f_, 0, SEEK_SET) == 0;
}

bool row_spool::get(nav_row &r) { return std::fread(&r, sizeof r, 1, f_) == 1; }

// ---- rts_smoother -------------------------------------------------------------

rts_smoother::~rts_smoother()
{
  if (f_) std::fclose(f_);
}

bool rts_smoother::open(int n_states, std::string &err)
{
  n_ = n_states;
  f_ = std::tmpfile();
  if (!f_) {
    err = std::string("cannot create a temporary file for the smoother: ") + std::strerror(errno);
    return false;
  }
  pf_.assign(static_cast<std::size_t>(n_ * n_), 0.0);
  dx_.assign(static_cast<std::size_t>(n_), 0.0);
  return true;
}

void rts_smoother::attach(bn_ekf *f)
{
  f->hook = &rts_smoother::hook;
  f->hook_ctx = this;
}

bool rts_smoother::write_record(const double *Pf, const double *dx, const double *Phi,
                                const double *Pp)
{
  std::size_t nn = static_cast<std::size_t>(n_ * n_), n = static_cast<std::size_t>(n_);
  bool ok = std::fwrite(Pf, sizeof(double), nn, f_) == nn &&
            std::fwrite(dx, sizeof(double), n, f_) == n &&
            std::fwrite(Phi, sizeof(double), nn, f_) == nn &&
            std::fwrite(Pp, sizeof(double), nn, f_) == nn;
  if (!ok && io_err_.empty())
    io_err_ = std::string("smoother: write error on its temporary file: ") + std::strerror(errno);
  ++n_epochs_;
  return ok;
}

void rts_smoother::hook(void *ctx, const bn_ekf_s *f, int phase)
{
  rts_smoother *s = static_cast<rts_smoother *>(ctx);
  int n = s->n_;
  if (phase == BN_EKF_HOOK_BEFORE_PREDICT) {
    for (int i = 0; i < n; ++i) {
      s->dx_[static_cast<std::size_t>(i)] = static_cast<double>(f->x_fed[i]);
      for (int j = 0; j < n; ++j)
        s->pf_[static_cast<std::size_t>(i * n + j)] = static_cast<double>(f->P[i][j]);
    }
    s->have_pending_ = true;
  } else if (s->have_pending_) {
    std::vector<double> Phi(static_cast<std::size_t>(n * n)), Pp(static_cast<std::size_t>(n * n));
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        Phi[static_cast<std::size_t>(i * n + j)] = static_cast<double>(f->Phi[i][j]);
        Pp[static_cast<std::size_t>(i * n + j)] = static_cast<double>(f->P[i][j]);
      }
    s->write_record(s->pf_.data(), s->dx_.data(), Phi.data(), Pp.data());
    s->have_pending_ = false;
  }
}

bool rts_smoother::finish(const bn_ekf *f, std::string &err)
{
  int n = n_;
  std::vector<double> zero(static_cast<std::size_t>(n * n), 0.0);
  for (int i = 0; i < n; ++i) {
    dx_[static_cast<std::size_t>(i)] = static_cast<double>(f->x_fed[i]);
    for (int j = 0; j < n; ++j)
      pf_[static_cast<std::size_t>(i * n + j)] = static_cast<double>(f->P[i][j]);
  }
  write_record(pf_.data(), dx_.data(), zero.data(), zero.data());
  if (!io_err_.empty()) {
    err = io_err_;
    return false;
  }
  return true;
}

// Cholesky factor L (lower) of a symmetric positive definite n x n matrix,
// in place; false if not positive definite.
static bool cholesky(std::vector<double> &A, int n)
{
  for (int j = 0; j < n; ++j) {
    double d = A[static_cast<std::size_t>(j * n + j)];
    for (int k = 0; k < j; ++k) d -= A[static_cast<std::size_t>(j * n + k)] * A[static_cast<std::size_t>(j * n + k)];
    if (!(d > 0.0)) return false;
    d = std::sqrt(d);
    A[static_cast<std::size_t>(j * n + j)] = d;
    for (int i = j + 1; i < n; ++i) {
      double s = A[static_cast<std::size_t>(i * n + j)];
      for (int k = 0; k < j; ++k) s -= A[static_cast<std::size_t>(i * n + k)] * A[static_cast<std::size_t>(j * n + k)];
      A[static_cast<std::size_t>(i * n + j)] = s / d;
    }
  }
  return true;
}

// Solve (L L^T) X = B for X (n x m, row-major, in place in B).
static void chol_solve(const std::vector<double> &L, int n, std::vector<double> &B, int m)
{
  for (int c = 0; c < m; ++c) {
    for (int i = 0; i < n; ++i) {  // L y = b
      double s = B[static_cast<std::size_t>(i * m + c)];
      for (int k = 0; k < i; ++k) s -= L[static_cast<std::size_t>(i * n + k)] * B[static_cast<std::size_t>(k * m + c)];
      B[static_cast<std::size_t>(i * m + c)] = s / L[static_cast<std::size_t>(i * n + i)];
    }
    for (int i = n - 1; i >= 0; --i) {  // L^T x = y
      double s = B[static_cast<std::size_t>(i * m + c)];
      for (int k = i + 1; k < n; ++k) s -= L[static_cast<std::size_t>(k * n + i)] * B[static_cast<std::size_t>(k * m + c)];
      B[static_cast<std::size_t>(i * m + c)] = s / L[static_cast<std::size_t>(i * n + i)];
    }
  }
}

bool rts_smoother::run(std::string &err)
{
  const int n = n_;
  const std::size_t nn = static_cast<std::size_t>(n * n), N = n_epochs_;
  const long rec = static_cast<long>((3 * nn + static_cast<std::size_t>(n)) * sizeof(double));
  if (!io_err_.empty()) {
    err = io_err_;
    return false;
  }
  if (N == 0) {
    err = "smoother: no filter epochs";
    return false;
  }
  es_.assign(N * static_cast<std::size_t>(n), 0.0);
  esb_.assign(N * static_cast<std::size_t>(n), 0.0);
  ss_.assign(N * static_cast<std::size_t>(n), 0.0);
  std::vector<double> Pf(nn), dx(static_cast<std::size_t>(n)), Phi(nn), Pp(nn);
  std::vector<double> Ps(nn), Ps_next(nn), dx_next(static_cast<std::size_t>(n)), A(nn), X(nn), T(nn), D(nn);
  auto read = [&](std::size_t k) -> bool {
    if (std::fseek(f_, static_cast<long>(k) * rec, SEEK_SET) != 0) return false;
    return std::fread(Pf.data(), sizeof(double), nn, f_) == nn &&
           std::fread(dx.data(), sizeof(double), static_cast<std::size_t>(n), f_) ==
               static_cast<std::size_t>(n) &&
           std::fread(Phi.data(), sizeof(double), nn, f_) == nn &&
           std::fread(Pp.data(), sizeof(double), nn, f_) == nn;
  };
  if (std::fflush(f_) != 0 || !read(N - 1)) {
    err = "smoother: cannot read back its temporary file";
    return false;
  }
  // epoch N-1 (the last): smoothed = filtered
  Ps = Pf;
  dx_next = dx;
  for (int i = 0; i < n; ++i) {
    ss_[(N - 1) * static_cast<std::size_t>(n) + static_cast<std::size_t>(i)] = std::sqrt(std::fmax(Pf[static_cast<std::size_t>(i * n + i)], 0.0));
    esb_[(N - 1) * static_cast<std::size_t>(n) + static_cast<std::size_t>(i)] = dx[static_cast<std::size_t>(i)];
  }
  for (std::size_t kk = N - 1; kk-- > 0;) {
    if (!read(kk)) {
      err = "smoother: cannot read back its temporary file";
      return false;
    }
    // X = Pp^-1 (Phi Pf): then A = X^T  (A = Pf Phi^T Pp^-1, Pf and Pp symmetric)
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        double s = 0.0;
        for (int k = 0; k < n; ++k) s += Phi[static_cast<std::size_t>(i * n + k)] * Pf[static_cast<std::size_t>(k * n + j)];
        X[static_cast<std::size_t>(i * n + j)] = s;
      }
    std::vector<double> L = Pp;
    if (!cholesky(L, n)) {
      err = "smoother: the predicted covariance of epoch " + std::to_string(kk + 1) +
            " is not positive definite";
      return false;
    }
    chol_solve(L, n, X, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) A[static_cast<std::size_t>(i * n + j)] = X[static_cast<std::size_t>(j * n + i)];
    // e_s(k) = A (e_s(k+1) + dx(k+1))
    const double *en = &es_[(kk + 1) * static_cast<std::size_t>(n)];
    double *ek = &es_[kk * static_cast<std::size_t>(n)];
    for (int i = 0; i < n; ++i) {
      double s = 0.0;
      for (int j = 0; j < n; ++j) s += A[static_cast<std::size_t>(i * n + j)] * (en[j] + dx_next[static_cast<std::size_t>(j)]);
      ek[i] = s;
    }
    // P_s(k) = Pf + A (P_s(k+1) - Pp) A^T
    for (std::size_t i = 0; i < nn; ++i) D[i] = Ps[i] - Pp[i];
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        double s = 0.0;
        for (int k = 0; k < n; ++k) s += A[static_cast<std::size_t>(i * n + k)] * D[static_cast<std::size_t>(k * n + j)];
        T[static_cast<std::size_t>(i * n + j)] = s;
      }
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        double s = 0.0;
        for (int k = 0; k < n; ++k) s += T[static_cast<std::size_t>(i * n + k)] * A[static_cast<std::size_t>(j * n + k)];
        Ps_next[static_cast<std::size_t>(i * n + j)] = Pf[static_cast<std::size_t>(i * n + j)] + s;
      }
    Ps = Ps_next;
    // P_s <= P_f and P_s >= 0 in exact arithmetic; from a float filter's P
    // and Phi the recursion can land a variance a rounding below zero (18 of
    // 16209 sigmas on the vibration test): hold each at 1e-6 of its filtered
    // value (a sigma floor of 0.1 % of the filter's)
    for (int i = 0; i < n; ++i) {
      double &d = Ps[static_cast<std::size_t>(i * n + i)];
      double fl = 1e-6 * Pf[static_cast<std::size_t>(i * n + i)];
      if (!(d > fl)) d = fl;
    }
    for (int i = 0; i < n; ++i) {
      ss_[kk * static_cast<std::size_t>(n) + static_cast<std::size_t>(i)] = std::sqrt(std::fmax(Ps[static_cast<std::size_t>(i * n + i)], 0.0));
      esb_[kk * static_cast<std::size_t>(n) + static_cast<std::size_t>(i)] = ek[i] + dx[static_cast<std::size_t>(i)];
    }
    dx_next = dx;
  }
  return true;
}

void apply_error(const double *e, int n, nav_row &r)
{
  (void)n;
  const bn_earth *E = bn_earth_wgs84();
  bn_real M, N;
  bn_earth_radii(E, static_cast<bn_real>(r.lat_rad), &M, &N);
  r.lat_rad -= e[BN_EKF_POS + 1] / (static_cast<double>(M) + r.h_m);
  r.lon_rad -= e[BN_EKF_POS + 0] / ((static_cast<double>(N) + r.h_m) * std::cos(r.lat_rad));
  r.h_m -= e[BN_EKF_POS + 2];
  for (int i = 0; i < 3; ++i) r.v[i] -= e[BN_EKF_VEL + i];
  // q = exp(phi) q, in double
  double ph[3] = {e[BN_EKF_ATT], e[BN_EKF_ATT + 1], e[BN_EKF_ATT + 2]};
  double a = std::sqrt(ph[0] * ph[0] + ph[1] * ph[1] + ph[2] * ph[2]);
  double c = std::cos(0.5 * a), s = (a > 1e-12) ? std::sin(0.5 * a) / a : 0.5;
  double dq[4] = {c, s * ph[0], s * ph[1], s * ph[2]}, q[4];
  const double *p = dq, *qq = r.q;
  q[0] = p[0] * qq[0] - p[1] * qq[1] - p[2] * qq[2] - p[3] * qq[3];
  q[1] = p[0] * qq[1] + p[1] * qq[0] + p[2] * qq[3] - p[3] * qq[2];
  q[2] = p[0] * qq[2] - p[1] * qq[3] + p[2] * qq[0] + p[3] * qq[1];
  q[3] = p[0] * qq[3] + p[1] * qq[2] - p[2] * qq[1] + p[3] * qq[0];
  double nq = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (int i = 0; i < 4; ++i) r.q[i] = q[i] / nq;
}

// ---- backward correction --------------------------------------------------------

void station_tracker::epoch(double t, bool zupt, const double innov[3])
{
  if (zupt) {
    if (!in_station_ && had_station_) {
      station_interval s;
      s.t0 = t_last_zupt_;
      s.t1 = t;
      for (int i = 0; i < 3; ++i) s.dv[i] = innov[i];
      iv_.push_back(s);
    }
    in_station_ = true;
    had_station_ = true;
    t_last_zupt_ = t;
  } else {
    in_station_ = false;
  }
}

void backward_correct(const std::vector<station_interval> &iv, std::size_t &cur, nav_row &r)
{
  while (cur < iv.size() && r.t_s >= iv[cur].t1) ++cur;
  if (cur >= iv.size() || r.t_s <= iv[cur].t0) return;
  const station_interval &s = iv[cur];
  double T = s.t1 - s.t0, tau = r.t_s - s.t0;
  const bn_earth *E = bn_earth_wgs84();
  bn_real M, N;
  bn_earth_radii(E, static_cast<bn_real>(r.lat_rad), &M, &N);
  double dp[3];
  for (int i = 0; i < 3; ++i) {
    r.v[i] -= s.dv[i] * tau / T;
    dp[i] = s.dv[i] * tau * tau / (2.0 * T);
  }
  r.lat_rad -= dp[1] / (static_cast<double>(M) + r.h_m);
  r.lon_rad -= dp[0] / ((static_cast<double>(N) + r.h_m) * std::cos(r.lat_rad));
  r.h_m -= dp[2];
}

}  // namespace bn
