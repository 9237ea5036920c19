/**
 * @file bn_survey.h
 * @brief Drilling geometry: the tool frame, inclination / borehole azimuth /
 *        toolface from the attitude DCM or from sensor triads, minimum
 *        curvature between survey stations and its inverse, and survey QC.
 *
 * Frames and angles follow conventions.md ("Frames", "Drilling angles"):
 * body b is x right, y forward, z up; local level l is ENU; the tool frame t
 * has z_t = a_b (the tool axis, downhole), y_t = r_b (the toolface
 * reference, made perpendicular to a_b), x_t = y_t x z_t.  Inclination
 * I = acos(-t_U) with t = C_b2l a_b; azimuth A = atan2(t_E, t_N) from TRUE
 * north; gravity toolface GTF = atan2(t . (h x r), h . r), h the high side,
 * clockwise looking downhole.  Survey positions are TVD (positive down),
 * north and east in metres from the tie-on reference, as in the survey
 * listing (docs/formats.md).
 *
 * @par Precision of the survey math
 * The survey listing is computed on the host in double whatever bn_real is:
 * the minimum-curvature functions with the suffix `_d` take and return
 * double in every build (as bn_earth.h does for ECEF).  The bn_real functions
 * (no suffix) are the same source, src/survey_mc.inc, compiled a second time
 * for bn_real, for core code that works per station or per sample in float.
 * Measured on the ISCWSA test wells (tests/unit/test_survey_iscwsa.cpp in
 * the float build; docs/survey.md): a float32 minimum curvature whose
 * running TVD is a plain float sum drifts from the double result by up to
 * 0.47 mm (#1), 0.89 mm (#2), 1.45 mm (#3), and misses the published TVD of
 * #1 by 5.1 mm, 4.9 mm of which is the table's own 2-decimal rounding (double
 * misses by 4.9 mm too).  The loss is in the running sum, not the per-course
 * increments (good to micrometres): bn_survey_next() therefore keeps the
 * position of a bn_survey_station as a compensated (Neumaier) sum, which
 * cuts the drift to 0.19, 0.18, 0.15 mm; on #1 that is exactly what double
 * arithmetic on the station angles rounded to float gives (0.19 mm), i.e.
 * the input's quantisation.  Rule: core float station math keeps positions
 * in bn_survey_station (compensated) and feeds it angles as precise as it
 * has them; a listing or golden file uses the `_d` functions.  On a
 * Cortex-M4F (single-precision FPU) the `_d` functions run in software
 * double (speed not measured on target; a station comes every few minutes),
 * and dropped by --gc-sections when unused.
 *
 * All functions are reentrant and use no heap and no stdio.
 */
#ifndef BORENAV_BN_SURVEY_H
#define BORENAV_BN_SURVEY_H

#include "bn_config.h"
#include "bn_earth.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ==== tool frame and drilling angles ===================================== */

/** Configuration of the tool frame (conventions.md, "Frames"). */
typedef struct {
  bn_real a_b[3];           /**< tool axis, downhole, in body axes (normalised by init); default [0,0,-1] */
  bn_real r_b[3];           /**< toolface reference in body axes (made perpendicular to a_b); default [0,1,0] */
  bn_real boresight_rad[3]; /**< small rotation of the tool from its nominal mounting, rotation vector in
                                 nominal tool axes [about x_t, y_t, z_t] (rad); [2] is a toolface offset; default 0 */
  bn_real undef_inc_rad;    /**< azimuth and gravity toolface are undefined for I below this (or above pi minus
                                 it); also the threshold for a magnetic toolface or azimuth reference too
                                 close to the tool axis (rad); default 1e-3 */
  bn_real mtf_inc_rad;      /**< toolface switch: below this inclination tf_rad is the magnetic toolface (rad);
                                 default 5 deg */
  bn_real declination_rad;  /**< magnetic declination, east positive (rad), used by
                                 bn_survey_angles_from_dcm() to give MTF from true north; default 0 */
} bn_survey_tool_cfg;

/** A tool frame ready for use (filled by bn_survey_tool_init()). */
typedef struct {
  bn_survey_tool_cfg cfg;
  bn_real C_t2b[3][3]; /**< columns are x_t, y_t, z_t in body axes, boresight included: v_b = C_t2b v_t */
} bn_survey_tool;

/** Flags of bn_survey_angles. */
#define BN_SURVEY_AZI_UNDEF 0x1u /**< azimuth undefined (near vertical, or reference field along the axis) */
#define BN_SURVEY_GTF_UNDEF 0x2u /**< gravity toolface undefined (near vertical) */
#define BN_SURVEY_MTF_UNDEF 0x4u /**< magnetic toolface undefined (north/field along the tool axis) */
#define BN_SURVEY_TF_IS_MTF 0x8u /**< information: I < mtf_inc_rad, tf_rad is the magnetic toolface */

/** Drilling angles at one instant.  Undefined angles are set to 0 and flagged. */
typedef struct {
  bn_real inc_rad; /**< inclination, 0 = straight down, pi/2 = horizontal, in [0, pi] (rad) */
  bn_real azi_rad; /**< borehole azimuth from true north (DCM, gyro) or magnetic north (magnetometers), [0, 2 pi) (rad) */
  bn_real gtf_rad; /**< gravity toolface, high side to r, clockwise looking downhole, [0, 2 pi) (rad) */
  bn_real mtf_rad; /**< magnetic toolface, north reference to r, clockwise looking downhole, [0, 2 pi) (rad) */
  bn_real tf_rad;  /**< the toolface to steer by: gtf_rad, or mtf_rad when BN_SURVEY_TF_IS_MTF */
  unsigned flags;  /**< BN_SURVEY_* bits */
} bn_survey_angles;

/**
 * @brief Defaults: a_b = -z, r_b = +y (LN-200 in a sub, z uphole), no
 *        boresight, undef_inc 1e-3 rad, toolface switch at 5 deg, declination 0.
 */
bn_survey_tool_cfg bn_survey_tool_cfg_default(void);

/**
 * @brief Build the tool frame from its configuration.
 * @param[out] tool  tool frame
 * @param[in]  cfg   configuration (copied)
 * @return BN_OK; BN_E_ARG for NULL, a zero a_b, an r_b (nearly) parallel to
 *         a_b (|a x r| < 1e-3 |a||r|) or negative thresholds; BN_E_NANINF
 *         for a non-finite member.
 * @par Equation
 * a = a_b/|a_b|, r = unit(r_b - (r_b.a) a) (Gram-Schmidt), x = r x a;
 * C_t2b = [x r a] Exp([beta x]) with beta = boresight_rad: the tool axes are
 * the nominal axes rotated by beta, expressed in nominal tool axes.
 */
bn_status bn_survey_tool_init(bn_survey_tool *tool, const bn_survey_tool_cfg *cfg);

/**
 * @brief Inclination, azimuth and toolfaces from the attitude DCM (no Euler
 *        angles, no singularity at pitch +-90 deg).
 * @param[in]  tool   tool frame
 * @param[in]  C_b2l  body-to-local DCM R_b^l (conventions.md)
 * @param[out] a      angles and flags
 * @return BN_OK; BN_FLAGGED when an angle is undefined (see flags);
 *         BN_E_ARG for NULL; BN_E_NANINF for a non-finite DCM.
 * @par Equations (conventions.md, "Drilling angles")
 * t = C_b2l z_t, r = C_b2l y_t; I = atan2(sqrt(t_E^2 + t_N^2), -t_U);
 * A = atan2(t_E, t_N); h = unit(U - (U.t) t); GTF = atan2(t.(h x r), h.r);
 * MTF = atan2(t.(n x r), n.r), n = unit(m - (m.t) t) the projection across
 * the tool axis of magnetic north m = [sin D, cos D, 0] (D = declination).
 * At I = 0 exactly, MTF = A + GTF - D for the attitude built by
 * bn_survey_dcm_from_angles().
 */
bn_status bn_survey_angles_from_dcm(const bn_survey_tool *tool, const bn_real C_b2l[3][3],
                                    bn_survey_angles *a);

/**
 * @brief The attitude DCM of a tool at inclination, azimuth and gravity
 *        toolface (the inverse of bn_survey_angles_from_dcm()).
 * @param[in]  tool     tool frame
 * @param[in]  inc_rad  inclination in [0, pi] (rad)
 * @param[in]  azi_rad  azimuth from true north (rad)
 * @param[in]  gtf_rad  gravity toolface (rad)
 * @param[out] C_b2l    R_b^l
 * @return BN_OK; BN_E_ARG for NULL or inc outside [0, pi]; BN_E_NANINF.
 * @par Equation
 * t = [sI sA, sI cA, -cI], high side h = [cI sA, cI cA, sI], right rho = t x h,
 * r = cos(GTF) h + sin(GTF) rho, C_t2l = [r x t, r, t], C_b2l = C_t2l C_t2b^T.
 * At I = 0 the high side is taken along azimuth A.
 */
bn_status bn_survey_dcm_from_angles(const bn_survey_tool *tool, bn_real inc_rad, bn_real azi_rad,
                                    bn_real gtf_rad, bn_real C_b2l[3][3]);

/**
 * @brief Inclination, azimuth and toolfaces from a stationary accelerometer
 *        triad and a magnetometer or gyro triad: the industry's formulas
 *        (Williamson, SPE 67616; conventions.md).
 * @param[in]  tool  tool frame (the readings are in body axes and are
 *                   rotated into tool axes, boresight included)
 * @param[in]  f_b   specific force (m/s^2); at rest f = -G
 * @param[in]  v_b   magnetometer readings (any unit: magnetic azimuth and
 *                   MTF from magnetic north) or gyro readings (rad/s: true
 *                   azimuth by gyrocompassing, MTF becomes a true-north
 *                   toolface); NULL: no azimuth (flagged) and no MTF
 * @param[out] a     angles and flags
 * @return BN_OK; BN_FLAGGED if an angle is undefined; BN_E_ARG for NULL
 *         tool, f_b or a; BN_E_NANINF; BN_E_SINGULAR if |f| = 0.
 * @par Equations (G = -f, V = v, both in tool axes)
 * I = atan2(sqrt(Gx^2+Gy^2), Gz), GTF = atan2(-Gx, -Gy),
 * A = atan2((Gx Vy - Gy Vx)|G|, Vz (Gx^2+Gy^2) - Gz (Gx Vx + Gy Vy)),
 * MTF = atan2(Vx, Vy) (the cross-axial part of V points to the reference
 * north; the same as the DCM definition whenever V is horizontal, and for
 * any V at I = 0).
 */
bn_status bn_survey_angles_from_sensors(const bn_survey_tool *tool, const bn_real f_b[3],
                                        const bn_real v_b[3], bn_survey_angles *a);

/**
 * @brief The thesis's chapter-1 magnetic survey, eq. 1.1-1.3: pitch, roll and
 *        magnetic azimuth in the thesis body frame (x right, y forward along
 *        the tool, z up), Euler angles as in conventions.md.
 * @param[in]  f_b   stationary specific force (m/s^2)
 * @param[in]  m_b   magnetometer readings (any unit)
 * @param[out] pitch_rad, roll_rad  pitch and roll (rad)
 * @param[out] azi_rad  azimuth of body y from MAGNETIC north, [0, 2 pi)
 *                      (rad); true azimuth = azi_rad + declination
 * @return BN_OK; BN_FLAGGED within 1e-3 rad of pitch +-90 deg (azimuth and
 *         roll not separable); BN_E_ARG for NULL; BN_E_NANINF;
 *         BN_E_SINGULAR if |f| = 0.
 * @par Equations (thesis eq. 1.1, 1.2, 1.3; the OCR garbles them, these are
 *      the forms that invert R_b^l of conventions.md and match its legible
 *      parts)
 * pitch = atan(fy / sqrt(fx^2 + fz^2))                            (1.1)
 * roll  = atan2(-fx, fz)                                          (1.2)
 * azi   = atan2(-(mx cos(roll) + mz sin(roll)),
 *               my cos(pitch) + sin(pitch)(mx sin(roll) - mz cos(roll)))  (1.3)
 */
bn_status bn_survey_thesis_angles(const bn_real f_b[3], const bn_real m_b[3], bn_real *pitch_rad,
                                  bn_real *roll_rad, bn_real *azi_rad);

/* ==== survey quality checks ============================================== */

/** Acceptance limits of bn_survey_qc_check(). */
typedef struct {
  bn_real g_tol_mps2; /**< |G-total - g_model| limit (m/s^2); default 0.0245 (2.5 mg, a common MWD limit) */
  bn_real w_tol_rps;  /**< |Earth-rate total - We| limit (rad/s); default 1 deg/h (the LN-200 bias bound) */
  bn_real lat_tol_rad;/**< limit on the latitude implied by the angle between f and w (the gyro
                           analogue of the magnetic dip check) (rad); default 5 deg (1 deg/h of gyro
                           bias moves it by about 1/(15 cos lat) rad) */
} bn_survey_qc_cfg;

/** QC bits of bn_survey_qc.fail. */
#define BN_SURVEY_QC_G   0x1u /**< G-total outside its limit */
#define BN_SURVEY_QC_W   0x2u /**< Earth-rate total outside its limit */
#define BN_SURVEY_QC_LAT 0x4u /**< gravity/Earth-rate angle outside its limit */

/** Result of the survey QC at one station. */
typedef struct {
  bn_real g_meas_mps2;  /**< G-total |f| (m/s^2) */
  bn_real g_model_mps2; /**< normal gravity at the site (m/s^2) */
  bn_real dg_mps2;      /**< g_meas - g_model (m/s^2) */
  bn_real w_meas_rps;   /**< Earth-rate total |w| (rad/s); 0 without gyros */
  bn_real w_model_rps;  /**< We of the Earth model (rad/s) */
  bn_real dw_rps;       /**< w_meas - w_model (rad/s) */
  bn_real lat_meas_rad; /**< asin(f.w / (|f||w|)): the site latitude implied by the sensors (rad) */
  bn_real dlat_rad;     /**< lat_meas - lat (rad) */
  unsigned fail;        /**< BN_SURVEY_QC_* bits */
} bn_survey_qc;

/** Defaults of bn_survey_qc_cfg, as documented there. */
bn_survey_qc_cfg bn_survey_qc_cfg_default(void);

/**
 * @brief Survey QC at a station: G-total and Earth-rate magnitude against the
 *        Earth model at the site, and the angle between them.
 * @param[in]  cfg      limits (NULL: defaults)
 * @param[in]  E        Earth model (bn_earth_wgs84())
 * @param[in]  lat_rad  geodetic latitude of the site (rad)
 * @param[in]  h_m      ellipsoidal height of the station (m)
 * @param[in]  f_b      station-averaged specific force (m/s^2)
 * @param[in]  w_b      station-averaged gyro rates (rad/s), or NULL (no gyro checks)
 * @param[out] q        measured values, deviations and failed bits
 * @return BN_OK when all checks pass; BN_REJECTED when one fails (see
 *         q->fail); BN_E_ARG for NULL E, f_b or q; BN_E_NANINF.
 * @par Equations
 * g_model = bn_earth_gravity(lat, h) (conventions.md, "Earth model");
 * at rest f_l = [0, 0, g] and w_l = We [0, cos lat, sin lat], so |f| = g,
 * |w| = We and f.w / (|f||w|) = sin lat in any attitude.
 */
bn_status bn_survey_qc_check(const bn_survey_qc_cfg *cfg, const bn_earth *E, bn_real lat_rad,
                             bn_real h_m, const bn_real f_b[3], const bn_real w_b[3],
                             bn_survey_qc *q);

/* ==== minimum curvature =================================================== */

/** Metres per foot (international foot, exact). */
#define BN_SURVEY_FT_M 0.3048

/** One survey station in double: measured depth, direction, position. */
typedef struct {
  double md_m;    /**< measured depth (m) */
  double inc_rad; /**< inclination in [0, pi] (rad) */
  double azi_rad; /**< azimuth from true north (rad) */
  double tvd_m;   /**< true vertical depth, positive down (m) */
  double north_m; /**< northing from the reference (m) */
  double east_m;  /**< easting from the reference (m) */
} bn_survey_station_d;

/** One course (station 1 to station 2) by minimum curvature, double. */
typedef struct {
  double dmd_m;        /**< course length md2 - md1 (m) */
  double dogleg_rad;   /**< dogleg beta, the angle between the two directions (rad) */
  double rf;           /**< ratio factor tan(beta/2) / (beta/2) (1) */
  double dtvd_m;       /**< TVD increment (m) */
  double dnorth_m;     /**< north increment (m) */
  double deast_m;      /**< east increment (m) */
  double dls_deg30m;   /**< dogleg severity (deg per 30 m) */
  double dls_deg100ft; /**< dogleg severity (deg per 100 ft) */
} bn_survey_course_d;

/**
 * One survey station in bn_real.  tvd_m, north_m and east_m hold the best
 * bn_real value of the position; bn_survey_next() keeps the running sum and
 * its rounding error (Neumaier's compensated summation) in sum_m / comp_m so
 * that a float position does not drift with the number of stations.
 */
typedef struct {
  bn_real md_m;      /**< measured depth (m) */
  bn_real inc_rad;   /**< inclination in [0, pi] (rad) */
  bn_real azi_rad;   /**< azimuth from true north (rad) */
  bn_real tvd_m;     /**< TVD, positive down (m) = sum_m[0] + comp_m[0] */
  bn_real north_m;   /**< northing (m) = sum_m[1] + comp_m[1] */
  bn_real east_m;    /**< easting (m) = sum_m[2] + comp_m[2] */
  bn_real sum_m[3];  /**< internal: running sum of [tvd, north, east] (m) */
  bn_real comp_m[3]; /**< internal: its accumulated rounding error (m) */
} bn_survey_station;

/** One course by minimum curvature in bn_real (members as bn_survey_course_d). */
typedef struct {
  bn_real dmd_m, dogleg_rad, rf, dtvd_m, dnorth_m, deast_m, dls_deg30m, dls_deg100ft;
} bn_survey_course;

/**
 * @brief Minimum curvature over one course (double in every build).
 * @param[in]  md1_m, inc1_rad, azi1_rad  station 1 (m, rad, rad)
 * @param[in]  md2_m, inc2_rad, azi2_rad  station 2, md2 >= md1
 * @param[out] c  the course
 * @return BN_OK; BN_E_ARG for NULL, md2 < md1 or an inclination outside
 *         [0, pi]; BN_E_NANINF; BN_E_SINGULAR when the directions are
 *         opposite (beta within 1e-6 rad of pi: the arc is not unique) or
 *         differ over a zero-length course.
 * @par Equations (minimum curvature; e.g. Sawaryn and Thorogood, SPE 84246)
 * t = [sin I sin A, sin I cos A, cos I] (east, north, down);
 * beta = 2 atan2(|t2 - t1|, |t2 + t1|) (accurate for small doglegs, unlike
 * acos(cos(I2-I1) - sin I1 sin I2 (1 - cos(A2-A1))), which gives the same
 * angle); RF = tan(beta/2)/(beta/2) (1 + x^2/3 + 2x^4/15 for x = beta/2 < 1e-4);
 * [dE, dN, dTVD] = dMD/2 RF (t1 + t2); DLS = beta/dMD scaled to 30 m and
 * 100 ft.
 */
bn_status bn_survey_mincurv_d(double md1_m, double inc1_rad, double azi1_rad, double md2_m,
                              double inc2_rad, double azi2_rad, bn_survey_course_d *c);

/**
 * @brief The next station's position: s2's tvd/north/east from s1's and the
 *        course s1 -> s2 (double).  s2's md and angles are inputs.
 * @param[in]     s1  previous station (complete)
 * @param[in,out] s2  next station: md_m, inc_rad, azi_rad in; position out
 * @param[out]    c   the course, or NULL
 * @return as bn_survey_mincurv_d(); s2 is untouched on error.
 */
bn_status bn_survey_next_d(const bn_survey_station_d *s1, bn_survey_station_d *s2,
                           bn_survey_course_d *c);

/**
 * @brief The inverse: position and direction at a measured depth between
 *        two stations, on the minimum-curvature arc (double).
 * @param[in]  s1    station 1 (complete)
 * @param[in]  s2    station 2 (md and angles used; its position is not)
 * @param[in]  md_m  measured depth in [s1->md_m, s2->md_m] (m)
 * @param[out] p     the point: md, inc, azi and position (azimuth in [0, 2 pi),
 *                   that of s1 where the direction is vertical)
 * @return BN_OK; BN_E_ARG for NULL or md outside the course; otherwise as
 *         bn_survey_mincurv_d().
 * @par Equations
 * u = (md - md1)/dMD; t(u) = [sin((1-u) beta) t1 + sin(u beta) t2] / sin(beta)
 * (spherical interpolation, written with sinc so beta -> 0 is exact);
 * position = p1 + minimum curvature from (md1, t1) to (md, t(u)), which lies
 * on the same arc, so interpolating at md2 reproduces bn_survey_next_d().
 */
bn_status bn_survey_interp_d(const bn_survey_station_d *s1, const bn_survey_station_d *s2,
                             double md_m, bn_survey_station_d *p);

/**
 * @brief bn_real version of bn_survey_mincurv_d() (the same source
 *        instantiated for bn_real); same arguments, returns and equations.
 */
bn_status bn_survey_mincurv(bn_real md1_m, bn_real inc1_rad, bn_real azi1_rad, bn_real md2_m,
                            bn_real inc2_rad, bn_real azi2_rad, bn_survey_course *c);

/**
 * @brief A bn_real station at a tie-on point (position zero compensation).
 * @return BN_OK; BN_E_ARG for NULL or an inclination outside [0, pi]; BN_E_NANINF.
 */
bn_status bn_survey_station_init(bn_survey_station *s, bn_real md_m, bn_real inc_rad,
                                 bn_real azi_rad, bn_real tvd_m, bn_real north_m, bn_real east_m);

/**
 * @brief bn_real version of bn_survey_next_d(): s2 gets s1's position plus
 *        the course increments, summed with compensation (Neumaier: the
 *        rounding error of each addition is carried in comp_m).
 * @param[in]     s1  previous station, made by bn_survey_station_init(),
 *                    bn_survey_next() or bn_survey_interp() (its position is
 *                    read from sum_m/comp_m, not from tvd_m/north_m/east_m)
 * @param[in,out] s2  md_m, inc_rad, azi_rad in; position (and sum/comp) out
 * @param[out]    c   the course, or NULL
 * @return as bn_survey_mincurv_d(); s2 untouched on error.
 */
bn_status bn_survey_next(const bn_survey_station *s1, bn_survey_station *s2, bn_survey_course *c);

/**
 * @brief bn_real version of bn_survey_interp_d(): position (compensated, as
 *        bn_survey_next()) and direction at md between s1 and s2.
 */
bn_status bn_survey_interp(const bn_survey_station *s1, const bn_survey_station *s2, bn_real md_m,
                           bn_survey_station *p);

#ifdef __cplusplus
}
#endif
#endif /* BORENAV_BN_SURVEY_H */
