// mc_nees: filter consistency over Monte Carlo runs.  For each epoch, the
// normalised estimation error squared of position (3 dof: E, N, U),
// velocity (3) and azimuth (1), using the filter's 1-sigma columns (the
// diagonal of its covariance: cross-covariances within a block are not in
// the CSV, so this is the diagonal NEES), averaged over the runs, then
// over the epochs, and the share of epochs whose run-average lies in the
// two-sided 95 % chi-square band for N runs.
//   mc_nees T0_START_S TRAJ1 TRUTH1 [TRAJ2 TRUTH2 ...]
// With the environment BN_NEES_BOUNDS="pos_max vel_max az_in_band_min", the
// exit code is 1 when the average position NEES exceeds pos_max, the
// velocity NEES vel_max, or the share of epochs with the azimuth NEES in its
// band falls below az_in_band_min (%).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "table_io.h"

// chi-square quantile by the Wilson-Hilferty approximation (accurate to
// better than 1 % for dof >= 10)
static double chi2q(double dof, double z)
{
  double a = 2.0 / (9.0 * dof);
  double t = 1.0 - a + z * std::sqrt(a);
  return dof * t * t * t;
}

int main(int argc, char **argv)
{
  if (argc < 4 || (argc - 2) % 2) {
    std::fprintf(stderr, "usage: mc_nees T0_START_S TRAJ TRUTH [TRAJ TRUTH ...]\n");
    return 2;
  }
  const double t0 = std::atof(argv[1]);
  const int runs = (argc - 2) / 2;
  std::vector<double> sp, sv, sa;
  std::size_t n = 0;
  for (int r = 0; r < runs; ++r) {
    bn::table a, t;
    std::string err;
    if (!bn::read_table(argv[2 + 2 * r], a, err) || !bn::read_table(argv[3 + 2 * r], t, err)) {
      std::fprintf(stderr, "mc_nees: %s\n", err.c_str());
      return 2;
    }
    const char *pc[3] = {"east_m", "north_m", "up_m"}, *vc[3] = {"ve_mps", "vn_mps", "vu_mps"};
    const char *ps[3] = {"sigma_e_m", "sigma_n_m", "sigma_u_m"},
               *vs[3] = {"sigma_ve_mps", "sigma_vn_mps", "sigma_vu_mps"};
    std::size_t rows = std::min(a.rows.size(), t.rows.size());
    if (r == 0) {
      n = rows;
      sp.assign(n, 0.0);
      sv.assign(n, 0.0);
      sa.assign(n, 0.0);
    }
    rows = std::min(rows, n);
    for (std::size_t k = 0; k < rows; ++k) {
      double np = 0, nv = 0;
      for (int i = 0; i < 3; ++i) {
        double dp = a.rows[k][static_cast<std::size_t>(a.col(pc[i]))] - t.rows[k][static_cast<std::size_t>(t.col(pc[i]))];
        double dv = a.rows[k][static_cast<std::size_t>(a.col(vc[i]))] - t.rows[k][static_cast<std::size_t>(t.col(vc[i]))];
        double s1 = a.rows[k][static_cast<std::size_t>(a.col(ps[i]))], s2 = a.rows[k][static_cast<std::size_t>(a.col(vs[i]))];
        np += dp * dp / (s1 * s1);
        nv += dv * dv / (s2 * s2);
      }
      double daz = std::remainder(a.rows[k][static_cast<std::size_t>(a.col("azimuth_deg"))] -
                                      t.rows[k][static_cast<std::size_t>(t.col("azimuth_deg"))], 360.0);
      double saz = a.rows[k][static_cast<std::size_t>(a.col("sigma_azimuth_deg"))];
      sp[k] += np;
      sv[k] += nv;
      sa[k] += daz * daz / (saz * saz);
    }
    if (rows < n) n = rows;
  }
  const double lo3 = chi2q(3.0 * runs, -1.959964) / runs, hi3 = chi2q(3.0 * runs, 1.959964) / runs;
  const double lo1 = chi2q(1.0 * runs, -1.959964) / runs, hi1 = chi2q(1.0 * runs, 1.959964) / runs;
  double mp = 0, mv = 0, ma = 0;
  std::size_t m = 0, inp = 0, inv = 0, ina = 0;
  bn::table a0;
  std::string err;
  bn::read_table(argv[2], a0, err);
  for (std::size_t k = 0; k < n; ++k) {
    if (a0.rows[k][0] < t0) continue;
    double p = sp[k] / runs, v = sv[k] / runs, az = sa[k] / runs;
    mp += p;
    mv += v;
    ma += az;
    ++m;
    inp += (p >= lo3 && p <= hi3);
    inv += (v >= lo3 && v <= hi3);
    ina += (az >= lo1 && az <= hi1);
  }
  if (!m) return 2;
  std::printf("%d runs, %zu epochs from t = %g s: average NEES position %.2f, velocity %.2f (3 dof, "
              "95 %% band [%.2f, %.2f]), azimuth %.2f (1 dof, band [%.2f, %.2f]); epochs in band: "
              "position %.0f %%, velocity %.0f %%, azimuth %.0f %%\n",
              runs, m, t0, mp / m, mv / m, lo3, hi3, ma / m, lo1, hi1, 100.0 * inp / m,
              100.0 * inv / m, 100.0 * ina / m);
  if (const char *b = std::getenv("BN_NEES_BOUNDS")) {
    double pmax = 0, vmax = 0, amin = 0;
    if (std::sscanf(b, "%lf %lf %lf", &pmax, &vmax, &amin) == 3) {
      bool ok = mp / m <= pmax && mv / m <= vmax && 100.0 * ina / m >= amin;
      std::printf("bounds: position <= %g, velocity <= %g, azimuth in band >= %g %%: %s\n", pmax,
                  vmax, amin, ok ? "ok" : "FAIL");
      return ok ? 0 : 1;
    }
  }
  return 0;
}
