/**
 * @file bn_mech.h
 * @brief Strapdown mechanization in the local-level ENU frame, one step per
 *        IMU sample (angular and velocity increments over that sample's dt).
 *
 * State: geodetic latitude, longitude, ellipsoidal height; ENU velocity v_l;
 * attitude q_b2l (scalar first, v_l = q_b2l * v_b * q_b2l^-1).
 * Position and attitude are stored in compensated form (a value plus a small
 * residual) so that the float build keeps what a plain float update loses:
 * at 400 Hz a resting tool turns by 1.8e-7 rad and moves 2e-5 m per step at
 * 30 m/h, near or below a float's resolution of a unit quaternion (6e-8) and
 * of a latitude (0.4 m).
 *
 * @par Equations (Savage 1998, Titterton & Weston ch. 3 and 11, Groves ch. 5)
 * Step k covers (t_{k-1}, t_k], dt = t_k - t_{k-1}; dtheta_k, dv_k are the
 * increments of w_ib_b and f_b over it.
 *  - Attitude (exact rotation-vector update):
 *    phi_k = dtheta_k + (1/12) dtheta_{k-1} x dtheta_k   (two-sample coning),
 *    zeta_k = (w_ie_l + w_el_l)(t_{k-1/2}) dt,
 *    q_b2l(k) = exp(-zeta_k) * q_b2l(k-1) * exp(phi_k),
 *    exp() the rotation-vector exponential of bn_q_from_rotvec().  It is
 *    evaluated as q_b2l(k) = q_b2l(k-1) * r with the residual
 *    r = r * exp(-C_l2b zeta) * exp(phi) (exact: exp(-zeta) q =
 *    q exp(-C_l2b zeta)), r folded into q_b2l when its vector part exceeds
 *    BN_MECH_FOLD; this keeps small rotations at full precision in float.
 *    The thesis's first-order form (cfg.first_order) instead integrates
 *    w_lb_b = dtheta/dt - C_l2b (w_ie_l + w_el_l):
 *    q += 0.5 q * [0, w_lb_b dt], then normalises.
 *  - Velocity:
 *    dv_rot = a dtheta_k x dv_k + b dtheta_k x (dtheta_k x dv_k)  (rotation,
 *             a = (1-cos th)/th^2 ~ 1/2, b = (1 - sin th/th)/th^2 ~ 1/6,
 *             th = |dtheta_k|; exact for constant rate and body force),
 *    dv_scul = (1/12)(dtheta_{k-1} x dv_k + dv_{k-1} x dtheta_k) (sculling),
 *    dv_f_l = C (dv_k + dv_rot + dv_scul) - 1/2 zeta x C dv_k
 *             - 1/3 zeta x C (dtheta_k x dv_k) + 1/6 zeta x (zeta x C dv_k),
 *    C = C_b2l(k-1): the rotation of l within the step to second order (the
 *    common (I - 0.5 [zeta x]) C (...) leaves a vertical bias at 1 Hz),
 *    v_l(k) = v_l(k-1) + dv_f_l + (g_l - (2 w_ie_l + w_el_l) x v_l) dt,
 *    the last term evaluated at mid-interval (extrapolated from the previous
 *    step), g_l = [0, 0, -g(lat, h)].
 *  - Position (trapezoid rule): h += 0.5 (vU(k-1) + vU(k)) dt,
 *    lat += 0.5 (vN(k-1) + vN(k)) dt / (M + h_mid),
 *    lon += 0.5 (vE(k-1) + vE(k)) dt / ((N + h_mid) cos lat_mid).
 *    Each position sum is compensated (Kahan): in float, 30 m/h at 400 Hz
 *    is 2e-5 m per step, below the resolution of a float latitude (about
 *    0.4 m); the compensation keeps what a plain sum would lose.
 *  - Height hold (cfg.hold_height): h is held at cfg.hold_height_m and vU
 *    at 0 each step, the thesis's pipe-length aiding before a filter exists.
 */
#ifndef BORENAV_BN_MECH_H
#define BORENAV_BN_MECH_H

#include "bn_config.h"
#include "bn_earth.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Configuration of the mechanization. */
typedef struct {
  bn_earth earth;          /**< Earth model (a copy; default WGS84) */
  uint8_t coning;          /**< 1: two-sample coning correction (default 1) */
  uint8_t sculling;        /**< 1: two-sample sculling correction (default 1) */
  uint8_t first_order;     /**< 1: the thesis's first-order quaternion update (default 0) */
  uint8_t hold_height;     /**< 1: hold h at hold_height_m and vU at 0 (default 0) */
  bn_real hold_height_m;   /**< held height (m) when hold_height */
} bn_mech_cfg;

/**
 * The navigation state, the part an aiding filter corrects.
 * Position is stored as a compensated pair: the value is lat_rad + lat_lo
 * (and likewise lon, h); read it with bn_mech_lat() etc. or sum in double.
 */
typedef struct {
  bn_real lat_rad, lon_rad, h_m; /**< geodetic position (rad, rad, m) */
  bn_real lat_lo, lon_lo, h_lo;  /**< compensation terms (same units) */
  bn_real v_l[3];                /**< velocity ENU (m/s) */
  bn_real q_b2l[4];              /**< attitude reference, scalar first */
  /** attitude residual: the vector part e of a unit quaternion
   *  r = [sqrt(1 - |e|^2), e]; the attitude is q_b2l * r.  It carries the
   *  rotation since the last fold at full relative precision; read the
   *  attitude with bn_nav_state_attitude() */
  bn_real q_lo[3];
} bn_nav_state;

/** |e| above which the residual is folded into q_b2l: 0.01, a rotation of
 *  0.02 rad.  Chosen near sqrt(2 rho) for rho = 1.7e-4 rad per step (1 deg/s
 *  at 100 Hz), which balances the rounding of the residual (relative to |e|)
 *  against the rounding of each fold (docs/mechanization.md). */
#define BN_MECH_FOLD BN_R(0.01)

/** A mechanization instance; all state is here (caller-owned). */
typedef struct {
  bn_mech_cfg cfg;
  bn_nav_state x;          /**< current state */
  bn_real dtheta_prev[3];  /**< previous step's angular increment (rad) */
  bn_real dv_prev[3];      /**< previous step's velocity increment (m/s) */
  bn_real dv_l_prev[3];    /**< previous step's change of v_l (m/s), for extrapolation */
  bn_real dlat_prev, dh_prev; /**< previous step's position change (rad, m) */
  bn_real dt_prev;         /**< previous step's dt (s), 0 before the first step */
  uint32_t n_steps;        /**< steps taken since init */
} bn_mech;

/** Defaults: WGS84, coning and sculling on, exact attitude update, no hold. */
bn_mech_cfg bn_mech_cfg_default(void);

/**
 * Set the initial state.  q_b2l is normalised.
 * @return BN_OK; BN_E_ARG for NULL or |lat| >= 90 deg; BN_E_NANINF for a
 *         non-finite state; BN_E_SINGULAR for a zero quaternion.
 */
bn_status bn_mech_init(bn_mech *m, const bn_mech_cfg *cfg, const bn_nav_state *x0);

/**
 * Advance one sample.
 * @return BN_OK; BN_E_ARG for dt <= 0 or NULL; BN_E_NANINF for a non-finite
 *         sample (state unchanged in both cases); BN_E_STATE if the state
 *         became non-finite (it is then restored to its value before).
 *         Finite but absurd samples (dv = 1e300 m/s) are integrated: bound
 *         them before (bn_nav_step's guard does: bn_guard_limit).
 */
bn_status bn_mech_step(bn_mech *m, const bn_sample *s);

/** Build a state from geodetic position (rad, m), ENU velocity and Euler
 *  angles (rad, conventions.md); the compensation terms start at zero. */
void bn_nav_state_set(bn_nav_state *x, bn_real lat_rad, bn_real lon_rad, bn_real h_m,
                      const bn_real v_l[3], bn_real pitch_rad, bn_real roll_rad,
                      bn_real azimuth_rad);

/** The full attitude q_b2l * [sqrt(1 - |q_lo|^2), q_lo], normalised (may alias x->q_b2l
 *  only through bn_nav_state_fold). */
void bn_nav_state_attitude(const bn_nav_state *x, bn_real q_b2l[4]);

/** Fold the attitude residual into q_b2l (q_lo becomes 0); call it before
 *  correcting q_b2l from outside (an aiding filter). */
void bn_nav_state_fold(bn_nav_state *x);

/** Set the position from double values, split into the compensated pairs
 *  (value = hi + lo), so a float build starts where it was told to: a float
 *  latitude alone is off by up to 0.2 m. */
void bn_nav_state_set_position(bn_nav_state *x, double lat_rad, double lon_rad, double h_m);

/** Full-precision position (double, whatever bn_real is). */
double bn_nav_state_lat(const bn_nav_state *x);
double bn_nav_state_lon(const bn_nav_state *x);
double bn_nav_state_h(const bn_nav_state *x);

/** Add a correction to the position with compensation (rad, rad, m). */
void bn_nav_state_add_position(bn_nav_state *x, bn_real dlat_rad, bn_real dlon_rad,
                               bn_real dh_m);

#ifdef __cplusplus
}
#endif
#endif /* BORENAV_BN_MECH_H */
