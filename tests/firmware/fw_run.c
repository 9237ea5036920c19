/*
 * fw_run.c: what a firmware's sampling loop does with borenav, on the short
 * embedded log of fw_log.h (docs/firmware.md walks through it):
 *   - once per IMU sample (400 Hz): bn_nav_step();
 *   - at the filter rate (after each prediction, 10 Hz): bn_nav_aid_height()
 *     with the known height (a pipe tally or a pressure depth in practice),
 *     bn_nav_aid_axial_speed() with the measured-depth rate (0 here: the
 *     tool turns in place) and bn_nav_aid_borehole() (no motion across the
 *     hole; sensor on the spin axis);
 *   - once per output epoch (every 100 samples here): the solution and the
 *     drilling angles (bn_survey_angles_from_dcm);
 *   - at a station (the tool at rest, t = 3 s): bn_checkpoint_save(), a
 *     simulated power loss (the instance overwritten) and
 *     bn_checkpoint_restore().
 * Every call is timed with io->now() when given.  Output lines (fw_fmt.h):
 *   E k status flags lat lon h vE vN vU q0 q1 q2 q3 inc azi gtf sflags
 *        one output epoch; lat, lon (rad) and h (m) are doubles, the rest
 *        bn_real, all as hex bit patterns
 *   N n_samples n_zupt n_zaru n_height n_axial n_borehole n_rejected n_predict
 *   C name calls total min max   instructions (or cycles) per call
 *   X result 0|failures
 */
#include "fw_run.h"

#include <stddef.h>
#include <string.h>

#include "borenav/bn_checkpoint.h"
#include "borenav/bn_math.h"
#include "borenav/bn_nav.h"
#include "borenav/bn_survey.h"
#include "fw_fmt.h"
#include "fw_log.h"

enum { C_STEP, C_STEP_PREDICT, C_STEP_PREDICT_ZUPT, C_AID_HEIGHT, C_AID_AXIAL, C_AID_BOREHOLE,
       C_OUTPUT, C_CKPT_SAVE, C_CKPT_RESTORE, C_N };
static const char *const fw_cost_name[C_N] = {
    "bn_nav_step(plain)", "bn_nav_step(predict)", "bn_nav_step(predict+zupt+zaru)",
    "bn_nav_aid_height", "bn_nav_aid_axial_speed", "bn_nav_aid_borehole",
    "output(solution+survey_angles)", "bn_checkpoint_save",
    "bn_checkpoint_restore"};

typedef struct {
  uint32_t calls, total, min, max;
} fw_cost;

/* the instance and the checkpoint buffer: static, as firmware keeps them
 * (the stack would need 8 kB more) */
static bn_nav fw_nav;
static unsigned char fw_block[BN_CHECKPOINT_SIZE];

static void fw_emit(const fw_io *io, fw_line *l) { io->line(io->ctx, l->b); }

static void fw_add(fw_cost *c, uint32_t d)
{
  if (c->calls == 0 || d < c->min) c->min = d;
  if (d > c->max) c->max = d;
  c->calls++;
  c->total += d;
}

static uint32_t fw_now(const fw_io *io) { return io->now ? io->now(io->ctx) : 0u; }

static void fw_real(fw_line *l, bn_real v)
{
#if BN_REAL_IS_FLOAT
  fw_f32(l, v);
#else
  fw_f64(l, v);
#endif
}

int fw_run(const fw_io *io)
{
  fw_cost cost[C_N];
  bn_nav_cfg cfg;
  bn_nav_state x0;
  bn_survey_tool tool;
  bn_survey_tool_cfg tcfg = bn_survey_tool_cfg_default();
  const bn_real v0[3] = {BN_R(0.0), BN_R(0.0), BN_R(0.0)};
  bn_real x_t[3], y_t[3], a_b[3];
  const double h0 = FW_LOG_H_M;
  fw_line l;
  int fail = 0, k, i;
  uint32_t t0, t1;

  memset(cost, 0, sizeof cost);
  cfg = bn_nav_cfg_default((bn_real)FW_LOG_RATE_HZ);
  cfg.zupt.g_mps2 = bn_earth_gravity(&cfg.mech.earth, (bn_real)FW_LOG_LAT_RAD, (bn_real)h0);
  bn_nav_state_set(&x0, (bn_real)FW_LOG_LAT_RAD, (bn_real)FW_LOG_LON_RAD, (bn_real)h0, v0,
                   (bn_real)FW_LOG_PITCH_RAD, (bn_real)FW_LOG_ROLL_RAD, (bn_real)FW_LOG_AZI_RAD);
  bn_nav_state_set_position(&x0, FW_LOG_LAT_RAD, FW_LOG_LON_RAD, h0);
  if (bn_nav_init(&fw_nav, &cfg, &x0) != BN_OK) fail++;
  if (bn_survey_tool_init(&tool, &tcfg) != BN_OK) fail++;
  for (i = 0; i < 3; ++i) { /* the tool frame's axes in body axes */
    x_t[i] = tool.C_t2b[i][0];
    y_t[i] = tool.C_t2b[i][1];
    a_b[i] = tool.C_t2b[i][2];
  }

  for (k = 0; k < FW_LOG_N; ++k) {
    bn_sample s;
    bn_status st;
    s.dt_s = (bn_real)fw_log[k].dt;
    for (i = 0; i < 3; ++i) {
      s.dtheta_b[i] = (bn_real)fw_log[k].dth[i];
      s.dv_b[i] = (bn_real)fw_log[k].dv[i];
    }
    /* 400 Hz: the whole per-sample path */
    t0 = fw_now(io);
    st = bn_nav_step(&fw_nav, &s);
    t1 = fw_now(io);
    if (st != BN_OK) fail++;
    if (fw_nav.since_predict != 0)
      fw_add(&cost[C_STEP], t1 - t0);
    else
      fw_add(&cost[(fw_nav.flags & BN_NAV_ZUPT_DONE) ? C_STEP_PREDICT_ZUPT : C_STEP_PREDICT], t1 - t0);

    /* filter rate: height aiding right after each prediction */
    if (fw_nav.since_predict == 0) {
      t0 = fw_now(io);
      st = bn_nav_aid_height(&fw_nav, h0, BN_R(0.05));
      t1 = fw_now(io);
      fw_add(&cost[C_AID_HEIGHT], t1 - t0);
      if (st < 0) fail++;
      t0 = fw_now(io);
      st = bn_nav_aid_axial_speed(&fw_nav, a_b, BN_R(0.0), BN_R(0.01));
      t1 = fw_now(io);
      fw_add(&cost[C_AID_AXIAL], t1 - t0);
      if (st < 0) fail++;
      t0 = fw_now(io);
      st = bn_nav_aid_borehole(&fw_nav, x_t, y_t, v0, BN_R(0.01));
      t1 = fw_now(io);
      fw_add(&cost[C_AID_BOREHOLE], t1 - t0);
      if (st < 0) fail++;
    }

    /* output epoch: solution and drilling angles */
    if ((k + 1) % 100 == 0) {
      bn_nav_solution sol;
      bn_real C[3][3];
      bn_survey_angles a;
      bn_status sst;
      t0 = fw_now(io);
      bn_nav_get_solution(&fw_nav, &sol);
      bn_q_to_dcm(sol.q_b2l, C);
      sst = bn_survey_angles_from_dcm(&tool, (const bn_real(*)[3])C, &a);
      t1 = fw_now(io);
      fw_add(&cost[C_OUTPUT], t1 - t0);
      if (sst < 0) fail++;
      fw_clear(&l);
      fw_s(&l, "E ");
      fw_u(&l, (uint32_t)(k + 1));
      fw_s(&l, " ");
      fw_i(&l, (int32_t)sst);
      fw_s(&l, " ");
      fw_u(&l, sol.flags);
      fw_f64(&l, sol.lat_rad);
      fw_f64(&l, sol.lon_rad);
      fw_f64(&l, sol.h_m);
      for (i = 0; i < 3; ++i) fw_real(&l, sol.v_l[i]);
      for (i = 0; i < 4; ++i) fw_real(&l, sol.q_b2l[i]);
      fw_real(&l, a.inc_rad);
      fw_real(&l, a.azi_rad);
      fw_real(&l, a.gtf_rad);
      fw_s(&l, " ");
      fw_u(&l, a.flags);
      fw_emit(io, &l);
    }

    /* a station at rest (t = 3 s): checkpoint, power loss, restore */
    if (k + 1 == 1200) {
      unsigned why = 0;
      t0 = fw_now(io);
      st = bn_checkpoint_save(&fw_nav, fw_block, sizeof fw_block);
      t1 = fw_now(io);
      fw_add(&cost[C_CKPT_SAVE], t1 - t0);
      if (st != BN_OK) fail++;
      memset(&fw_nav, 0xA5, sizeof fw_nav);
      t0 = fw_now(io);
      st = bn_checkpoint_restore(&fw_nav, fw_block, sizeof fw_block, &why);
      t1 = fw_now(io);
      fw_add(&cost[C_CKPT_RESTORE], t1 - t0);
      if (st != BN_OK || why != BN_CKPT_OK) fail++;
    }
  }

  fw_clear(&l);
  fw_s(&l, "N ");
  fw_u(&l, fw_nav.n_samples);
  fw_s(&l, " ");
  fw_u(&l, fw_nav.n_zupt);
  fw_s(&l, " ");
  fw_u(&l, fw_nav.n_zaru);
  fw_s(&l, " ");
  fw_u(&l, fw_nav.n_height);
  fw_s(&l, " ");
  fw_u(&l, fw_nav.n_axial);
  fw_s(&l, " ");
  fw_u(&l, fw_nav.n_borehole);
  fw_s(&l, " ");
  fw_u(&l, fw_nav.n_rejected);
  fw_s(&l, " ");
  fw_u(&l, fw_nav.ekf.n_predict);
  fw_emit(io, &l);
  for (i = 0; i < C_N; ++i) {
    fw_clear(&l);
    fw_s(&l, "C ");
    fw_s(&l, fw_cost_name[i]);
    fw_s(&l, " ");
    fw_u(&l, cost[i].calls);
    fw_s(&l, " ");
    fw_u(&l, cost[i].total);
    fw_s(&l, " ");
    fw_u(&l, cost[i].min);
    fw_s(&l, " ");
    fw_u(&l, cost[i].max);
    fw_emit(io, &l);
  }
  fw_clear(&l);
  fw_s(&l, "X result ");
  fw_u(&l, (uint32_t)fail);
  fw_emit(io, &l);
  return fail;
}
