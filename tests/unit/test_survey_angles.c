/* test_survey_angles: tool frame, drilling angles from the DCM, Williamson's
 * sensor formulas, the thesis's eq. 1.1-1.3 and survey QC.
 * Oracles: Euler-angle DCMs of conventions.md (bn_euler_to_dcm) with the
 * drilling angles they imply in closed form, sensor readings synthesised from
 * a known attitude and the Earth model, the normal-gravity formula written
 * out here from conventions.md. */
#include <stdio.h>

#include "borenav/bn_math.h"
#include "borenav/bn_survey.h"
#include "check.h"

#define D2R (3.14159265358979323846 / 180.0)

/* Tolerances on angles (rad).  Double: rounding of a dozen operations,
 * amplified at most 1/sin(I) for I >= 0.1 deg (x 600): 1e-12.  Float:
 * FLT_EPSILON 1.2e-7 times the same amplification: at I = 0.1 deg the
 * azimuth and toolface resolve ~7e-5 rad; elsewhere 1e-5. */
#if BN_REAL_IS_FLOAT
#define TOL_ANG 2e-5
#define TOL_NEARVERT 3e-4
#else
#define TOL_ANG 1e-12
#define TOL_NEARVERT 1e-11
#endif

/* difference of two angles wrapped to [-pi, pi) */
static double dang(double a, double b)
{
  double d = fmod(a - b, 2.0 * 3.14159265358979323846);
  if (d >= 3.14159265358979323846) d -= 2.0 * 3.14159265358979323846;
  if (d < -3.14159265358979323846) d += 2.0 * 3.14159265358979323846;
  return d;
}

static unsigned long rng_state = 12345u;
static double urand(void) /* [0, 1) LCG (Numerical Recipes constants) */
{
  rng_state = (rng_state * 1664525ul + 1013904223ul) & 0xfffffffful;
  return (double)rng_state / 4294967296.0;
}

static void m3_mul_d(const bn_real A[3][3], const bn_real B[3][3], bn_real out[3][3])
{
  bn_m3_mul(A, B, out);
}

/* C_b2l of the round-trip and Euler oracle, using (const) casts once */
#define CC(C) ((const bn_real(*)[3])(C))

static void test_round_trip(const bn_survey_tool *tool, const char *name)
{
  static const double incs[] = { 0.0, 0.1, 45.0, 89.9, 90.0, 135.0 };
  static const double azis[] = { 0.0, 37.0, 123.0, 250.0, 359.5 };
  int i, j, k;
  char lab[128];
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 5; ++j)
      for (k = 0; k < 24; ++k) {
        double inc = incs[i] * D2R, azi = azis[j] * D2R, gtf = 15.0 * k * D2R;
        bn_real C[3][3];
        bn_survey_angles a;
        bn_status st;
        double tol = (incs[i] < 1.0) ? TOL_NEARVERT : TOL_ANG;
        bn_survey_dcm_from_angles(tool, (bn_real)inc, (bn_real)azi, (bn_real)gtf, C);
        st = bn_survey_angles_from_dcm(tool, CC(C), &a);
        snprintf(lab, sizeof lab, "%s I=%g A=%g GTF=%g: inc", name, incs[i], azis[j], 15.0 * k);
        bn_check_verbose = 0;
        check_near(lab, a.inc_rad, inc, tol, 0.0);
        if (incs[i] == 0.0) {
          /* straight down: azimuth and GTF undefined, MTF = A + GTF */
          snprintf(lab, sizeof lab, "%s I=0 A=%g GTF=%g: flagged", name, azis[j], 15.0 * k);
          if (!(st == BN_FLAGGED && (a.flags & BN_SURVEY_AZI_UNDEF) &&
                (a.flags & BN_SURVEY_GTF_UNDEF) && (a.flags & BN_SURVEY_TF_IS_MTF)))
            check_true(lab, 0);
          snprintf(lab, sizeof lab, "%s I=0 A=%g GTF=%g: MTF = A + GTF", name, azis[j], 15.0 * k);
          check_near(lab, dang(a.mtf_rad, azi + gtf), 0.0, tol, 0.0);
          check_near(lab, dang(a.tf_rad, azi + gtf), 0.0, tol, 0.0);
        } else {
          snprintf(lab, sizeof lab, "%s I=%g A=%g GTF=%g: status", name, incs[i], azis[j], 15.0 * k);
          /* flagged only for an undefined MTF (tool axis along magnetic north) */
          if ((a.flags & (BN_SURVEY_AZI_UNDEF | BN_SURVEY_GTF_UNDEF)) ||
              (st != BN_OK && !(st == BN_FLAGGED && (a.flags & BN_SURVEY_MTF_UNDEF))))
            check_true(lab, 0);
          snprintf(lab, sizeof lab, "%s I=%g A=%g GTF=%g: azi", name, incs[i], azis[j], 15.0 * k);
          check_near(lab, dang(a.azi_rad, azi), 0.0, tol, 0.0);
          snprintf(lab, sizeof lab, "%s I=%g A=%g GTF=%g: gtf", name, incs[i], azis[j], 15.0 * k);
          check_near(lab, dang(a.gtf_rad, gtf), 0.0, tol, 0.0);
          if ((double)a.inc_rad >= 5.0 * D2R)
            check_near(lab, dang(a.tf_rad, gtf), 0.0, tol, 0.0);
          else
            check_near(lab, dang(a.tf_rad, a.mtf_rad), 0.0, 0.0, 0.0);
        }
        bn_check_verbose = 1;
      }
  printf("round trip, tool '%s': %d checks so far, %d failed\n", name, bn_check_count,
         bn_check_fail_count);
}

/* Independent oracle: for the default mounting (a_b = -z, r_b = +y) the
 * Euler attitude (pitch th, roll 0, azimuth psi), th in (0, 180), points the
 * tool axis at I = th, A = psi with body y on the high side (GTF = 0), and
 * turning the body by g about its z axis (right-handed, z uphole) gives
 * GTF = -g. */
static void test_euler_oracle(const bn_survey_tool *tool)
{
  int n;
  for (n = 0; n < 200; ++n) {
    double th = (1.0 + 178.0 * urand()) * D2R, psi = 360.0 * urand() * D2R;
    double g = 360.0 * urand() * D2R;
    bn_real E[3][3], R[3][3], C[3][3];
    bn_survey_angles a;
    bn_euler_to_dcm((bn_real)th, BN_R(0.0), (bn_real)psi, E);
    bn_m3_identity(R);
    R[0][0] = (bn_real)cos(g); R[0][1] = (bn_real)-sin(g);
    R[1][0] = (bn_real)sin(g); R[1][1] = (bn_real)cos(g);
    m3_mul_d(CC(E), CC(R), C);
    bn_survey_angles_from_dcm(tool, CC(C), &a);
    bn_check_verbose = (n < 3);
    check_near("euler oracle: inc = pitch", a.inc_rad, th, TOL_ANG, 0.0);
    check_near("euler oracle: azi = psi", dang(a.azi_rad, psi), 0.0, TOL_ANG, 0.0);
    check_near("euler oracle: gtf = -g", dang(a.gtf_rad, -g), 0.0, TOL_ANG, 0.0);
    bn_check_verbose = 1;
  }
}

/* A toolface offset boresight of d about z_t adds d to GTF; tilts round-trip. */
static void test_boresight(void)
{
  bn_survey_tool_cfg cfg = bn_survey_tool_cfg_default();
  bn_survey_tool nom, off;
  bn_real C[3][3];
  bn_survey_angles a;
  double d = 2.0 * D2R;
  bn_survey_tool_init(&nom, &cfg);
  cfg.boresight_rad[2] = (bn_real)d;
  bn_survey_tool_init(&off, &cfg);
  bn_survey_dcm_from_angles(&nom, (bn_real)(30.0 * D2R), (bn_real)(200.0 * D2R),
                            (bn_real)(100.0 * D2R), C);
  bn_survey_angles_from_dcm(&off, CC(C), &a);
  check_near("boresight z_t 2 deg: inc unchanged", a.inc_rad, 30.0 * D2R, TOL_ANG, 0.0);
  check_near("boresight z_t 2 deg: GTF + 2 deg", dang(a.gtf_rad, 102.0 * D2R), 0.0, TOL_ANG, 0.0);
  /* a small tilt about x_t: a vertical IMU reads inclination = |tilt| */
  cfg = bn_survey_tool_cfg_default();
  cfg.boresight_rad[0] = (bn_real)(0.3 * D2R);
  bn_survey_tool_init(&off, &cfg);
  bn_m3_identity(C);
  bn_survey_angles_from_dcm(&off, CC(C), &a);
  check_near("boresight x_t 0.3 deg on a level IMU: inc 0.3 deg", a.inc_rad, 0.3 * D2R, TOL_ANG, 0.0);
  /* and a tilted, offset tool still round-trips */
  cfg.boresight_rad[1] = (bn_real)(-0.2 * D2R);
  cfg.boresight_rad[2] = (bn_real)(5.0 * D2R);
  bn_survey_tool_init(&off, &cfg);
  test_round_trip(&off, "boresighted");
}

/* MTF in general: GTF plus the angle from the magnetic-north projection to
 * the high side, atan2(sin(A - D), cos I cos(A - D)) (closed form from the
 * geometry of t, h and rho = t x h) */
static void test_mtf_closed_form(void)
{
  const double decl = 13.0 * D2R;
  bn_survey_tool_cfg cfg = bn_survey_tool_cfg_default();
  bn_survey_tool tool;
  int n;
  cfg.declination_rad = (bn_real)decl;
  bn_survey_tool_init(&tool, &cfg);
  for (n = 0; n < 200; ++n) {
    double inc = (0.5 + 120.0 * urand()) * D2R, azi = 360.0 * urand() * D2R;
    double gtf = 360.0 * urand() * D2R;
    bn_real C[3][3];
    bn_survey_angles a;
    bn_survey_dcm_from_angles(&tool, (bn_real)inc, (bn_real)azi, (bn_real)gtf, C);
    bn_survey_angles_from_dcm(&tool, CC(C), &a);
    bn_check_verbose = (n < 2);
    check_near("MTF = GTF + atan2(sin(A-D), cos I cos(A-D))",
               dang(a.mtf_rad, gtf + atan2(sin(azi - decl), cos(inc) * cos(azi - decl))), 0.0,
               TOL_NEARVERT, 0.0);
    bn_check_verbose = 1;
  }
}

static void test_tool_init_errors(void)
{
  bn_survey_tool_cfg cfg = bn_survey_tool_cfg_default();
  bn_survey_tool t;
  check_true("tool init default: BN_OK", bn_survey_tool_init(&t, &cfg) == BN_OK);
  /* for the default mounting x_t = -x_b */
  check_near("default tool: x_t = -x_b", t.C_t2b[0][0], -1.0, 0.0, 0.0);
  check_true("tool init NULL: BN_E_ARG", bn_survey_tool_init(&t, NULL) == BN_E_ARG);
  cfg.r_b[0] = BN_R(0.0); cfg.r_b[1] = BN_R(0.0); cfg.r_b[2] = BN_R(2.0);
  check_true("tool init r_b parallel a_b: BN_E_ARG", bn_survey_tool_init(&t, &cfg) == BN_E_ARG);
  cfg = bn_survey_tool_cfg_default();
  cfg.a_b[0] = BN_R(0.0); cfg.a_b[1] = BN_R(0.0); cfg.a_b[2] = BN_R(0.0);
  check_true("tool init zero a_b: BN_E_ARG", bn_survey_tool_init(&t, &cfg) == BN_E_ARG);
  cfg = bn_survey_tool_cfg_default();
  cfg.a_b[1] = (bn_real)NAN;
  check_true("tool init NaN: BN_E_NANINF", bn_survey_tool_init(&t, &cfg) == BN_E_NANINF);
}

/* Williamson (SPE 67616) from synthetic readings vs the DCM definitions */
static void test_williamson(const bn_survey_tool *tool, const char *name)
{
  const double g = 9.80665, we = 7.292115e-5, lat = 60.0 * D2R;
  const double B = 50000.0, dip = 72.0 * D2R, decl = -4.0 * D2R;
  int n;
  char lab[128];
  bn_survey_tool_cfg dcfg = tool->cfg;
  bn_survey_tool tdecl;
  dcfg.declination_rad = (bn_real)decl;
  bn_survey_tool_init(&tdecl, &dcfg);
  for (n = 0; n < 300; ++n) {
    bn_real q[4], C[3][3], f_l[3], w_l[3], m_l[3], mh_l[3], f_b[3], w_b[3], m_b[3], mh_b[3];
    bn_survey_angles ad, adm, aw, am, ah;
    double tol;
    int k;
    for (k = 0; k < 4; ++k) q[k] = (bn_real)(urand() - 0.5);
    bn_q_normalize(q);
    bn_q_to_dcm(q, C);
    bn_survey_angles_from_dcm(tool, CC(C), &ad);
    bn_survey_angles_from_dcm(&tdecl, CC(C), &adm);
    if ((double)ad.inc_rad < 2.0 * D2R || (double)ad.inc_rad > 178.0 * D2R) continue;
    bn_v3_set(f_l, BN_R(0.0), BN_R(0.0), (bn_real)g); /* at rest f = -G points up */
    bn_v3_set(w_l, BN_R(0.0), (bn_real)(we * cos(lat)), (bn_real)(we * sin(lat)));
    bn_v3_set(m_l, (bn_real)(B * cos(dip) * sin(decl)), (bn_real)(B * cos(dip) * cos(decl)),
              (bn_real)(-B * sin(dip)));
    bn_v3_set(mh_l, (bn_real)(B * sin(decl)), (bn_real)(B * cos(decl)), BN_R(0.0));
    bn_m3_tmulv(CC(C), f_l, f_b);
    bn_m3_tmulv(CC(C), w_l, w_b);
    bn_m3_tmulv(CC(C), m_l, m_b);
    bn_m3_tmulv(CC(C), mh_l, mh_b);
    bn_survey_angles_from_sensors(tool, f_b, w_b, &aw);
    bn_survey_angles_from_sensors(tool, f_b, m_b, &am);
    bn_survey_angles_from_sensors(tool, f_b, mh_b, &ah);
    /* float: the azimuth's horizontal reference is cos(dip) = 0.31 of the
     * field, and sin(I) >= 0.035: x 100 on ~1e-7, hence 5e-5 */
#if BN_REAL_IS_FLOAT
    tol = 5e-5;
#else
    tol = 1e-11;
#endif
    bn_check_verbose = (n < 2);
    snprintf(lab, sizeof lab, "williamson %s: inc (accel)", name);
    check_near(lab, aw.inc_rad, ad.inc_rad, tol, 0.0);
    snprintf(lab, sizeof lab, "williamson %s: gtf (accel)", name);
    check_near(lab, dang(aw.gtf_rad, ad.gtf_rad), 0.0, tol, 0.0);
    snprintf(lab, sizeof lab, "williamson %s: true azimuth (gyro)", name);
    check_near(lab, dang(aw.azi_rad, ad.azi_rad), 0.0, tol, 0.0);
    snprintf(lab, sizeof lab, "williamson %s: magnetic azimuth = A - decl", name);
    check_near(lab, dang(am.azi_rad, (double)ad.azi_rad - decl), 0.0, tol, 0.0);
    /* MTF from a horizontal field is the DCM's MTF with that declination */
    snprintf(lab, sizeof lab, "williamson %s: MTF (horizontal field)", name);
    check_near(lab, dang(ah.mtf_rad, adm.mtf_rad), 0.0, tol, 0.0);
    bn_check_verbose = 1;
  }
  /* near vertical: MTF from the dipping field equals the DCM's (decl applied) */
  {
    bn_survey_tool_cfg cfg = tool->cfg;
    bn_survey_tool t2;
    bn_real C[3][3], f_l[3], m_l[3], f_b[3], m_b[3];
    bn_survey_angles ad, am;
    cfg.declination_rad = (bn_real)decl;
    bn_survey_tool_init(&t2, &cfg);
    bn_survey_dcm_from_angles(&t2, BN_R(0.0), (bn_real)(40.0 * D2R), (bn_real)(70.0 * D2R), C);
    bn_survey_angles_from_dcm(&t2, CC(C), &ad);
    bn_v3_set(f_l, BN_R(0.0), BN_R(0.0), (bn_real)g);
    bn_v3_set(m_l, (bn_real)(B * cos(dip) * sin(decl)), (bn_real)(B * cos(dip) * cos(decl)),
              (bn_real)(-B * sin(dip)));
    bn_m3_tmulv(CC(C), f_l, f_b);
    bn_m3_tmulv(CC(C), m_l, m_b);
    bn_survey_angles_from_sensors(&t2, f_b, m_b, &am);
    snprintf(lab, sizeof lab, "williamson %s vertical: MTF = DCM MTF = A + GTF - decl", name);
    check_near(lab, dang(am.mtf_rad, ad.mtf_rad), 0.0, TOL_ANG * 10, 0.0);
    check_near(lab, dang(am.mtf_rad, 110.0 * D2R - decl), 0.0, TOL_ANG * 10, 0.0);
    snprintf(lab, sizeof lab, "williamson %s vertical: azimuth/GTF flagged, tf is MTF", name);
    check_true(lab, (am.flags & BN_SURVEY_AZI_UNDEF) && (am.flags & BN_SURVEY_GTF_UNDEF) &&
                        (am.flags & BN_SURVEY_TF_IS_MTF) && am.tf_rad == am.mtf_rad);
    /* no magnetometer/gyro: azimuth flagged, inclination still there */
    bn_survey_angles_from_sensors(&t2, f_b, NULL, &am);
    check_true("williamson without V: azimuth and MTF flagged",
               (am.flags & BN_SURVEY_AZI_UNDEF) && (am.flags & BN_SURVEY_MTF_UNDEF));
    {
      bn_real z[3] = { BN_R(0.0), BN_R(0.0), BN_R(0.0) };
      check_true("williamson |f| = 0: BN_E_SINGULAR",
                 bn_survey_angles_from_sensors(&t2, z, m_b, &am) == BN_E_SINGULAR);
    }
  }
}

/* thesis eq. 1.1-1.3 vs the Euler angles the readings were made from */
static void test_thesis(void)
{
  const double g = 9.80665, B = 48000.0, dip = 58.0 * D2R, decl = 2.0 * D2R;
  int n;
  for (n = 0; n < 300; ++n) {
    double th = (-85.0 + 170.0 * urand()) * D2R, ph = (-180.0 + 360.0 * urand()) * D2R;
    double psi = 360.0 * urand() * D2R;
    bn_real C[3][3], f_l[3], m_l[3], f_b[3], m_b[3], p, r, a;
    bn_status st;
    bn_euler_to_dcm((bn_real)th, (bn_real)ph, (bn_real)psi, C);
    bn_v3_set(f_l, BN_R(0.0), BN_R(0.0), (bn_real)g);
    bn_v3_set(m_l, (bn_real)(B * cos(dip) * sin(decl)), (bn_real)(B * cos(dip) * cos(decl)),
              (bn_real)(-B * sin(dip)));
    bn_m3_tmulv(CC(C), f_l, f_b);
    bn_m3_tmulv(CC(C), m_l, m_b);
    st = bn_survey_thesis_angles(f_b, m_b, &p, &r, &a);
    bn_check_verbose = (n < 2);
    /* float: |pitch| up to 85 deg, the roll is resolved as 1/cos(pitch) ~ 11 x eps */
    check_near("thesis eq 1.1 pitch", p, th, TOL_ANG * 5, 0.0);
    check_near("thesis eq 1.2 roll", dang(r, ph), 0.0, TOL_ANG * 50, 0.0);
    check_near("thesis eq 1.3 magnetic azimuth = psi - decl", dang(a, psi - decl), 0.0,
               TOL_ANG * 50, 0.0);
    if (st != BN_OK) check_true("thesis status BN_OK away from pitch 90", 0);
    bn_check_verbose = 1;
  }
}

static void test_qc(void)
{
  const bn_earth *E = bn_earth_wgs84();
  const double lat = 60.0 * D2R, h = -1500.0, we = 7.292115e-5;
  /* normal gravity written out from conventions.md */
  double s2 = sin(lat) * sin(lat);
  double g = 9.7803267715 * (1.0 + 0.0052790414 * s2 + 0.0000232718 * s2 * s2) +
             (-0.000003087691089 + 0.000000004397731 * s2) * h + 0.000000000000721 * h * h;
  bn_real q4[4] = { BN_R(0.3), BN_R(-0.5), BN_R(0.7), BN_R(0.2) };
  bn_real C[3][3], f_l[3], w_l[3], f_b[3], w_b[3];
  bn_survey_qc q;
  bn_status st;
  bn_q_normalize(q4);
  bn_q_to_dcm(q4, C);
  bn_v3_set(f_l, BN_R(0.0), BN_R(0.0), (bn_real)g);
  bn_v3_set(w_l, BN_R(0.0), (bn_real)(we * cos(lat)), (bn_real)(we * sin(lat)));
  bn_m3_tmulv(CC(C), f_l, f_b);
  bn_m3_tmulv(CC(C), w_l, w_b);
  st = bn_survey_qc_check(NULL, E, (bn_real)lat, (bn_real)h, f_b, w_b, &q);
  check_true("qc exact readings: BN_OK", st == BN_OK && q.fail == 0u);
  /* float: g resolved to 1e-6 m/s^2, We to 1e-11 rad/s */
  check_near("qc g_model = normal gravity", q.g_model_mps2, g, BN_REAL_IS_FLOAT ? 2e-6 : 1e-12, 0.0);
  check_near("qc dg = 0", q.dg_mps2, 0.0, BN_REAL_IS_FLOAT ? 3e-6 : 1e-12, 0.0);
  check_near("qc dw = 0", q.dw_rps, 0.0, BN_REAL_IS_FLOAT ? 2e-11 : 1e-18, 0.0);
  check_near("qc lat from f.w = site lat", q.lat_meas_rad, lat, BN_REAL_IS_FLOAT ? 1e-5 : 1e-12, 0.0);
  /* 3 mg G error and a 2 deg/h gyro error along the Earth rate */
  {
    bn_real f2[3], w2[3];
    double k = 1.0 + 2.0 * D2R / 3600.0 / we;
    int i;
    for (i = 0; i < 3; ++i) {
      f2[i] = (bn_real)((double)f_b[i] * (1.0 + 0.003 * 9.80665 / g));
      w2[i] = (bn_real)((double)w_b[i] * k);
    }
    st = bn_survey_qc_check(NULL, E, (bn_real)lat, (bn_real)h, f2, w2, &q);
    check_true("qc 3 mg, 2 deg/h: BN_REJECTED with G and W bits",
               st == BN_REJECTED && (q.fail & BN_SURVEY_QC_G) && (q.fail & BN_SURVEY_QC_W) &&
                   !(q.fail & BN_SURVEY_QC_LAT));
    check_near("qc dg = 3 mg", q.dg_mps2, 0.003 * 9.80665, 1e-5, 0.0);
    check_near("qc dw = 2 deg/h", q.dw_rps, 2.0 * D2R / 3600.0, BN_REAL_IS_FLOAT ? 1e-10 : 1e-15, 0.0);
    /* a gyro error across the Earth rate, in the meridian toward up, tilts
     * the implied latitude by atan(0.2) */
    {
      bn_real u_l[3], u_b[3];
      bn_v3_set(u_l, BN_R(0.0), (bn_real)-sin(lat), (bn_real)cos(lat));
      bn_m3_tmulv(CC(C), u_l, u_b);
      for (i = 0; i < 3; ++i) w2[i] = (bn_real)((double)w_b[i] + 0.2 * we * (double)u_b[i]);
    }
    /* the flag bits are the test here, not the status */
    /* NOLINTNEXTLINE(clang-analyzer-deadcode.DeadStores) */
    st = bn_survey_qc_check(NULL, E, (bn_real)lat, (bn_real)h, f_b, w2, &q);
    check_true("qc gyro error across w_ie: latitude bit", (q.fail & BN_SURVEY_QC_LAT) != 0u);
    /* tilt of w by atan(0.2) toward up: latitude + 11.31 deg */
    check_near("qc implied latitude shift atan(0.2)", q.dlat_rad, atan(0.2), 1e-5, 0.0);
  }
  check_true("qc NULL f: BN_E_ARG", bn_survey_qc_check(NULL, E, BN_R(0.0), BN_R(0.0), NULL, NULL, &q) == BN_E_ARG);
  {
    bn_real bad[3] = { BN_R(0.0), (bn_real)INFINITY, BN_R(0.0) };
    check_true("qc inf f: BN_E_NANINF", bn_survey_qc_check(NULL, E, BN_R(0.0), BN_R(0.0), bad, NULL, &q) == BN_E_NANINF);
  }
}

int main(void)
{
  bn_survey_tool_cfg cfg = bn_survey_tool_cfg_default();
  bn_survey_tool tool, ytool;
  bn_survey_tool_init(&tool, &cfg);
  /* another mounting: tool axis along body y (forward), reference body z */
  bn_v3_set(cfg.a_b, BN_R(0.0), BN_R(1.0), BN_R(0.0));
  bn_v3_set(cfg.r_b, BN_R(0.0), BN_R(0.0), BN_R(1.0));
  bn_survey_tool_init(&ytool, &cfg);
  test_tool_init_errors();
  test_round_trip(&tool, "default");
  test_round_trip(&ytool, "y-axis");
  test_euler_oracle(&tool);
  test_mtf_closed_form();
  test_boresight();
  test_williamson(&tool, "default");
  test_williamson(&ytool, "y-axis");
  test_thesis();
  test_qc();
  return check_failures();
}
