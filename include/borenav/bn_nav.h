/**
 * @file bn_nav.h
 * @brief The facade: one call per IMU sample runs the whole per-sample path.
 *
 * bn_nav_step(&nav, &raw_sample), top to bottom (src/nav.c):
 *   0. bn_guard_step       the raw sample checked (bn_guard.h): refused if
 *                          not valid (state untouched), gaps bridged,
 *                          spikes held back, saturation and stuck flagged
 *   1. bn_ekf_compensate   sensor compensation with the filter's estimates
 *   2. bn_zupt_step        stationary detector (compensated, unfiltered)
 *      bn_lpf_imu_step     the optional vibration low-pass (n->lpf)
 *   3. bn_ekf_accumulate   interval sums for the next prediction
 *   4. bn_mech_step        strapdown mechanization
 *   5. every predict_n samples: bn_ekf_predict, then while stationary
 *      bn_ekf_update_zupt and bn_ekf_update_zaru (mean rate since the last
 *      ZARU), then bn_ekf_feedback
 *
 * @par Attitude lost and re-aligned
 * A gyro clip (or a gap) leaves attitude errors the guard cannot repair; its
 * variance goes into the filter.  Once an attitude variance exceeds
 * BN_NAV_ATT_LOST_VAR ((5 deg)^2) the errors are beyond the filter's
 * small-angle model: a tilt error of degrees puts gravity into the computed
 * horizontal specific force, which F ([f_l x], bn_ekf.h) reads as an
 * acceleration that makes the heading observable, so the first ZUPTs after
 * the clip "measure" the heading (accuracy.stream_saturating before this:
 * 0.05 deg of sigma against 20 deg of error).  The attitude is then lost
 * (n->att_lost) until a stationary period re-aligns it: the detector
 * blocks of the period are summed (mean specific force f_b and rate w_b,
 * compensated, over T seconds), and at every stationary block the attitude
 * is replaced by the coarse alignment from them (bn_align_coarse: gravity
 * and the Earth rate, any orientation; no linearisation, whatever the
 * error), the error estimate zeroed, and the attitude rows of P written as
 * what the alignment's errors are: a linear function of the filter's bias
 * errors plus the period's averaged noise (src/nav.c derives it), not an
 * independent look (BN_NAV_REALIGNED).  The loss ends when the attitude
 * variances are within the small-angle bound; until then each stationary
 * period re-aligns afresh and the rows carry BN_NAV_ATT_LOST.  While lost,
 * no ZARU (the Earth rate it expects comes through the lost attitude and
 * would go into the gyro biases the re-alignment needs); at a re-alignment
 * the ZARU's rate sum restarts (those rates are in the alignment) and F's
 * low-passed specific force restarts from the aligned gravity (the lost
 * attitude had put gravity into its horizontal).  The re-alignment's
 * azimuth is a single-position gyrocompass's over T: about 6 deg for an
 * LN-200 over 25 s at 51 N, 2-3 deg over 3 min.
 *
 * Aiding that arrives from outside (height from the pipe tally, later
 * measured depth) goes through bn_nav_aid_*() whenever it is available.
 * The firmware's ISR and `borenav replay` call exactly this.
 */
#ifndef BORENAV_BN_NAV_H
#define BORENAV_BN_NAV_H

#include "bn_config.h"
#include "bn_ekf.h"
#include "bn_guard.h"
#include "bn_lpf.h"
#include "bn_mech.h"
#include "bn_zupt.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  bn_mech_cfg mech;
  bn_ekf_cfg ekf;
  bn_zupt_cfg zupt;
  bn_guard_cfg guard;      /**< the raw-sample checks (bn_guard.h) */
  uint8_t filter;          /**< 1: run the EKF; 0: mechanization only */
  uint8_t zupt_on;         /**< 1: ZUPT (and ZARU if zaru) while stationary */
  uint8_t zaru;            /**< 1: ZARU while stationary */
  uint16_t predict_n;      /**< samples per prediction (40 at 400 Hz: 10 Hz) */
  bn_real zupt_sigma_mps;  /**< ZUPT pseudo-measurement sigma (m/s) */
  uint8_t adapt_noise;     /**< 1: process noise follows the measured sensor noise (default 1) */
  bn_real vib_ratio;       /**< measured / nominal noise rms above which the tool vibrates (default 10) */
  uint8_t vib_blocks;      /**< detector blocks in a row above vib_ratio to declare vibration
                                (default 2): a turn's start shows in one block only */
  bn_real vib_bg_rw_rps_rts; /**< gyro-bias random walk while vibrating (rad/s/sqrt(s)); default 0 */
  bn_real vib_bg_step_rps;   /**< 1-sigma gyro-bias step when a vibration starts or stops
                                  (rad/s); default 50 deg/h, the thesis's mean shifts
                                  (Y gyro 0 -> 70 deg/h) */
  uint8_t zupt_reset_n;    /**< ZUPT epochs rejected in a row at a detected stop before the
                                velocity covariance is opened to take them (default 5; 0 never) */
  bn_real axis_hold_s;     /**< how long after the last along-hole or borehole aid the tool is
                                still taken to move along its axis, for the rows' velocity and
                                F (default 30 s; 0: not at all; see "The rows' velocity") */
} bn_nav_cfg;

/** Solution flags (bit field). */
enum {
  BN_NAV_STATIONARY = 1,   /**< the detector (or a schedule) says stationary */
  BN_NAV_ZUPT_DONE = 2,    /**< a ZUPT was applied at this step */
  BN_NAV_REJECTED = 4,     /**< an update at this step was rejected by its gate */
  BN_NAV_UNHEALTHY = 8,    /**< the filter's health flags are set (bn_ekf_health) */
  BN_NAV_VIBRATING = 16,   /**< the measured noise says the tool vibrates */
  BN_NAV_RESET = 32,       /**< the velocity covariance was opened to take a ZUPT */
  BN_NAV_GAP = BN_GUARD_GAP,             /**< samples were lost before this one: bridged */
  BN_NAV_SPIKE = BN_GUARD_SPIKE,         /**< a channel was held back as a spike suspect */
  BN_NAV_SATURATED = BN_GUARD_SATURATED, /**< a channel is at its range */
  BN_NAV_STUCK = BN_GUARD_STUCK,         /**< a channel repeats one raw value (stuck) */
  BN_NAV_ATT_LOST = 1024,  /**< the attitude is lost (file comment): not yet re-aligned
                                within the small-angle bound */
  BN_NAV_REALIGNED = 2048  /**< the attitude was re-aligned from a stationary period at
                                this step (file comment) */
};

/** Attitude variance (rad^2, (5 deg)^2) beyond which the attitude is lost
 *  and re-aligned at the next stationary period (file comment). */
#define BN_NAV_ATT_LOST_VAR BN_R(7.615435e-3)

typedef struct {
  bn_nav_cfg cfg;
  bn_mech mech;
  bn_ekf ekf;
  bn_zupt zupt;
  bn_guard guard;          /**< the raw-sample checks and their counters */
  uint16_t since_predict;
  bn_real w_sum[3];        /**< sum of compensated dtheta while stationary (rad) */
  bn_real w_T;             /**< its duration (s) */
  unsigned flags;          /**< BN_NAV_* of the last step */
  bn_ekf_innov last_zupt[3], last_zaru[3], last_height, last_axial, last_borehole[2];
  bn_ekf_innov last_hole_line[3];
  bn_real w_b_rps[3];      /**< last compensated body rate (rad/s), for lever arms */
  uint32_t n_samples, n_zupt, n_zaru, n_height, n_axial, n_borehole, n_rejected;
  uint32_t n_hole_line;
  uint32_t n_resets;       /**< velocity covariance resets (BN_NAV_RESET) */
  uint8_t zupt_rej_run;    /**< ZUPT epochs rejected in a row */
  uint8_t vibrating;       /**< vibration declared (vib_blocks noisy blocks in a row) */
  uint8_t vib_run;         /**< noisy detector blocks in a row */
  uint8_t att_lost;        /**< 1 while the attitude is lost (file comment) */
  bn_real ra_f[3], ra_w[3]; /**< sums of the stationary blocks' mean f (m/s) and w (rad)
                                 times their length, while lost */
  bn_real ra_T;            /**< their length (s) */
  uint32_t n_realign;      /**< re-alignments (BN_NAV_REALIGNED) */
  uint32_t n_lost;         /**< attitude losses (att_lost 0 -> 1) */
  bn_real ax_b[3];         /**< tool axis of the last along-hole or borehole aid (body, unit) */
  bn_real lever_b_m[3];    /**< the last borehole aid's lever arm (body, m; zero: none) */
  bn_real ax_age_s;        /**< time since that aid (s) */
  uint8_t ax_set;          /**< 1 once such an aid has given the axis */
  uint8_t v_lin_ok;        /**< 1: v_lin holds this epoch's rows' velocity */
  bn_real v_lin[3];        /**< the velocity this epoch's velocity rows are linearised at
                                (ENU, m/s; "The rows' velocity") */
  /** optional vibration low-pass (thesis sec. 2.5.4), caller-owned, NULL by
   *  default: applied after the detector, which must see the unfiltered
   *  signal, and before the mechanization; set it after bn_nav_init */
  bn_lpf_imu *lpf;
} bn_nav;

/** Defaults for an LN-200 at rate_hz: filter on, ZUPT + ZARU on, prediction
 *  at 10 Hz, ZUPT sigma 0.001 m/s; the Earth model WGS84; the guard's
 *  defaults (bn_guard_cfg_default) with the spike test's noise from the
 *  detector's per-sample noise (zupt.sw_rps, zupt.sf_mps2). */
bn_nav_cfg bn_nav_cfg_default(bn_real rate_hz);

/**
 * @return BN_OK, or the first error of bn_mech_init / bn_ekf_init /
 *         bn_zupt_init / bn_guard_init (BN_E_ARG, BN_E_NANINF, BN_E_SINGULAR).
 */
bn_status bn_nav_init(bn_nav *n, const bn_nav_cfg *cfg, const bn_nav_state *x0);

/**
 * One raw sample through the whole path.  The guard runs first
 * (bn_guard_step); the variance it returns for a gap or a saturated channel
 * is added to the filter's attitude and velocity states (each axis).
 * @return BN_OK (the guard's flags, if any, are in n->flags); BN_E_ARG
 *         (NULL, dt <= 0), BN_E_NANINF (NaN/Inf in dt or a channel),
 *         BN_E_RANGE (dt far from the nominal interval: bn_guard_cfg's
 *         dt_min_ratio, gap_max_s; a channel beyond bn_guard_limit, 2 x
 *         its range) for a bad sample: refused, the whole
 *         instance unchanged, the next good sample continues as if the bad
 *         one had not been there; BN_E_STATE if the mechanization or the
 *         filter failed (state kept as before the step where possible).
 */
bn_status bn_nav_step(bn_nav *n, const bn_sample *raw);

/** Height aiding (pipe tally, known TVD): one gated update and feedback. */
bn_status bn_nav_aid_height(bn_nav *n, double h_m, bn_real sigma_m);

/*
 * The rows' velocity.  The along-hole and borehole rows are linearised at
 * the velocity the hole allows, not at the estimate's: the true velocity is
 * along the tool axis (plus the lever arm's w x r), so both take
 * v_lin = (a . v_est) a (a the estimated axis in l) plus C (w x r) as the v
 * of their attitude term -u^T [v x] phi (bn_ekf_update_body_velocity_ref);
 * at a ZUPT epoch v_lin = 0, the ZUPT's own.  Linearising at v_est, which
 * is v + dv, adds (dv x u) . phi to the row: a product of two errors taken
 * for first-order information, and a velocity error across the axis then
 * acts as a heading reference that does not exist (the rows cannot see a
 * heading error, which turns the velocity and the tool axis together).
 * The same v_lin, computed at each prediction from the state before it,
 * goes to F (bn_ekf_set_v_lin; bn_ekf.h, "The specific force in F from
 * the rows' velocity"), so that F carries the heading's unobservable
 * direction from epoch to epoch as the rows define it: the rule of the
 * observability-constrained EKF (Huang, Mourikis and Roumeliotis 2010;
 * Hesch et al. 2014).  This holds from the first along-hole or borehole
 * aid until cfg.axis_hold_s after the last one; otherwise (no such aid,
 * or the tool moving without one) F takes its low-pass and the rows their
 * own epoch's axial velocity.  Measured on the 300 m single-position well
 * (docs/accuracy.md, "Azimuth").
 */

/**
 * Along-hole speed (measured depth): the mean speed along the tool axis
 * a_b (unit, body) over the last depth interval, v = dMD/dt, as a velocity
 * along a_b at this epoch; the sensor's lever-arm velocity is along-axis
 * free (it is perpendicular to the spin axis).  One gated update and
 * feedback.
 * @param sigma_mps  1-sigma of dMD/dt: the depth error model's increment
 *                   noise and scale term over the interval (docs/drilling.md)
 */
bn_status bn_nav_aid_axial_speed(bn_nav *n, const bn_real a_b[3], bn_real v_mps,
                                 bn_real sigma_mps);

/**
 * Measured depth as the along-hole distance (needs cfg.ekf.along_hole):
 * the first call starts the distance at md_m (the reading's 1-sigma
 * sigma_m its error), each later one is a gated update of the filter's
 * along-hole distance by the reading, then feedback (bn_ekf.h, "The
 * along-hole states": each reading enters once, so the along-hole error
 * does not random-walk as with bn_nav_aid_axial_speed over windows that
 * share their readings).  Either marks the tool axis seen for the rows'
 * velocity.  Counted in n_axial, innovation in last_axial.
 * @return BN_OK, BN_REJECTED; BN_E_ARG (NULL), BN_E_STATE (no filter or
 *         no along-hole states), BN_E_NANINF, BN_E_ARG (sigma_m <= 0).
 */
bn_status bn_nav_aid_depth(bn_nav *n, double md_m, bn_real sigma_m);

/**
 * The borehole (non-holonomic) constraint: the spin axis does not move
 * across the hole, so the sensor's velocity across the tool axis is the
 * lever-arm term w x r only (r_b: the sensor's offset from the spin axis,
 * body axes, m; w the compensated rate relative to the Earth).  Two gated
 * updates along the tool frame's x_t and y_t (body unit vectors) with the
 * given sigma (vibration, hole enlargement), then feedback.  The axis and
 * lever arm of an accepted update are kept for the rows' velocity of the
 * following epochs ("The rows' velocity").
 * @return BN_OK, BN_REJECTED (gated); BN_E_ARG (NULL), BN_E_STATE (no
 *         filter), BN_E_NANINF / BN_E_RANGE for a lever arm that is not
 *         finite or longer than BN_NAV_LEVER_MAX_M (nothing changed), or
 *         the rows' own errors.
 */
bn_status bn_nav_aid_borehole(bn_nav *n, const bn_real x_t_b[3], const bn_real y_t_b[3],
                              const bn_real lever_b_m[3], bn_real sigma_mps);

/**
 * The borehole constraint as position (needs cfg.ekf.hole_line): the
 * sensor stays within sigma_m (m: vibration, clearance) of the line its
 * own tool axis traces (bn_ekf.h, "The hole-line states").  The first call
 * starts the excursion at the lever arm's offset across the axis (lever_b_m:
 * the sensor's offset from the spin axis, body, m; NULL: none); each later
 * one is three gated updates (bn_ekf_update_hole_line), then feedback.  It
 * bounds the cross-track and vertical position to what the attitude
 * errors make of them, where the velocity form alone lets them random-walk
 * with its noise.  Counted in n_hole_line, innovations in last_hole_line.
 * @return BN_OK, BN_REJECTED; BN_E_ARG (NULL), BN_E_STATE (no filter or no
 *         hole-line states), BN_E_NANINF / BN_E_RANGE for the lever arm
 *         (as bn_nav_aid_borehole), BN_E_ARG (sigma_m <= 0).
 */
bn_status bn_nav_aid_hole_line(bn_nav *n, const bn_real lever_b_m[3], bn_real sigma_m);

/** Largest lever arm bn_nav_aid_borehole() takes (m): a sensor further
 *  off the spin axis is not in a borehole tool (the CLI's --lever-arm
 *  range). */
#define BN_NAV_LEVER_MAX_M BN_R(1.0)

/** Force the stationary decision from a schedule (BN_ZUPT_AUTO to release). */
void bn_nav_force_stationary(bn_nav *n, uint8_t mode);

/** The navigation solution and its 1-sigma uncertainties. */
typedef struct {
  double lat_rad, lon_rad, h_m;
  bn_real v_l[3];
  bn_real q_b2l[4];
  bn_real sigma_pos_m[3];   /**< E, N, U */
  bn_real sigma_vel_mps[3];
  bn_real sigma_att_rad[3]; /**< about E, N, U (U: azimuth) */
  unsigned flags;           /**< BN_NAV_* */
} bn_nav_solution;

void bn_nav_get_solution(const bn_nav *n, bn_nav_solution *out);

#ifdef __cplusplus
}
#endif
#endif /* BORENAV_BN_NAV_H */
