// postprocess.h: what `borenav replay` does after the forward run
// (docs/filter.md, "Smoothing and backward correction"):
//  - row_spool: the forward run's output rows kept in a temporary binary file
//    for a second pass (so memory stays flat for any log length);
//  - rts_smoother: a fixed-interval Rauch-Tung-Striebel smoother over the
//    filter's prediction epochs, in the closed-loop error-state form;
//  - backward_correction: the thesis's backward velocity-error correction
//    between consecutive ZUPT stations.
#ifndef BN_CLI_POSTPROCESS_H
#define BN_CLI_POSTPROCESS_H

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "borenav/bn_ekf.h"
#include "borenav/bn_nav.h"

namespace bn {

// One output row of the forward run, in full precision.
struct nav_row {
  double t_s;
  double lat_rad, lon_rad, h_m;
  double v[3];          // ENU (m/s)
  double q[4];          // q_b2l, scalar first
  double sigma[9];      // 1-sigma pos ENU (m), vel ENU (m/s), att E N U (rad)
  double stationary;    // 0 / 1
  double ratio[3];      // zupt, zaru, height test ratios of the epoch
  double zupt_innov[3]; // this epoch's ZUPT innovations (m/s; 0 when none)
  double flags;         // bn_nav_solution flags (BN_NAV_*), as a number
  std::int64_t epoch;   // last filter epoch at or before t_s (0: the start)
};

// A temporary binary file of nav_rows: written once, read back in order.
class row_spool {
 public:
  ~row_spool();
  bool open(std::string &err);
  bool put(const nav_row &r);
  bool rewind();
  bool get(nav_row &r);  // false at the end
  std::size_t count() const { return n_; }

 private:
  std::FILE *f_ = nullptr;
  std::size_t n_ = 0;
};

// Fixed-interval RTS smoother on the closed-loop error state.
//
// With e(k) = filtered nominal minus truth at epoch k, the filter's estimate
// of e(k) is 0 after feedback, and its estimate of the predicted nominal's
// error at k+1 is 0 too; the update at k+1 moved the nominal by -dx(k+1).
// The RTS recursion then reads
//   A_k   = P_f(k) Phi(k+1)^T P_p(k+1)^-1
//   e_s(k) = A_k (e_s(k+1) + dx(k+1)),           e_s(N) = 0
//   P_s(k) = P_f(k) + A_k (P_s(k+1) - P_p(k+1)) A_k^T,  P_s(N) = P_f(N)
// and the smoothed state is the filtered one corrected by e_s(k) as the
// filter's feedback would (position -= dr, v -= dv, q = exp(phi) q).
// Forward, each epoch costs one record on disk (P_f, P_p, Phi, dx: about
// 2 n^2 + n^2 doubles, 5.5 kB for 15 states); the backward pass keeps only
// e_s and the diagonal of P_s per epoch in memory (2 n doubles, 240 B).
class rts_smoother {
 public:
  ~rts_smoother();
  bool open(int n_states, std::string &err);
  // install the prediction hook on the filter
  void attach(bn_ekf *f);
  // the hook (bn_ekf.hook)
  static void hook(void *ctx, const bn_ekf_s *f, int phase);
  // after the last epoch: the final P_f(N) and dx(N)
  bool finish(const bn_ekf *f, std::string &err);
  // backward pass; afterwards err_s(k), sigma_s(k) are valid
  bool run(std::string &err);
  std::size_t epochs() const { return n_epochs_; }
  const double *err_s(std::size_t k) const { return &es_[k * n_]; }
  // smoothed error of the predicted nominal just before epoch k's update:
  // e_s(k) + dx(k), for interpolating between epochs
  const double *err_s_before(std::size_t k) const { return &esb_[k * n_]; }
  const double *sigma_s(std::size_t k) const { return &ss_[k * n_]; }
  bool failed() const { return !io_err_.empty(); }
  const std::string &io_error() const { return io_err_; }

 private:
  bool write_record(const double *Pf, const double *dx, const double *Phi, const double *Pp);
  int n_ = 15;
  std::FILE *f_ = nullptr;
  std::size_t n_epochs_ = 0;  // records written
  std::vector<double> pf_, dx_;  // pending epoch (before the next prediction)
  bool have_pending_ = false;
  std::vector<double> es_, esb_, ss_;
  std::string io_err_;
};

// Apply a smoothed error (estimate minus truth, the filter's state order)
// to a row, as the filter's feedback would.
void apply_error(const double *e, int n, nav_row &r);

// The thesis's backward velocity-error correction (thesis sec. 3.3.2,
// thesis-notes.md): between the end t0 of one ZUPT station and the start t1
// of the next, the velocity error dV found at t1 (the first ZUPT's
// innovation: the velocity the filter had when the tool stopped) is taken to
// have grown linearly from 0, i.e. its average over the interval is dV/2;
// the velocities there are corrected by dV (t - t0)/(t1 - t0) and the
// positions recomputed with the corrected velocities, i.e. corrected by
// dV (t - t0)^2 / (2 (t1 - t0)).  From t1 on the filter's own ZUPT
// correction stands; rows before the first station are left as they are.
struct station_interval {
  double t0, t1;   // end of a station, start of the next (s)
  double dv[3];    // velocity error at t1 (ENU, m/s)
};

// Builds the intervals from the filter epochs of the forward run.
class station_tracker {
 public:
  // one call per filter epoch: its time, whether ZUPTs were applied, and
  // their innovations (the velocity error before the update, m/s)
  void epoch(double t_s, bool zupt, const double innov[3]);
  const std::vector<station_interval> &intervals() const { return iv_; }

 private:
  bool in_station_ = false, had_station_ = false;
  double t_last_zupt_ = 0.0;
  std::vector<station_interval> iv_;
};

// Correct one row (rows in time order; cursor starts at 0).
void backward_correct(const std::vector<station_interval> &iv, std::size_t &cursor,
                      nav_row &r);

}  // namespace bn
#endif
