// stream_guard.cpp: see stream_guard.h.
#include "stream_guard.h"

#include <cmath>

#include "imu_model.h"

namespace bn {

bn_guard_cfg guard_cfg_from_spec(const imu_spec &spec, double rate_hz, bool increments,
                                 double sw_rps, double sf_mps2, bool spike_filter, bool gap_fill)
{
  const double d2r = 3.14159265358979323846 / 180.0, dt = 1.0 / rate_hz;
  bn_guard_cfg c = bn_guard_cfg_default(static_cast<bn_real>(rate_hz));
  c.inc_nominal = increments ? 1 : 0;
  c.gap_fill = gap_fill ? 1 : 0;
  c.spike_mode = spike_filter ? BN_GUARD_SPIKE_REPLACE : BN_GUARD_SPIKE_FLAG;
  for (int k = 0; k < 2; ++k) {
    const imu_triad_spec &t = k == 0 ? spec.gyro : spec.accel;
    for (int i = 0; i < 3; ++i) {
      const int ch = 3 * k + i;
      c.range[ch] = static_cast<bn_real>(t.range_on ? t.range[i] * (k == 0 ? d2r : imu_model::kG0)
                                                    : 0.0);
      c.lsb[ch] = static_cast<bn_real>(t.quant_on ? t.lsb[i] : 0.0);
      c.noise[ch] = static_cast<bn_real>(k == 0 ? sw_rps : sf_mps2);
      const double rw = t.white_on ? imu_model::rw_si(t, k, i) : 0.0;
      c.stuck_n[ch] = bn_guard_stuck_count(rw * std::sqrt(dt), t.quant_on ? t.lsb[i] : 0.0, 1e-9);
    }
  }
  return c;
}

std::string guard_refusal(int st, double dt_s, const bn_sample &s, const bn_guard_cfg &c)
{
  char b[320];
  const double nom = static_cast<double>(c.dt_nom_s);
  if (st == BN_E_NANINF) return "a NaN or infinite value (sample refused)";
  // a channel beyond its limit (bn_guard_limit): the guard checks the mean
  // rate over the increment's own interval, as here
  const bool gap = dt_s > static_cast<double>(c.gap_ratio) * nom;
  const double own = (gap && c.inc_nominal) ? nom : dt_s;
  for (int i = 0; st == BN_E_RANGE && i < 6; ++i) {
    const double inc = static_cast<double>(i < 3 ? s.dtheta_b[i] : s.dv_b[i - 3]);
    const double lim = static_cast<double>(bn_guard_limit(&c, i));
    if (!(std::fabs(inc / own) <= lim)) {
      static const char *const names[6] = {"gyro x", "gyro y", "gyro z",
                                           "accelerometer x", "accelerometer y", "accelerometer z"};
      std::snprintf(b, sizeof b,
                    "%s reads %.6g %s over its interval, beyond the %.6g %s no sensor of this "
                    "range outputs (%s; sample refused)",
                    names[i], inc / own, i < 3 ? "rad/s" : "m/s^2", lim, i < 3 ? "rad/s" : "m/s^2",
                    c.range[i] > 0 ? "2 x its range" : "the limit of a channel without a range");
      return b;
    }
  }
  if (st == BN_E_ARG) {
    std::snprintf(b, sizeof b, "interval dt = %.9g s is not positive (sample refused)", dt_s);
  } else if (dt_s < nom) {
    std::snprintf(b, sizeof b,
                  "interval dt = %.9g s is shorter than %g nominal intervals of %.9g s: the log's "
                  "clock or --rate is wrong (sample refused)",
                  dt_s, static_cast<double>(c.dt_min_ratio), nom);
  } else {
    std::snprintf(b, sizeof b,
                  "interval dt = %.9g s is longer than %.9g s (%g nominal intervals): too long a "
                  "gap to bridge, the log should be cut there (sample refused)",
                  dt_s, static_cast<double>(c.gap_max_s), static_cast<double>(c.gap_max_s) / nom);
  }
  return b;
}

void print_stream_faults(std::FILE *f, const std::string &name, const bn_guard &g)
{
  if (!g.n_gaps && !g.n_suspects && !g.n_saturated && !g.n_stuck) return;
  std::fprintf(f,
               "%s: sensor stream: %lu gaps (%lu samples lost, bridged%s), %lu spikes %s (%lu "
               "suspects were level changes), %lu samples saturated, %lu stuck-channel episodes "
               "(%lu samples)\n",
               name.c_str(), static_cast<unsigned long>(g.n_gaps),
               static_cast<unsigned long>(g.n_lost), g.cfg.gap_fill ? " and inflated" : " as read",
               static_cast<unsigned long>(g.n_spikes),
               g.cfg.spike_mode == BN_GUARD_SPIKE_REPLACE ? "removed" : "flagged, kept",
               static_cast<unsigned long>(g.n_levels), static_cast<unsigned long>(g.n_saturated),
               static_cast<unsigned long>(g.n_stuck), static_cast<unsigned long>(g.n_stuck_samples));
}

}  // namespace bn
