// stations.h: survey stations from an aided replay (docs/drilling.md):
// one station per stationary period (or at given depths), with drilling
// angles from the attitude, minimum-curvature TVD/N/E from a tie-on, DLS,
// G-total and Earth-rate QC, 1-sigma and the horizontal error ellipse from
// the filter covariance; written as the survey listing CSV (formats.md) and
// as a WITSML 1.4.1.1 trajectory.
//
// The ellipse and a large heading error.  The filter's covariance is linear
// in the heading error psi: a point at horizontal distance d from where the
// error turns the solution (the start, for an error carried from the
// alignment) moves d psi across, and the covariance says nothing along d.
// The true move is (cos psi - 1) d along d and sin psi d across; for the
// single-position gyrocompass's 5 deg sigma the along part, d psi^2 / 2
// always toward the pivot, is larger than the along-hole sigma the depth
// gives (docs/accuracy.md, "The stations over 30 seeds": -D dpsi^2 / 2
// matches the along-hole error to 3 % on seed 22).  The listing's
// sigma_north/east and ellipse are therefore the second moments of that
// move for psi ~ N(0, P_UU) (stations.cpp, heading_second_order), with d
// and its direction from the filter's own P (the position's covariance with
// the heading), added to the linear P.  On two-position stations and ISCWSA
// #2's (heading sigma 0.2-0.4 deg) it moves a listed sigma or semi-axis by
// 1 mm at most (measured over 30 and 16 seeds).
#ifndef BN_CLI_STATIONS_H
#define BN_CLI_STATIONS_H

#include <cstdio>
#include <deque>
#include <string>
#include <vector>

#include "borenav/bn_nav.h"
#include "borenav/bn_survey.h"

namespace bn {

struct survey_station {
  double t_s, md_m, inc_deg, azi_deg, gtf_deg;
  double tvd_m, north_m, east_m, dls_deg30m;
  double g_meas_mps2, dg_mps2, w_meas_dph, dw_dph;  // QC: G-total, Earth-rate total
  double s_inc_deg, s_azi_deg, s_tvd_m, s_north_m, s_east_m;
  double ell_major_m, ell_minor_m, ell_azi_deg;  // horizontal 1-sigma ellipse
  double ins_tvd_m, ins_north_m, ins_east_m;     // the INS position (start's tangent plane)
  double qc_fail;                                 // bits of bn_survey_qc.fail
  double bit;                                     // 1: the projection to the bit
};

struct tie_on {
  double md_m = 0, inc_deg = 0, azi_deg = 0, tvd_m = 0, north_m = 0, east_m = 0;
  bool given = false;
};

// Collects stations during the replay.
class station_builder {
 public:
  station_builder(const bn_survey_tool &tool, const tie_on &tie, double lat0_rad, double h0_m);
  // one call per filter epoch: stationary or not, the compensated sample
  // means since the last call (f, w over dt_sum); md_m at this time.
  // Returns true when a station was closed at the previous epoch.
  void epoch(double t_s, bool stationary, const bn_nav &nav, double md_m, double ins_enu[3],
             const double f_sum_mps[3], const double w_sum_rad[3], double dt_sum_s);
  // force a station now (given depths)
  void station_now(double t_s, const bn_nav &nav, double md_m, double ins_enu[3],
                   const double f_mean[3], const double w_mean[3]);
  void finish(double bit_offset_m);
  const std::vector<survey_station> &stations() const { return st_; }
  std::size_t min_epochs = 10;  // shortest stationary period that makes a station
  // the end of a stationary period left out of the QC means and of the
  // station's state (s): the detector declares motion late, and the onset
  // of a toolface indexing would leak into the station's mean rate, the
  // onset of the pipe's motion into its position (ZUPTs held it while the
  // tool began to move: a slow start is seen 2-4 s late, docs/accuracy.md
  // "Measured depth"); a station shorter than this keeps its first epoch
  double lag_s = 5.0;
  // a station within this MD of the previous one replaces it (the second
  // position of an indexed station, m)
  double merge_md_m = 0.1;

 private:
  void close(const bn_nav &nav);
  void take_oldest();  // the oldest recent epoch into the sums and the state
  bn_survey_tool tool_;
  tie_on tie_;
  double lat0_;
  bool in_ = false;
  std::size_t n_in_ = 0;
  double t_last_ = 0, md_last_ = 0, ins_last_[3] = {0, 0, 0};
  double fs_[3] = {0, 0, 0}, ws_[3] = {0, 0, 0}, ts_ = 0;
  struct sums {
    double f[3], w[3], dt;
    double t, ins[3];
    bn_nav nav;
  };
  std::deque<sums> recent_;  // the last lag_s of epochs, not yet in fs_/ws_
  bn_nav snap_;  // the nav at the last stationary epoch before them
  std::vector<survey_station> st_;
};

// The listing CSV (formats.md, "Survey listing from a replay").
void write_station_listing(std::FILE *f, const std::vector<survey_station> &st);
// WITSML 1.4.1.1 trajectory XML.
void write_witsml(std::FILE *f, const std::vector<survey_station> &st, const tie_on &tie,
                  const std::string &name);

}  // namespace bn
#endif
