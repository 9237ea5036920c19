/* test_survey_mincurv: minimum curvature between two stations and its
 * inverse.  Oracles: a hand-worked course (the standard textbook example,
 * (3500 ft, 15 deg, 20 deg) -> (3600 ft, 25 deg, 45 deg), worked with the
 * classical acos form of the dogleg), closed-form straight and circular
 * courses, and the arc's own geometry for the interpolation. */
#include <stdio.h>

#include "borenav/bn_survey.h"
#include "check.h"

#define PI 3.14159265358979323846
#define D2R (PI / 180.0)
#define FT 0.3048

static void test_hand_worked(void)
{
  bn_survey_course_d c;
  double i1 = 15.0 * D2R, a1 = 20.0 * D2R, i2 = 25.0 * D2R, a2 = 45.0 * D2R;
  /* the classical formula, computed here as an independent oracle */
  double beta = acos(cos(i2 - i1) - sin(i1) * sin(i2) * (1.0 - cos(a2 - a1)));
  bn_status st = bn_survey_mincurv_d(3500.0 * FT, i1, a1, 3600.0 * FT, i2, a2, &c);
  check_true("hand-worked: BN_OK", st == BN_OK);
  /* published to 2 decimals (dogleg, positions in ft) or 5 (RF): half a unit */
  check_near("hand-worked dogleg 12.95 deg", c.dogleg_rad / D2R, 12.95, 0.005, 0.0);
  check_near("hand-worked dogleg = acos form", c.dogleg_rad, beta, 1e-12, 0.0);
  check_near("hand-worked RF 1.00428", c.rf, 1.00428, 0.000005, 0.0);
  check_near("hand-worked dN 27.22 ft", c.dnorth_m / FT, 27.22, 0.005, 0.0);
  check_near("hand-worked dE 19.45 ft", c.deast_m / FT, 19.45, 0.005, 0.0);
  check_near("hand-worked dTVD 94.01 ft", c.dtvd_m / FT, 94.01, 0.005, 0.0);
  check_near("hand-worked DLS deg/100 ft = dogleg (100 ft course)", c.dls_deg100ft,
             c.dogleg_rad / D2R, 1e-12, 0.0);
  check_near("hand-worked DLS deg/30 m", c.dls_deg30m, c.dogleg_rad / D2R * 30.0 / 30.48, 1e-12, 0.0);
  /* the classical per-axis forms of the increments */
  {
    double rf = 2.0 / beta * tan(beta / 2.0), L = 100.0 * FT;
    check_near("hand-worked dN = L/2 RF (sinI1 cosA1 + sinI2 cosA2)", c.dnorth_m,
               L / 2.0 * rf * (sin(i1) * cos(a1) + sin(i2) * cos(a2)), 1e-10, 0.0);
    check_near("hand-worked dTVD = L/2 RF (cosI1 + cosI2)", c.dtvd_m,
               L / 2.0 * rf * (cos(i1) + cos(i2)), 1e-10, 0.0);
  }
  /* the bn_real instantiation of the same source */
  {
    bn_survey_course cr;
    bn_survey_mincurv((bn_real)(3500.0 * FT), (bn_real)i1, (bn_real)a1, (bn_real)(3600.0 * FT),
                      (bn_real)i2, (bn_real)a2, &cr);
    /* float: angles and 1067 m MD rounded to 6e-8 relative; increments of
     * ~30 m come out within a few micrometres */
    check_near("hand-worked bn_real dTVD", cr.dtvd_m, c.dtvd_m, BN_REAL_IS_FLOAT ? 2e-5 : 1e-12, 0.0);
    check_near("hand-worked bn_real dN", cr.dnorth_m, c.dnorth_m, BN_REAL_IS_FLOAT ? 2e-5 : 1e-12, 0.0);
    check_near("hand-worked bn_real dE", cr.deast_m, c.deast_m, BN_REAL_IS_FLOAT ? 2e-5 : 1e-12, 0.0);
    check_near("hand-worked bn_real dogleg", cr.dogleg_rad, c.dogleg_rad, BN_REAL_IS_FLOAT ? 1e-6 : 1e-14, 0.0);
  }
}

static void test_closed_forms(void)
{
  bn_survey_course_d c;
  double R = 1000.0;
  /* a straight tangent: RF = 1, increments L (cos I, sin I cos A, sin I sin A) */
  bn_survey_mincurv_d(2100.0, 60.0 * D2R, 75.0 * D2R, 2400.0, 60.0 * D2R, 75.0 * D2R, &c);
  check_near("tangent RF", c.rf, 1.0, 0.0, 0.0);
  check_near("tangent dogleg", c.dogleg_rad, 0.0, 0.0, 0.0);
  check_near("tangent dTVD = 150", c.dtvd_m, 300.0 * cos(60.0 * D2R), 1e-12, 0.0);
  check_near("tangent dN", c.dnorth_m, 300.0 * sin(60.0 * D2R) * cos(75.0 * D2R), 1e-12, 0.0);
  check_near("tangent dE", c.deast_m, 300.0 * sin(60.0 * D2R) * sin(75.0 * D2R), 1e-12, 0.0);
  check_near("tangent DLS", c.dls_deg30m, 0.0, 0.0, 0.0);
  /* a quarter circle of radius R building from vertical to horizontal, due
   * east: dTVD = dE = R, MD = R pi/2, DLS = 90 deg over R pi/2 */
  bn_survey_mincurv_d(500.0, 0.0, 0.0, 500.0 + R * PI / 2.0, PI / 2.0, PI / 2.0, &c);
  check_near("quarter circle dTVD = R", c.dtvd_m, R, 1e-9, 0.0);
  check_near("quarter circle dE = R", c.deast_m, R, 1e-9, 0.0);
  check_near("quarter circle dN = 0", c.dnorth_m, 0.0, 1e-9, 0.0);
  check_near("quarter circle RF = tan(pi/4)/(pi/4)", c.rf, 4.0 / PI, 1e-14, 0.0);
  check_near("quarter circle DLS deg/30 m", c.dls_deg30m, 90.0 / (R * PI / 2.0) * 30.0, 1e-12, 0.0);
  /* a tiny dogleg: RF -> 1 + beta^2/12 (series branch) */
  bn_survey_mincurv_d(0.0, 10.0 * D2R, 0.0, 30.0, 10.0 * D2R + 1e-7, 0.0, &c);
  check_near("tiny dogleg beta", c.dogleg_rad, 1e-7, 1e-20, 1e-8);
  check_near("tiny dogleg RF", c.rf, 1.0 + 1e-14 / 12.0, 1e-16, 0.0);
  /* inclination above 90 deg (drilling up-dip) and azimuths across north */
  bn_survey_mincurv_d(0.0, 95.0 * D2R, 355.0 * D2R, 30.0, 95.0 * D2R, 5.0 * D2R, &c);
  check_near("up-dip across north: dTVD = 30 RF cos 95", c.dtvd_m, 30.0 * c.rf * cos(95.0 * D2R), 1e-12, 0.0);
  check_near("up-dip across north: dE = 0 (symmetric)", c.deast_m, 0.0, 1e-12, 0.0);
}

static void test_errors(void)
{
  bn_survey_course_d c;
  bn_survey_station_d s1 = { 100.0, 0.3, 1.0, 100.0, 0.0, 0.0 }, s2 = { 130.0, 0.4, 1.2, 0, 0, 0 }, p;
  check_true("md2 < md1: BN_E_ARG", bn_survey_mincurv_d(10.0, 0.1, 0.0, 9.0, 0.1, 0.0, &c) == BN_E_ARG);
  check_true("inc > pi: BN_E_ARG", bn_survey_mincurv_d(0.0, 3.2, 0.0, 9.0, 0.1, 0.0, &c) == BN_E_ARG);
  check_true("inc < 0: BN_E_ARG", bn_survey_mincurv_d(0.0, -0.1, 0.0, 9.0, 0.1, 0.0, &c) == BN_E_ARG);
  check_true("NaN: BN_E_NANINF", bn_survey_mincurv_d(0.0, NAN, 0.0, 9.0, 0.1, 0.0, &c) == BN_E_NANINF);
  check_true("NULL out: BN_E_ARG", bn_survey_mincurv_d(0.0, 0.1, 0.0, 9.0, 0.1, 0.0, NULL) == BN_E_ARG);
  check_true("opposite directions: BN_E_SINGULAR",
             bn_survey_mincurv_d(0.0, 0.0, 0.0, 9.0, PI, 0.0, &c) == BN_E_SINGULAR);
  check_true("zero course, direction change: BN_E_SINGULAR",
             bn_survey_mincurv_d(5.0, 0.1, 0.0, 5.0, 0.2, 0.0, &c) == BN_E_SINGULAR);
  check_true("zero course, same direction: BN_OK",
             bn_survey_mincurv_d(5.0, 0.1, 0.0, 5.0, 0.1, 0.0, &c) == BN_OK && c.dtvd_m == 0.0);
  check_true("interp outside the course: BN_E_ARG", bn_survey_interp_d(&s1, &s2, 131.0, &p) == BN_E_ARG);
  check_true("interp before the course: BN_E_ARG", bn_survey_interp_d(&s1, &s2, 99.0, &p) == BN_E_ARG);
  s2.md_m = 130.0;
  check_true("next: BN_OK", bn_survey_next_d(&s1, &s2, &c) == BN_OK);
  s2.md_m = 90.0;
  s2.tvd_m = 42.0;
  check_true("next md2 < md1: BN_E_ARG, s2 untouched",
             bn_survey_next_d(&s1, &s2, &c) == BN_E_ARG && s2.tvd_m == 42.0);
}

static unsigned long rng_state = 777u;
static double urand(void)
{
  rng_state = (rng_state * 1664525ul + 1013904223ul) & 0xfffffffful;
  return (double)rng_state / 4294967296.0;
}

static void dir(double inc, double azi, double t[3])
{
  t[0] = sin(inc) * sin(azi);
  t[1] = sin(inc) * cos(azi);
  t[2] = cos(inc);
}

/* the inverse: interpolation on the arc */
static void test_interp(void)
{
  int n;
  for (n = 0; n < 500; ++n) {
    bn_survey_station_d s1, s2, p, q;
    bn_survey_course_d c, c1, c2;
    double u = (n == 0) ? 0.0 : (n == 1) ? 1.0 : urand();
    double t1[3], t2[3], tp[3], ang1, ang2;
    s1.md_m = 1000.0 * urand();
    s1.inc_rad = 0.2 + (PI - 0.4) * urand(); /* s2 stays inside [0, pi] */
    s1.azi_rad = 2.0 * PI * urand();
    s1.tvd_m = 800.0 * urand();
    s1.north_m = 300.0 * (urand() - 0.5);
    s1.east_m = 300.0 * (urand() - 0.5);
    s2.md_m = s1.md_m + 1.0 + 100.0 * urand();
    /* doglegs up to ~ 20 deg */
    s2.inc_rad = s1.inc_rad + 0.35 * (urand() - 0.5);
    s2.azi_rad = s1.azi_rad + 0.7 * (urand() - 0.5);
    if (n == 2) { s2.inc_rad = s1.inc_rad; s2.azi_rad = s1.azi_rad; } /* straight */
    if (n == 3) { s1.inc_rad = 0.0; }                                   /* from vertical */
    if (n == 4) { s2.inc_rad = 0.0; }                                   /* to vertical */
    if (bn_survey_next_d(&s1, &s2, &c) != BN_OK ||
        bn_survey_interp_d(&s1, &s2, s1.md_m + u * c.dmd_m, &p) != BN_OK) {
      check_true("interp: random course BN_OK", 0);
      continue;
    }
    bn_check_verbose = (n < 4);
    /* the point is on the arc: angle to t1 is u beta, to t2 (1-u) beta */
    dir(s1.inc_rad, s1.azi_rad, t1);
    dir(s2.inc_rad, s2.azi_rad, t2);
    dir(p.inc_rad, p.azi_rad, tp);
    ang1 = 2.0 * asin(0.5 * sqrt((tp[0] - t1[0]) * (tp[0] - t1[0]) + (tp[1] - t1[1]) * (tp[1] - t1[1]) +
                                 (tp[2] - t1[2]) * (tp[2] - t1[2])));
    ang2 = 2.0 * asin(0.5 * sqrt((tp[0] - t2[0]) * (tp[0] - t2[0]) + (tp[1] - t2[1]) * (tp[1] - t2[1]) +
                                 (tp[2] - t2[2]) * (tp[2] - t2[2])));
    check_near("interp: angle to t1 = u beta", ang1, u * c.dogleg_rad, 1e-9, 0.0);
    check_near("interp: angle to t2 = (1-u) beta", ang2, (1.0 - u) * c.dogleg_rad, 1e-9, 0.0);
    /* splitting the course at p changes nothing: positions and DLS agree */
    q = s2;
    bn_survey_mincurv_d(s1.md_m, s1.inc_rad, s1.azi_rad, p.md_m, p.inc_rad, p.azi_rad, &c1);
    bn_survey_next_d(&p, &q, &c2);
    /* 1e-9 m: rounding of a few hundred metres, through atan2 of the angles */
    check_near("interp: split course TVD", q.tvd_m, s2.tvd_m, 1e-9, 0.0);
    check_near("interp: split course north", q.north_m, s2.north_m, 1e-9, 0.0);
    check_near("interp: split course east", q.east_m, s2.east_m, 1e-9, 0.0);
    check_near("interp: doglegs add", c1.dogleg_rad + c2.dogleg_rad, c.dogleg_rad, 1e-9, 0.0);
    if (c1.dmd_m > 1e-3 && c2.dmd_m > 1e-3) {
      check_near("interp: DLS constant (first part)", c1.dls_deg30m, c.dls_deg30m, 1e-6, 0.0);
      check_near("interp: DLS constant (second part)", c2.dls_deg30m, c.dls_deg30m, 1e-6, 0.0);
    }
    /* bn_real version (compensated position) */
    {
      bn_survey_station r1, r2, rp;
      bn_survey_station_init(&r1, (bn_real)s1.md_m, (bn_real)s1.inc_rad, (bn_real)s1.azi_rad,
                             (bn_real)s1.tvd_m, (bn_real)s1.north_m, (bn_real)s1.east_m);
      bn_survey_station_init(&r2, (bn_real)s2.md_m, (bn_real)s2.inc_rad, (bn_real)s2.azi_rad,
                             BN_R(0.0), BN_R(0.0), BN_R(0.0));
      if (p.md_m > (double)r2.md_m) p.md_m = (double)r2.md_m; /* float rounding of md */
      bn_survey_interp(&r1, &r2, (bn_real)p.md_m, &rp);
      /* float: positions up to ~1 km resolve 6e-5 m; angles 1e-6 rad */
      check_near("interp bn_real: TVD", rp.tvd_m, p.tvd_m, BN_REAL_IS_FLOAT ? 3e-4 : 1e-9, 0.0);
      check_near("interp bn_real: inc", rp.inc_rad, p.inc_rad, BN_REAL_IS_FLOAT ? 2e-5 : 1e-9, 0.0);
    }
    bn_check_verbose = 1;
  }
  /* interpolating at the end stations reproduces them */
  {
    bn_survey_station_d s1 = { 1500.0, 20.0 * D2R, 75.0 * D2R, 1493.94, 100.0, 373.2 }, s2, p;
    s2 = s1;
    s2.md_m = 1800.0;
    s2.inc_rad = 40.0 * D2R;
    bn_survey_next_d(&s1, &s2, NULL);
    bn_survey_interp_d(&s1, &s2, 1800.0, &p);
    check_near("interp at md2: TVD of next", p.tvd_m, s2.tvd_m, 1e-9, 0.0);
    check_near("interp at md2: inc", p.inc_rad, s2.inc_rad, 1e-12, 0.0);
    check_near("interp at md2: azi", p.azi_rad, s2.azi_rad, 1e-12, 0.0);
    bn_survey_interp_d(&s1, &s2, 1500.0, &p);
    check_near("interp at md1: TVD", p.tvd_m, s1.tvd_m, 0.0, 0.0);
    check_near("interp at md1: inc", p.inc_rad, s1.inc_rad, 1e-15, 0.0);
  }
}

int main(void)
{
  test_hand_worked();
  test_closed_forms();
  test_errors();
  test_interp();
  return check_failures();
}
