/**
 * @file bn_ekf.h
 * @brief Closed-loop error-state extended Kalman filter around the
 *        mechanization (bn_mech.h): 15 states, or 21 with scale factors,
 *        plus one or two along-hole states for measured depth and three
 *        hole-line states for the borehole constraint's position form.
 *
 * @par Error state (all errors are estimate minus truth)
 *   x = [dr_l (3, m ENU), dv_l (3, m/s ENU), phi (3, rad, l frame),
 *        db_a (3, m/s^2 body), db_g (3, rad/s body),
 *        ds_a (3, 1), ds_g (3, 1),                (optional)
 *        ds_ah (m), dk_md (1),                    (optional, after the rest)
 *        dq_hl (3, m ENU)]                        (optional, last)
 * with the attitude error phi defined by C_b2l_est = (I - [phi x]) C_b2l
 * (Titterton & Weston 2004, sec. 12.3), and the sensors compensated as
 * f_c = (f_meas - b_a_est)/(1 + s_a_est) per axis, likewise the gyros.
 *
 * @par Continuous error dynamics (ENU; Titterton & Weston eq. 12.6-12.8,
 *      Groves 2013 sec. 14.2, written for estimate-minus-truth errors)
 *   d(dr)/dt  = dv
 *   d(dv)/dt  = [f_l x] phi - C db_a - C diag(f_b) ds_a
 *               - [(2 w_ie + w_el) x] dv + (2 g / R) dr_U e_U
 *   d(phi)/dt = -[w_il x] phi + dw_el(dv) + C db_g + C diag(w_b) ds_g
 *   d(db)/dt  = -db / tau + w_b     (first-order Gauss-Markov)
 *   d(ds)/dt  = 0 (random constant)
 * with dw_el(dv) = [-dvN/(M+h), dvE/(N+h), dvE tan(lat)/(N+h)],
 * C = C_b2l, f_l = C f_b.
 *
 * @par The along-hole states (measured depth; cfg.along_hole)
 * The filter integrates the distance travelled along the tool axis a_b
 * (body, unit; cfg.tool_axis_b), s = integral of (C a_b) . v dt (in double,
 * s_ah_m), and carries its error ds_ah and, with along_hole = 2, the depth
 * log's scale error dk_md (a random constant, 1-sigma cfg.md_scale_sigma).
 * With a_l = C a_b and C_est = (I - [phi x]) C,
 *   d(ds_ah)/dt = a_l . dv + (v x a_l) . phi,        d(dk_md)/dt = 0,
 * v taken as the rows' velocity (bn_ekf_set_v_lin) when given: along the
 * axis, where the attitude term vanishes.  A depth reading md = MD (1 + k)
 * + e (scale from the first reading md_0, e white, 1-sigma the reading's)
 * is then one scalar update (bn_ekf_update_along_hole):
 *   z = s_est - (md - k_est D) = ds_ah + D dk_md - e,   D = md - md_0.
 * Why a distance and not the speed dMD/dt over a window: consecutive
 * windows share a reading, so the speeds' errors are (e_k - e_k-1) / T,
 * and a filter that takes them as independent lets the along-hole
 * position wander as a random walk of 2 sigma^2 per window, while the
 * true error telescopes to e_N - e_0 (docs/drilling.md; measured over 30
 * seeds, docs/accuracy.md: with an exact depth log the TVD sigma was 2-4x
 * the actual error, with 5 mm readings 92 % of the stations were
 * optimistic, TVD ANEES 2.61).  Here each
 * reading enters once, and the along-hole error stays at the reading's
 * plus the scale's k D.
 *
 * @par The hole-line states (the borehole constraint as position; cfg.hole_line)
 * The tool moves along its own axis, so the part of its velocity across
 * the axis integrates to the sensor's excursion from the line the axis
 * traces (vibration, the lever arm's circle): bounded, a centimetre or two,
 * where the borehole constraint's white velocity noise (bn_nav_aid_borehole)
 * lets the filter's cross-track and vertical position random-walk (its
 * variance grows by about sigma_v^2 T per epoch: measured 0.065 m of TVD
 * sigma at the 300 m well's TD with sigma_v 0.01 m/s at 10 Hz, seed 5,
 * docs/accuracy.md).  The
 * filter integrates (3 states, l frame, bn_real q_hl)
 *   q = integral of (I - a_l a_l^T) v dt,
 * whose truth is that excursion, and a reading "q = the lever arm's own
 * displacement" (bn_ekf_update_hole_line) pins the position to the axis's
 * trace; its errors then come from the attitude only, as a minimum
 * curvature survey's do.  With C_est = (I - [phi x]) C, a_est = a + a x
 * phi, v = u a + v_p (u = a . v, v_p across: the lever arm's):
 *   d(dq)/dt = (I - a a^T) dv - u [a x] phi - a ((v_p x a)^T phi),
 * v again the rows' velocity when given.  A heading error turns v and a
 * together (dv = v x phi): (I - a a^T)(v x phi) = u (a x phi), and the
 * row gives zero for it, as the borehole rows do (bn_nav.h).
 *
 * @par Discretisation (stated)
 * The mechanization calls bn_ekf_accumulate() every sample; it sums the
 * sample's C dv, C dtheta-weighted terms and dt, so that at each prediction
 * (bn_ekf_predict(), at a configurable interval T, e.g. 0.1 s) the interval's
 * mean F is known.  Phi = I + F T + (F T)^2 / 2; the noise enters by the
 * trapezoid rule, P = Phi (P + Qd/2) Phi^T + Qd/2, Qd = G Qc G^T T with
 * Qc = diag(VRW^2, ARW^2, 2 sigma_ba^2/tau_a, 2 sigma_bg^2/tau_g).
 *
 * @par The specific force in F (f_tau_s)
 * [f_l x] is built from
 *     f_F = f_lp + shrink(f_mean - f_lp, BN_EKF_F_K sigma_f),
 * with f_mean the interval's mean f_l, f_lp its first-order low-pass of time
 * constant f_tau_s (per prediction f_lp += T / (f_tau_s + T)
 * (f_mean - f_lp); f_lp = f_mean at the first), sigma_f = VRW sqrt(q_scale_a
 * / T) the white noise of f_mean (largest axis) and shrink(d, t) =
 * sign(d) max(|d| - t, 0) per axis.  Not from f_mean itself: that carries
 * the accelerometers' white noise (3.7 mm/s^2 at T = 0.1 s), and a filter
 * that believes a random horizontal f acts on the heading error and then
 * sees the ZUPT velocity unmoved concludes that the heading error is
 * small: at rest, where heading is not observable beyond the gyrocompass
 * limit, the azimuth sigma fell from 4.46 deg (the closed form) to 1.8 deg
 * in 1000 s (tests/accuracy/test_ekf_heading_unobservable.c).  The
 * low-pass divides the noise's variance by about 2 f_tau_s / T; the
 * shrinkage keeps a real acceleration (a move, a vibration: far above
 * sigma_f) with only its noise-level part removed, and drops what is noise
 * (above 3 sigma a white sample passes 1e-4 of its variance).  f_tau_s = 0:
 * f_F = f_mean (the plain linearisation).
 * @par The specific force in F from the rows' velocity (bn_ekf_set_v_lin)
 * When the caller gives, before this prediction and the one before it, the
 * velocity v_lin (ENU) at which its velocity rows are linearised (the
 * tool's velocity as the aids define it: zero at a ZUPT, along the tool
 * axis in a borehole), F takes the specific force that velocity needs:
 *     f_F T = v_lin(k) - v_lin(k-1) + [w_c_dt x] (v_lin(k) + v_lin(k-1)) / 2
 *             + (0, 0, g) T,
 * from dv/dt = f_l - (2 w_ie + w_el) x v + g_l (bn_mech.h), g the normal
 * gravity.  Why: a heading error phi_U rotates the whole solution about the
 * vertical, attitude and velocity together (dv = phi_U x v), and no row
 * sees it; the linearised filter keeps that direction unobservable only if
 * F moves it from one epoch to the next exactly as the rows define it
 * there, which needs F's velocity change to be the rows' (the rule of the
 * observability-constrained EKF: Huang, Mourikis and Roumeliotis, IJRR
 * 29(5), 2010; Hesch et al., IEEE T-RO 30(1), 2014).  Any other f_F, the
 * measured one with its noise or the low-pass with its lag, leaves
 * phi_U x (v_lin - integral of f_F) for the rows to read as heading
 * information.  Without a v_lin at both ends, the low-pass above.
 * @par Scale factors (21 states) from the same f_F
 * The accelerometer scale-factor block of F is -C diag(C^T f_F) T, summed
 * per sample as sum_k f_F,k sum(C_ij C_kj dt), not -C diag(dv_b) of the
 * measured increments: those carry the white noise the scale error is
 * then regressed on.  At rest a cross-axial accelerometer sees only its
 * bias and noise, E[n dv] = E[n^2] > 0, and every ZUPT moved its scale
 * estimate the same way (measured: +0.04 ppm/s, 1600 ppm after a 12 h
 * well against a drawn 13 ppm; docs/accuracy.md).  Likewise the ZARU's
 * scale-factor column is the Earth rate it predicts, not the measured
 * mean rate (bn_ekf_update_zaru).  A body axis whose f_F component is
 * within BN_EKF_F_K sigma of g phi (phi the tilt sigma) gets no scale
 * column: C^T f_F is taken at the estimated attitude, so there its value is
 * the attitude error itself, which also drives the velocity innovation,
 * and the scale estimate was regressed on it (a vertical tool's cross-axial
 * scale estimates, which nothing observes, went to -500 ppm in 9 h with
 * only the gyros' white noise; docs/accuracy.md).  Below the threshold the
 * scale's effect, f s, is under 3 g phi s: 1e-6 m/s^2 for 0.02 deg and
 * 1000 ppm.
 * @par The attitude correction and the accelerometer errors (bn_ekf_feedback)
 * The feedback turns the attitude, C1 = exp([phi x]) C0, and with it the
 * body axes in which the accelerometer errors are carried; their part of P
 * is turned to follow, P <- G P G^T with G the identity but the bias rows:
 *     db_a <- T db_a + (T - I) diag(f_b) ds_a,   T = C1^T C0,
 * f_b = C0^T f_lp the body specific force (the scale term with 21 states).
 * Then C1 (db_a + diag(f_b) ds_a) = C0 (db_a + diag(f_b) ds_a): every
 * variance and correlation of the accelerometer errors' l-frame effect is
 * the same before and after.  Why: the rows learn those errors only
 * through the velocity, as that l-frame vector (at rest the ZUPT sees
 * [f x] phi - C (db_a + diag(f_b) ds_a): g times the tilt plus the errors,
 * not the split).  The linearised reset (G = I: "db_a does not change when
 * C does") keeps the knowledge in the old body axes; after an azimuth
 * correction dpsi the rows evaluate it at C1, and a fraction dpsi of the
 * errors' uncertainty seems to have turned out of the ambiguity:
 * information that is not there (a second-order term, dpsi x db_a, that
 * the linear reset drops; it adds up because the ambiguity is never
 * resolved).  With single-position stations the azimuth estimate wanders
 * by degrees (its sigma is 5-6 deg), and that false information moved the
 * horizontal bias estimate steadily: at rest, level, with only the gyros'
 * white noise, the east accelerometer bias estimate went to -850 ug
 * (3 sigma) in 2.2 h and the tilt about north followed (0.045 deg; 0.013
 * deg/h).  The bias rows alone turned (db_a <- T db_a) broke the vertical
 * tool's own ambiguity, b_z + g s_z, instead: the axial bias and scale
 * estimates then drifted apart at 4 ug per 1000 s (docs/accuracy.md).  G is
 * the identity to first order: a filter whose corrections are small is
 * unchanged.  The gyro biases are not turned: the ZARU measures them in
 * body axes (tried: no change to the drift).
 * @par Updates
 * Sequential scalar updates (no matrix inverse), each in Joseph form
 * P = (I - K h) P (I - K h)^T + K R K^T (computed in O(n^2) for a row h),
 * symmetrised, with per-state variance floors.  Every update returns its
 * innovation, innovation variance and normalised test ratio
 * nu^2 / (S gate); a ratio above 1 rejects it (BN_REJECTED).  Corrections
 * accumulate in x until bn_ekf_feedback() moves them into the navigation
 * state and the sensor compensation, then x is reset to zero.
 *
 * No heap: all matrices live in the instance (about 4 NMAX^2 reals: 22 kB
 * in double, 11 kB in float for NMAX = 26).
 */
#ifndef BORENAV_BN_EKF_H
#define BORENAV_BN_EKF_H

#include "bn_config.h"
#include "bn_mech.h"

#ifdef __cplusplus
extern "C" {
#endif

/** State indices (first element of each 3-block). */
enum {
  BN_EKF_POS = 0,  /**< dr_l, m */
  BN_EKF_VEL = 3,  /**< dv_l, m/s */
  BN_EKF_ATT = 6,  /**< phi, rad */
  BN_EKF_BA = 9,   /**< accelerometer bias error, m/s^2 */
  BN_EKF_BG = 12,  /**< gyro bias error, rad/s */
  BN_EKF_SA = 15,  /**< accelerometer scale-factor error, 1 */
  BN_EKF_SG = 18,  /**< gyro scale-factor error, 1 */
  BN_EKF_NMAX = 26 /**< 21, two along-hole states (at f->i_ah) and three hole-line (f->i_hl) */
};

/** Health flags (bit field), see bn_ekf_health(). */
enum {
  BN_EKF_HEALTH_OK = 0,
  BN_EKF_HEALTH_NOT_PD = 1,    /**< a variance <= 0 or a correlation beyond +-1 */
  BN_EKF_HEALTH_NANINF = 2,    /**< P or x not finite */
  BN_EKF_HEALTH_QUAT = 4       /**< attitude quaternion norm drifted */
};

/** Threshold, in white-noise sigmas, above which an interval's mean
 *  specific force counts as real in F (see "The specific force in F"). */
#define BN_EKF_F_K BN_R(3.0)

/** Noise model and initial uncertainty; units in the member names.
 *  Per-axis values are body x, y, z. */
typedef struct {
  uint8_t scale_states;        /**< 1: 21 states with scale factors, 0: 15 */
  bn_real vrw_mps_rts[3];      /**< accelerometer velocity random walk (m/s/sqrt(s)) */
  bn_real arw_rad_rts[3];      /**< gyro angle random walk (rad/sqrt(s)) */
  bn_real ba_sigma_mps2[3];    /**< accel bias (Gauss-Markov) sigma (m/s^2) */
  bn_real ba_tau_s[3];         /**< accel bias correlation time (s) */
  bn_real bg_sigma_rps[3];     /**< gyro bias sigma (rad/s) */
  bn_real bg_tau_s[3];         /**< gyro bias correlation time (s) */
  bn_real sa_sigma[3];         /**< accel scale factor sigma (1) */
  bn_real sg_sigma[3];         /**< gyro scale factor sigma (1) */
  bn_real p0_pos_m[3];         /**< initial position sigma ENU (m) */
  bn_real p0_vel_mps[3];       /**< initial velocity sigma ENU (m/s) */
  bn_real p0_att_rad[3];       /**< initial attitude sigma (E, N tilt, U azimuth) (rad) */
  bn_real p0_ba_scale;         /**< initial accel bias sigma / ba_sigma (1) */
  bn_real p0_bg_scale;         /**< initial gyro bias sigma / bg_sigma (1) */
  bn_real floor_var[BN_EKF_NMAX]; /**< variance floors, per state (unit^2) */
  bn_real gate;                /**< chi-square gate on nu^2/S (1 dof): 16 = 4 sigma */
  bn_real f_tau_s;             /**< low-pass of f_l in F (s; 0: none); see above */
  uint8_t along_hole;          /**< along-hole states: 0 none, 1 ds_ah, 2 ds_ah and dk_md */
  bn_real tool_axis_b[3];      /**< the tool axis in body axes (unit, default -z) for
                                    s_ah and q_hl */
  bn_real md_scale_sigma;      /**< depth scale error sigma (1), along_hole = 2 */
  uint8_t hole_line;           /**< 1: the three hole-line states dq_hl (file comment) */
} bn_ekf_cfg;

/** The result of one scalar update (PX4 EKF2 style). */
typedef struct {
  bn_real innov;       /**< nu = z - h x (measurement units) */
  bn_real innov_var;   /**< S = h P h^T + R */
  bn_real test_ratio;  /**< nu^2 / (S gate); > 1 is rejected */
  bn_status status;    /**< BN_OK, BN_REJECTED, or an error */
} bn_ekf_innov;

/** Per-interval sums the prediction needs (filled by bn_ekf_accumulate). */
typedef struct {
  bn_real T_s;          /**< sum of dt (s) */
  bn_real f_l_dt[3];    /**< sum of C dv (m/s): T times the mean f_l */
  bn_real C_dt[3][3];   /**< sum of C dt (s) */
  bn_real CC_dt[3][3][3]; /**< sum of C_ij C_kj dt (s), [i][j][k] with k >= i, 21 states
                               only: the scale-factor block of F from f_F (file comment) */
  bn_real Cw_dt[3][3];  /**< sum of C diag(dtheta) (rad) */
  bn_real w_il_dt[3];   /**< sum of w_il dt (rad) */
  bn_real w_c_dt[3];    /**< sum of (2 w_ie + w_el) dt (rad) */
  bn_real ah_dt;        /**< sum of (C a_b) . v dt (m): the along-hole distance */
  bn_real hl_dt[3];     /**< sum of (I - a a^T) v dt (m, ENU): the hole-line excursion */
} bn_ekf_accum;

/** Phases of the prediction hook (bn_ekf.hook). */
enum {
  BN_EKF_HOOK_BEFORE_PREDICT = 0, /**< P is the epoch's final P_f(k); x_fed its corrections */
  BN_EKF_HOOK_AFTER_PREDICT = 1   /**< P is P_p(k+1), Phi the transition k -> k+1 */
};

struct bn_ekf_s;
/** Optional observer of each prediction, for a fixed-interval smoother on
 *  the host (NULL on firmware).  Called twice per bn_ekf_predict. */
typedef void (*bn_ekf_hook_fn)(void *ctx, const struct bn_ekf_s *f, int phase);

/** The filter instance (caller-owned). */
typedef struct bn_ekf_s {
  bn_ekf_cfg cfg;
  uint8_t n;                            /**< 15 or 21, plus cfg.along_hole */
  uint8_t i_ah;                         /**< index of ds_ah (n of the rest), 0: none */
  uint8_t ah_started;                   /**< 1: the first depth reading is in */
  uint8_t i_hl;                         /**< index of dq_hl (3), 0: none */
  uint8_t hl_started;                   /**< 1: bn_ekf_hole_line_start was called */
  bn_real x[BN_EKF_NMAX];               /**< error state, reset by feedback */
  bn_real P[BN_EKF_NMAX][BN_EKF_NMAX];  /**< covariance */
  bn_real Phi[BN_EKF_NMAX][BN_EKF_NMAX];/**< workspace: transition matrix */
  bn_real W[BN_EKF_NMAX][BN_EKF_NMAX];  /**< workspace */
  bn_real F[BN_EKF_NMAX][BN_EKF_NMAX];  /**< workspace: mean F times T */
  bn_ekf_accum acc;                     /**< sums since the last prediction */
  /* sensor compensation the filter maintains (totals, not errors) */
  bn_real b_a_mps2[3];                  /**< accel bias estimate (m/s^2) */
  bn_real b_g_rps[3];                   /**< gyro bias estimate (rad/s) */
  bn_real s_a[3];                       /**< accel scale-factor estimate (1) */
  bn_real s_g[3];                       /**< gyro scale-factor estimate (1) */
  double s_ah_m;                        /**< along-hole distance estimate (m, the
                                             depth log's datum from its first reading) */
  double md0_m;                         /**< that first reading (m): the scale's origin */
  bn_real k_md;                         /**< depth scale estimate (1) */
  bn_real q_hl[3];                      /**< hole-line excursion estimate (m, ENU) */
  /** corrections fed back since the last prediction (sum of x at each
   *  bn_ekf_feedback), for a smoother */
  bn_real x_fed[BN_EKF_NMAX];
  /** noise of the next prediction: VRW^2 and ARW^2 multiplied by these
   *  (>= 1), and this gyro-bias random walk added ((rad/s)^2/s), set by
   *  bn_ekf_set_noise() from the measured sensor noise (vibration) */
  bn_real q_scale_a, q_scale_g, q_bg_extra;
  bn_ekf_hook_fn hook;                  /**< NULL, or the prediction observer */
  void *hook_ctx;                       /**< its context */
  bn_real f_lp[3];                      /**< low-passed f_l for F (m/s^2, ENU) */
  bn_real v_lin[3];                     /**< the rows' velocity for the next prediction
                                             (m/s, ENU; bn_ekf_set_v_lin) */
  bn_real v_lin_prev[3];                /**< and the one of the last prediction */
  uint8_t v_lin_set, v_lin_prev_set;    /**< 1: the value above was given */
  uint32_t n_predict, n_update, n_reject;
} bn_ekf;

/** Defaults for an LN-200-class IMU (docs/filter.md lists them with sources):
 *  VRW 0.07 m/s/sqrt(h), ARW 0.07 deg/sqrt(h), accel bias 300 ug (1 h),
 *  gyro bias 1 deg/h (1 h), scale factors off, gate 16 (4 sigma), f_l in
 *  F low-passed over 60 s. */
bn_ekf_cfg bn_ekf_cfg_default(void);

/**
 * Initialise: x = 0, P = diag(p0^2), compensation zero.
 * @return BN_OK; BN_E_ARG for NULL or a non-positive sigma/tau;
 *         BN_E_NANINF for a non-finite value.
 */
bn_status bn_ekf_init(bn_ekf *f, const bn_ekf_cfg *cfg);

/**
 * Compensate one raw sample with the filter's current bias and scale
 * estimates: dtheta_c = (dtheta - b_g dt) / (1 + s_g), likewise dv.
 * out may alias in.
 */
void bn_ekf_compensate(const bn_ekf *f, const bn_sample *in, bn_sample *out);

/**
 * Add one mechanization step to the interval sums; call it with the
 * compensated sample and the state before the step.  Cheap (about 60 flops).
 */
void bn_ekf_accumulate(bn_ekf *f, const bn_nav_state *x, const bn_earth *E,
                       const bn_sample *s);

/**
 * Propagate P over the accumulated interval (Phi from the mean F, see the
 * file comment), then clear the sums.
 * @return BN_OK; BN_FLAGGED if the interval was empty (nothing done);
 *         BN_E_STATE if P became non-finite (P restored is not attempted:
 *         check bn_ekf_health()).
 */
bn_status bn_ekf_predict(bn_ekf *f, const bn_nav_state *x, const bn_earth *E);

/**
 * The velocity (ENU, m/s) at which the velocity rows of the coming epoch
 * are linearised, for F's specific force (file comment, "The specific
 * force in F from the rows' velocity").  Call it before bn_ekf_predict();
 * the prediction uses it and forgets it.  NULL (or a value that is not
 * finite): none this epoch (F then uses the low-pass, now and at the next
 * prediction).
 */
void bn_ekf_set_v_lin(bn_ekf *f, const bn_real v_l[3]);

/**
 * Adapt the next prediction's noise to the measured sensor noise: white
 * noise scaled by (measured / nominal)^2 (>= 1), and under vibration a gyro
 * bias random walk (thesis sec. 3.3: the gyro means shift by tens of deg/h
 * while vibrating and come back after).
 * @param scale_a, scale_g  multipliers of VRW^2 and ARW^2 (values < 1 are 1)
 * @param bg_rw_rps_rts    extra gyro-bias random walk (rad/s/sqrt(s)), or 0
 */
void bn_ekf_set_noise(bn_ekf *f, bn_real scale_a, bn_real scale_g, bn_real bg_rw_rps_rts);

/**
 * Add variance to one state (a reset: when the filter is shown wrong, e.g.
 * a ZUPT rejected epoch after epoch at a detected stop, its covariance is
 * opened so the measurement can be taken).  P stays positive definite.
 */
void bn_ekf_inflate(bn_ekf *f, int i, bn_real var_add);

/**
 * Generic sequential scalar update z = h x + v, v ~ N(0, R), with the dense
 * row h (length n).  Gated: nu^2/(S gate) > 1 rejects (no change).
 * @param gate  chi-square threshold, <= 0 for the configured one
 * @return BN_OK, BN_REJECTED, BN_E_ARG (R <= 0), BN_E_NANINF, BN_E_SINGULAR (S <= 0)
 */
bn_status bn_ekf_update(bn_ekf *f, const bn_real h[BN_EKF_NMAX], bn_real z, bn_real R,
                        bn_real gate, bn_ekf_innov *info);

/**
 * Zero-velocity update: three scalar updates of z = v_est (ENU), R = sigma^2.
 * info may be NULL or an array of 3.
 * @return the worst status of the three (errors < REJECTED < OK)
 */
bn_status bn_ekf_update_zupt(bn_ekf *f, const bn_nav_state *x, bn_real sigma_mps,
                             bn_ekf_innov info[3]);

/**
 * Zero angular rate relative to the Earth while stationary (ZARU), with the
 * gyrocompassing coupling: z = w_c - C_est^T w_ie_l, w_c the mean compensated
 * body rate over the stationary window; h_bg = -I, h_phi = C^T [w_ie x].
 * @param w_mean_b  mean compensated rate over the window (rad/s, body)
 * @param sigma_rps 1-sigma of that mean (ARW / sqrt(window))
 */
bn_status bn_ekf_update_zaru(bn_ekf *f, const bn_nav_state *x, const bn_earth *E,
                             const bn_real w_mean_b[3], bn_real sigma_rps,
                             bn_ekf_innov info[3]);

/** Height: z = h_est - h_meas (m), h_dr = e_U. */
bn_status bn_ekf_update_height(bn_ekf *f, const bn_nav_state *x, double h_meas_m,
                               bn_real sigma_m, bn_ekf_innov *info);

/**
 * Velocity in body axes, component by component (the borehole constraint
 * and along-hole speed build on it): z_i = (C_est^T v_est)_i - v_b_meas_i,
 * h_v = C^T (row i), h_phi = -(C^T [v x]) (row i).  mask: bit i set to use
 * axis i.
 */
bn_status bn_ekf_update_body_velocity(bn_ekf *f, const bn_nav_state *x,
                                      const bn_real v_b_meas_mps[3], const bn_real sigma_mps[3],
                                      unsigned mask, bn_ekf_innov info[3]);

/**
 * Velocity along one body direction u_b (unit): z = u_b . (C_est^T v_est)
 * - v_meas, h_v = (C u_b)^T, h_phi = -(C u_b)^T [v x].  The along-hole speed
 * from measured depth (u = the tool axis) and the borehole constraint (u
 * across it) are instances.
 */
bn_status bn_ekf_update_body_velocity_dir(bn_ekf *f, const bn_nav_state *x, const bn_real u_b[3],
                                          bn_real v_meas_mps, bn_real sigma_mps,
                                          bn_ekf_innov *info);

/** The same with the velocity of the attitude term given: h_phi = -(C
 *  u_b)^T [v_ref x], v_ref_l (ENU, m/s) the best estimate of the true
 *  velocity (bn_nav's aids: the estimate's component along the tool axis,
 *  bn_nav.h); the innovation still uses x->v_l.  bn_ekf_update_body_velocity_dir
 *  is this with v_ref = x->v_l. */
bn_status bn_ekf_update_body_velocity_ref(bn_ekf *f, const bn_nav_state *x, const bn_real u_b[3],
                                          const bn_real v_ref_l[3], bn_real v_meas_mps,
                                          bn_real sigma_mps, bn_ekf_innov *info);

/**
 * Start the along-hole distance at the first depth reading md_m (m): s_ah
 * = md_m plus the distance integrated since the last prediction, ds_ah a
 * fresh error of 1-sigma sigma_m (the reading's), uncorrelated with the
 * rest; md_m is the scale's origin.  A second call restarts it (after a
 * gap in the depth log).
 * @return BN_OK; BN_E_STATE without along-hole states; BN_E_NANINF,
 *         BN_E_ARG (sigma_m <= 0).
 */
bn_status bn_ekf_along_hole_start(bn_ekf *f, double md_m, bn_real sigma_m);

/**
 * A depth reading md_m (m, 1-sigma sigma_m) as the along-hole distance:
 * z = s_est - (md - k_est (md - md_0)), h: 1 at ds_ah, (md - md_0) at
 * dk_md (file comment, "The along-hole states").  Gated.
 * @return as bn_ekf_update; BN_E_STATE before bn_ekf_along_hole_start.
 */
bn_status bn_ekf_update_along_hole(bn_ekf *f, double md_m, bn_real sigma_m, bn_ekf_innov *info);

/** The along-hole distance estimate now (m): s_ah_m plus the part of the
 *  interval since the last prediction. */
double bn_ekf_along_hole(const bn_ekf *f);

/**
 * Start the hole-line excursion: q_hl = q0_l now (ENU, m; NULL: zero; the
 * lever arm's own offset across the axis, so that later readings are that
 * offset as it turns), dq_hl a fresh error of 1-sigma sigma_m per axis,
 * uncorrelated with the rest.
 * @return BN_OK; BN_E_STATE without hole-line states; BN_E_NANINF, BN_E_ARG.
 */
bn_status bn_ekf_hole_line_start(bn_ekf *f, const bn_real q0_l[3], bn_real sigma_m);

/**
 * The borehole constraint as position: three scalar updates z_i = q_i -
 * q_meas_i, h = 1 at dq_hl + i, R = sigma_m^2; q_meas_l (ENU, m) the
 * sensor's lever-arm offset across the axis, (I - a a^T) C r_b (NULL: zero),
 * as at the start; sigma_m the sensor's excursion in the hole (vibration,
 * clearance).  info may be NULL or an array of 3.
 * @return the worst of the three; BN_E_STATE before bn_ekf_hole_line_start.
 */
bn_status bn_ekf_update_hole_line(bn_ekf *f, const bn_real q_meas_l[3], bn_real sigma_m,
                                  bn_ekf_innov info[3]);

/** The hole-line excursion estimate now (m, ENU): q_hl plus the part of
 *  the interval since the last prediction. */
void bn_ekf_hole_line(const bn_ekf *f, bn_real q_l[3]);

/** Position in the local ENU frame at the current point: z = dr measured as
 *  (est - meas) in metres E, N, U; mask as above. */
bn_status bn_ekf_update_position(bn_ekf *f, const bn_real dpos_enu_m[3],
                                 const bn_real sigma_m[3], unsigned mask,
                                 bn_ekf_innov info[3]);

/**
 * Move the estimated errors into the navigation state and the sensor
 * compensation, then reset x to zero: position -= dr (through M, N), v -= dv,
 * q_b2l = exp(phi) * q_b2l (after folding the mechanization's residual),
 * b_est -= db, s_est -= ds, s_ah -= ds_ah, k_md -= dk_md, q_hl -= dq_hl; and turn the accelerometer errors' part of P
 * with the attitude ("The attitude correction and the accelerometer
 * errors" above).
 */
void bn_ekf_feedback(bn_ekf *f, bn_nav_state *x, const bn_earth *E);

/** Health flags of P, x and the attitude (BN_EKF_HEALTH_*). */
unsigned bn_ekf_health(const bn_ekf *f, const bn_nav_state *x);

/** 1-sigma of state i (sqrt of P[i][i]). */
bn_real bn_ekf_sigma(const bn_ekf *f, int i);

#ifdef __cplusplus
}
#endif
#endif /* BORENAV_BN_EKF_H */
