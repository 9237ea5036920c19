// test_survey_iscwsa: minimum curvature over the ISCWSA standard test wells
// #1, #2, #3 (data/iscwsa/, sources in the file headers) against the TVD
// published in the ISCWSA example workbooks, in double (the host listing)
// and in bn_real (the core's compensated per-station path), and the float
// precision measurement quoted in bn_survey.h and docs/survey.md.
//
// Tolerances on |TVD - published| (the issue's, justified by the data):
//   #1 0.006 m: published TVD has 2 decimals (+-0.005 m); measured 0.0049 m.
//   #2 0.011 m: published in feet, TVD to 0.01 ft, and the build/turn
//      stations' angles rounded to 2 decimals (e.g. 31.46 deg, 7.61 deg);
//      measured 0.0102 m at MD 2834.64 m.
//   #3 0.04 m: the build inclinations are published rounded to 2 decimals
//      (23.33 for a 2.5 deg/30 m build) while the TVD came from the unrounded
//      design; measured 0.0359 m.
#include <cmath>
#include <cstdio>
#include <string>

#include "borenav/bn_survey.h"
#include "check.h"
#include "table_io.h"

#ifndef BN_DATA_DIR
#error "BN_DATA_DIR must name the project's data/ directory (tests/golden/survey.cmake)"
#endif

namespace {

const double D2R = 3.14159265358979323846 / 180.0;

struct well_result {
  double max_pub_d = 0, max_pub_r = 0;   // |TVD - published|: double, bn_real compensated
  double max_drift_comp = 0;             // |TVD_real(compensated) - TVD_double|
  double max_drift_plain = 0;            // |TVD_real(plain running sum) - TVD_double|
  double max_pub_plain = 0;              // |TVD_real(plain) - published|
  double max_ne_drift_comp = 0;          // north/east, compensated
  double max_drift_qangles = 0;          // double arithmetic on angles rounded to bn_real
};

bool run_well(int w, double tol, well_result &r)
{
  std::string path = std::string(BN_DATA_DIR) + "/iscwsa/iscwsa_" + std::to_string(w) + ".csv";
  bn::table t;
  std::string err;
  if (!bn::read_table(path, t, err)) {
    std::printf("FAIL %s\n", err.c_str());
    check_true("read the well", 0);
    return false;
  }
  int cm = t.col("md_m"), ci = t.col("inc_deg"), ca = t.col("azi_deg"), ct = t.col("tvd_m");
  if (cm < 0 || ci < 0 || ca < 0 || ct < 0) {
    check_true("well has md_m, inc_deg, azi_deg, tvd_m", 0);
    return false;
  }
  const auto &R = t.rows;
  bn_survey_station_d sd = {R[0][cm], R[0][ci] * D2R, R[0][ca] * D2R, 0.0, 0.0, 0.0};
  bn_survey_station sr;
  bn_survey_station_init(&sr, (bn_real)R[0][cm], (bn_real)(R[0][ci] * D2R),
                         (bn_real)(R[0][ca] * D2R), BN_R(0.0), BN_R(0.0), BN_R(0.0));
  bn_real plain_tvd = BN_R(0.0);
  // double arithmetic, station angles rounded to bn_real: what the input
  // quantization alone does
  bn_survey_station_d sq = {R[0][cm], (double)(bn_real)(R[0][ci] * D2R),
                            (double)(bn_real)(R[0][ca] * D2R), 0.0, 0.0, 0.0};
  int fails = 0;
  for (std::size_t k = 1; k < R.size(); ++k) {
    bn_survey_station_d nd = {R[k][cm], R[k][ci] * D2R, R[k][ca] * D2R, 0, 0, 0};
    bn_survey_station nr = sr;
    nr.md_m = (bn_real)R[k][cm];
    nr.inc_rad = (bn_real)(R[k][ci] * D2R);
    nr.azi_rad = (bn_real)(R[k][ca] * D2R);
    bn_survey_station_d nq = {R[k][cm], (double)nr.inc_rad, (double)nr.azi_rad, 0, 0, 0};
    bn_survey_course cr;
    if (bn_survey_next_d(&sd, &nd, nullptr) != BN_OK || bn_survey_next(&sr, &nr, &cr) != BN_OK ||
        bn_survey_next_d(&sq, &nq, nullptr) != BN_OK) {
      ++fails;
      break;
    }
    plain_tvd += cr.dtvd_m;  // what a bn_real running sum without compensation gives
    double pub = R[k][ct];
    r.max_pub_d = std::fmax(r.max_pub_d, std::fabs(nd.tvd_m - pub));
    r.max_pub_r = std::fmax(r.max_pub_r, std::fabs((double)nr.tvd_m - pub));
    r.max_pub_plain = std::fmax(r.max_pub_plain, std::fabs((double)plain_tvd - pub));
    r.max_drift_comp = std::fmax(r.max_drift_comp, std::fabs((double)nr.tvd_m - nd.tvd_m));
    r.max_drift_plain = std::fmax(r.max_drift_plain, std::fabs((double)plain_tvd - nd.tvd_m));
    r.max_ne_drift_comp = std::fmax(r.max_ne_drift_comp,
                                    std::fmax(std::fabs((double)nr.north_m - nd.north_m),
                                              std::fabs((double)nr.east_m - nd.east_m)));
    r.max_drift_qangles = std::fmax(r.max_drift_qangles, std::fabs(nq.tvd_m - nd.tvd_m));
    sd = nd;
    sr = nr;
    sq = nq;
  }
  std::string lab = "ISCWSA #" + std::to_string(w);
  check_true((lab + ": every course BN_OK").c_str(), fails == 0);
  check_near((lab + ": max |TVD - published|, double").c_str(), r.max_pub_d, 0.0, tol, 0.0);
  check_near((lab + ": max |TVD - published|, bn_real compensated").c_str(), r.max_pub_r, 0.0, tol, 0.0);
  // The compensated bn_real path stays within float32 resolution of a
  // 3.5 km TVD (ulp 2.4e-4 m) plus the increments' own rounding: 0.3 mm.
  check_near((lab + ": max |TVD_bn_real - TVD_double|, compensated").c_str(), r.max_drift_comp, 0.0,
             BN_REAL_IS_FLOAT ? 3e-4 : 1e-9, 0.0);
  check_near((lab + ": max |N,E bn_real - double|, compensated").c_str(), r.max_ne_drift_comp, 0.0,
             BN_REAL_IS_FLOAT ? 6e-4 : 1e-9, 0.0);
  std::printf("measure %s (%s): max|TVD-published| double %.4f m; bn_real plain sum %.4f m; "
              "bn_real compensated %.4f m; drift from double: plain %.5f m, compensated %.5f m, "
              "double math on bn_real-rounded angles %.5f m\n",
              lab.c_str(), BN_REAL_IS_FLOAT ? "float build" : "double build", r.max_pub_d,
              r.max_pub_plain, r.max_pub_r, r.max_drift_plain, r.max_drift_comp, r.max_drift_qangles);
  return true;
}

}  // namespace

int main()
{
  well_result r1, r2, r3;
  run_well(1, 0.006, r1);
  run_well(2, 0.011, r2);
  run_well(3, 0.04, r3);
#if BN_REAL_IS_FLOAT
  // the finding of bn_survey.h: compensation helps the running sum, i.e. a
  // plain float sum drifts more than the compensated one on well #1
  check_true("ISCWSA #1: compensated float drifts less than a plain float sum",
             r1.max_drift_comp < r1.max_drift_plain);
#endif
  return check_failures();
}
