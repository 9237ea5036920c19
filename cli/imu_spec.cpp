// imu_spec.cpp: see imu_spec.h; the defaults' sources are in docs/imu_model.md.
#include "imu_spec.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <vector>

#include "input_check.h"
#include "table_io.h"

namespace bn {

namespace {

void set3(double *a, double x, double y, double z)
{
  a[0] = x;
  a[1] = y;
  a[2] = z;
}

void set3(double *a, double v) { set3(a, v, v, v); }

// One key of the file.  kind: 's' switch, 'v' per-axis triple, 'n' number;
// scale converts the file's unit to the struct's (arcsec -> urad only).
struct key_def {
  std::string key;
  char kind;
  bool *sw;
  double *v;
  int n;         // values (1 or 3; 2 for the band)
  double scale;  // file value * scale = stored value
  double lo;     // stored value must be >= lo (or > lo when lo_open)
  bool lo_open;
  double hi;     // and < hi (HUGE_VAL: no upper bound)
};

std::vector<key_def> keys_of(imu_spec &s)
{
  std::vector<key_def> k;
  const double inf = HUGE_VAL;
  auto triad = [&, inf](const std::string &p, imu_triad_spec &t, const char *bias_unit,
                   const char *rw_key, const char *lsb_key, const char *range_key) {
    const std::string bu = bias_unit;
    k.push_back({p + ".bias", 's', &t.bias_on, nullptr, 0, 1, 0, false, inf});
    k.push_back({p + ".bias_" + bu, 'v', nullptr, t.bias_sigma, 3, 1, 0, false, inf});
    k.push_back({p + ".instability", 's', &t.instability_on, nullptr, 0, 1, 0, false, inf});
    k.push_back({p + ".instability_" + bu, 'v', nullptr, t.instability_sigma, 3, 1, 0, false, inf});
    k.push_back({p + ".instability_tau_s", 'v', nullptr, t.instability_tau_s, 3, 1, 0, true, inf});
    k.push_back({p + ".white", 's', &t.white_on, nullptr, 0, 1, 0, false, inf});
    k.push_back({p + "." + rw_key, 'v', nullptr, t.random_walk, 3, 1, 0, false, inf});
    k.push_back({p + ".scale", 's', &t.scale_on, nullptr, 0, 1, 0, false, inf});
    k.push_back({p + ".scale_ppm", 'v', nullptr, t.scale_sigma_ppm, 3, 1, 0, false, inf});
    k.push_back({p + ".misalign", 's', &t.misalign_on, nullptr, 0, 1, 0, false, inf});
    k.push_back({p + ".misalign_urad", 'v', nullptr, t.misalign_sigma_urad, 3, 1, 0, false, inf});
    // 1 arcsec = pi/648000 rad = 4.84813681109536 urad
    k.push_back({p + ".misalign_arcsec", 'v', nullptr, t.misalign_sigma_urad, 3,
                 4.84813681109536, 0, false, inf});
    k.push_back({p + ".quant", 's', &t.quant_on, nullptr, 0, 1, 0, false, inf});
    k.push_back({p + "." + lsb_key, 'v', nullptr, t.lsb, 3, 1, 0, true, inf});
    k.push_back({p + ".range", 's', &t.range_on, nullptr, 0, 1, 0, false, inf});
    k.push_back({p + "." + range_key, 'v', nullptr, t.range, 3, 1, 0, true, inf});
    k.push_back({p + ".vib", 's', &t.vib_on, nullptr, 0, 1, 0, false, inf});
    k.push_back({p + ".vib_gain", 'v', nullptr, t.vib_gain, 3, 1, 1, false, inf});
    k.push_back({p + ".vib_gain_ref_gpp", 'v', nullptr, t.vib_gain_ref_g_pp, 3, 1, 0, true, inf});
    k.push_back({p + ".vib_shift_" + bu, 'v', nullptr, t.vib_shift_sigma, 3, 1, 0, false, inf});
    k.push_back({p + ".vib_shift_ref_gpp", 'v', nullptr, t.vib_shift_ref_g_pp, 3, 1, 0, true, inf});
    k.push_back({p + ".temp", 's', &t.temp_on, nullptr, 0, 1, 0, false, inf});
    k.push_back({p + ".temp_bias_" + bu + "_per_degc_per_min", 'v', nullptr,
                 t.temp_bias_per_degC_per_min, 3, 1, -inf, false, inf});
    k.push_back({p + ".temp_noise_per_degc", 'v', nullptr, t.temp_noise_per_degC, 3, 1, 0,
                 false, inf});
    k.push_back({p + ".temp_ref_degc", 'n', nullptr, &t.temp_ref_degC, 1, 1, -273.15, false, inf});
  };
  triad("gyro", s.gyro, "dph", "arw_dpsh", "lsb_rad", "range_dps");
  triad("accel", s.accel, "ug", "vrw_mpsph", "lsb_mps", "range_g");
  k.push_back({"board.drop", 's', &s.drop_on, nullptr, 0, 1, 0, false, inf});
  k.push_back({"board.drop_rate", 'n', nullptr, &s.drop_rate, 1, 1, 0, false, 1});
  k.push_back({"board.spike", 's', &s.spike_on, nullptr, 0, 1, 0, false, inf});
  k.push_back({"board.spike_rate", 'n', nullptr, &s.spike_rate, 1, 1, 0, false, 1});
  k.push_back({"board.spike_gyro_dps", 'n', nullptr, &s.spike_gyro_dps, 1, 1, 0, false, inf});
  k.push_back({"board.spike_accel_mps2", 'n', nullptr, &s.spike_accel_mps2, 1, 1, 0, false, inf});
  k.push_back({"board.stuck", 's', &s.stuck_on, nullptr, 0, 1, 0, false, inf});
  k.push_back({"board.stuck_rate", 'n', nullptr, &s.stuck_rate, 1, 1, 0, false, 1});
  k.push_back({"board.stuck_samples", 'n', nullptr, &s.stuck_samples, 1, 1, 1, false, 1e9});
  k.push_back({"vib.band_hz", 'v', nullptr, s.vib_band_hz, 2, 1, 0, true, inf});
  return k;
}

std::string trimmed(const std::string &x)
{
  std::size_t b = x.find_first_not_of(" \t\r"), e = x.find_last_not_of(" \t\r");
  return b == std::string::npos ? std::string() : x.substr(b, e - b + 1);
}

}  // namespace

bool imu_spec_builtin(const std::string &name, imu_spec &spec)
{
  if (name == "ideal") {
    spec = imu_spec();
    return true;
  }
  if (name != "ln200") return false;
  imu_spec s;
  s.name = "ln200";
  // Every number below and its source: docs/imu_model.md, "Defaults".
  imu_triad_spec &g = s.gyro;
  g.bias_on = true;
  set3(g.bias_sigma, 1.0);                 // deg/h
  g.instability_on = true;
  set3(g.instability_sigma, 0.1);          // deg/h
  set3(g.instability_tau_s, 300.0);
  g.white_on = true;
  set3(g.random_walk, 0.07);               // deg/sqrt(h)
  g.scale_on = true;
  set3(g.scale_sigma_ppm, 100.0);
  g.misalign_on = true;
  set3(g.misalign_sigma_urad, 50.0);
  g.quant_on = true;
  set3(g.lsb, 1.0 / 524288.0);             // 2^-19 rad
  g.range_on = true;
  set3(g.range, 1000.0);                   // deg/s
  g.vib_on = true;
  set3(g.vib_gain, 800.0, 800.0, 200.0);
  set3(g.vib_gain_ref_g_pp, 4.0, 4.0, 22.0);
  set3(g.vib_shift_sigma, 40.0);           // deg/h
  set3(g.vib_shift_ref_g_pp, 20.0, 20.0, 40.0);
  g.temp_on = true;
  set3(g.temp_bias_per_degC_per_min, 0.0);
  set3(g.temp_noise_per_degC, 0.01);
  imu_triad_spec &a = s.accel;
  a.bias_on = true;
  set3(a.bias_sigma, 300.0);               // ug
  a.instability_on = true;
  set3(a.instability_sigma, 50.0);         // ug
  set3(a.instability_tau_s, 600.0);
  a.white_on = true;
  set3(a.random_walk, 0.07);               // m/s/sqrt(h)
  a.scale_on = true;
  set3(a.scale_sigma_ppm, 500.0);
  a.misalign_on = true;
  set3(a.misalign_sigma_urad, 50.0);
  a.quant_on = true;
  set3(a.lsb, 1.0 / 16384.0);              // 2^-14 m/s
  a.range_on = true;
  set3(a.range, 40.0);                     // g0
  a.vib_on = true;
  set3(a.vib_gain, 100.0, 100.0, 210.0);
  set3(a.vib_gain_ref_g_pp, 4.0, 4.0, 22.0);
  set3(a.vib_shift_sigma, 0.0);
  set3(a.vib_shift_ref_g_pp, 20.0, 20.0, 40.0);
  a.temp_on = true;
  set3(a.temp_bias_per_degC_per_min, 100.0);  // ug per (deg C/min)
  set3(a.temp_noise_per_degC, 0.0);
  spec = s;
  return true;
}

bool imu_spec_parse(const std::string &text, const std::string &name, imu_spec &spec,
                    std::string &err)
{
  imu_spec s;
  std::vector<key_def> keys = keys_of(s);
  std::set<std::string> seen;
  std::istringstream in(text);
  std::string line;
  long ln = 0;
  bool any_key = false;
  auto fail = [&](const std::string &why) {
    err = name + ":" + std::to_string(ln) + ": " + why;
    return false;
  };
  if (!check_config_text(text, name, err)) return false;
  while (std::getline(in, line)) {
    ++ln;
    std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    line = trimmed(line);
    if (line.empty()) continue;
    std::size_t eq = line.find('=');
    if (eq == std::string::npos) return fail("expected `key = value`");
    std::string key = trimmed(line.substr(0, eq)), val = trimmed(line.substr(eq + 1));
    if (key.empty()) return fail("missing key before '='");
    if (val.empty()) return fail("missing value for '" + key + "'");
    if (!seen.insert(key).second) return fail("repeated key '" + key + "'");
    {
      // the urad and arcsec forms set the same value: one of them only
      std::size_t u = key.rfind(".misalign_");
      if (u != std::string::npos) {
        std::string other = key.substr(0, u) +
                            (key.compare(u, std::string::npos, ".misalign_urad") == 0
                                 ? ".misalign_arcsec"
                                 : ".misalign_urad");
        if (seen.count(other)) return fail("'" + key + "' and '" + other + "' both given");
      }
    }
    if (key == "base") {
      if (any_key) return fail("'base' must come before every other key");
      imu_spec b;
      if (!imu_spec_builtin(val, b)) return fail("unknown base '" + val + "' (ln200 or ideal)");
      s = b;
      keys = keys_of(s);
      any_key = true;
      continue;
    }
    any_key = true;
    const key_def *kd = nullptr;
    for (const key_def &d : keys)
      if (d.key == key) kd = &d;
    if (!kd)
      return fail("unknown key '" + key + "' (the keys: docs/formats.md, or `borenav simulate "
                  "--imu ln200 --print-imu`)");
    if (kd->kind == 's') {
      if (val == "on") *kd->sw = true;
      else if (val == "off") *kd->sw = false;
      else return fail("'" + key + "' takes on or off, not '" + val + "'");
      continue;
    }
    std::vector<double> nums;
    std::size_t p = 0;
    while (true) {
      std::size_t c = val.find(',', p);
      std::string cell = trimmed(val.substr(p, c == std::string::npos ? std::string::npos : c - p));
      double x;
      if (!parse_double(cell.data(), cell.data() + cell.size(), x))
        return fail("'" + key + "': '" + cell + "' is not a finite number");
      nums.push_back(x);
      if (c == std::string::npos) break;
      p = c + 1;
    }
    const int n = kd->n;
    if (n == 3 && nums.size() == 1) nums.assign(3, nums[0]);
    if (static_cast<int>(nums.size()) != n)
      return fail("'" + key + "' takes " + std::to_string(n) + " value" + (n > 1 ? "s" : "") +
                  (n == 3 ? " (x,y,z) or one for all axes" : "") + ", got " +
                  std::to_string(nums.size()));
    for (double x : nums) {
      double v = x * kd->scale;
      bool bad_lo = kd->lo_open ? !(v > kd->lo) : !(v >= kd->lo);
      bool bad_hi = !(v < kd->hi);
      if (bad_lo || bad_hi) {
        std::ostringstream m;
        m << "'" << key << "': " << x << " is out of range (must be "
          << (kd->lo_open ? "> " : ">= ") << kd->lo / kd->scale;
        if (std::isfinite(kd->hi)) m << " and < " << kd->hi;
        m << ")";
        return fail(m.str());
      }
    }
    for (int i = 0; i < n; ++i) kd->v[i] = nums[static_cast<std::size_t>(i)] * kd->scale;
    if (key == "vib.band_hz" && !(s.vib_band_hz[0] < s.vib_band_hz[1]))
      return fail("'vib.band_hz': the low edge must be below the high edge");
  }
  if (!any_key) {
    ln = 0;
    return fail("no keys (an empty specification; --imu ideal is the error-free IMU)");
  }
  s.name = name;
  spec = s;
  return true;
}

bool imu_spec_load(const std::string &name_or_path, imu_spec &spec, std::string &err)
{
  if (imu_spec_builtin(name_or_path, spec)) return true;
  std::string text;
  if (!read_config_file(name_or_path, text, err)) {
    if (err.find("cannot open") != std::string::npos)
      err = name_or_path + ":0: cannot open (not ideal, ln200 or a readable file)";
    return false;
  }
  return imu_spec_parse(text, name_or_path, spec, err);
}

imu_noise_si imu_spec_noise_si(const imu_spec &spec)
{
  const double d2r = 3.14159265358979323846 / 180.0, dph = d2r / 3600.0, ug = 1e-6 * 9.80665;
  imu_noise_si n{};
  const imu_triad_spec &g = spec.gyro, &a = spec.accel;
  for (int i = 0; i < 3; ++i) {
    n.arw_rad_rts[i] = g.white_on ? g.random_walk[i] * d2r / 60.0 : 0.0;
    n.vrw_mps_rts[i] = a.white_on ? a.random_walk[i] / 60.0 : 0.0;
    n.bg_turn_on_rps[i] = g.bias_on ? g.bias_sigma[i] * dph : 0.0;
    n.ba_turn_on_mps2[i] = a.bias_on ? a.bias_sigma[i] * ug : 0.0;
    n.bg_sigma_rps[i] = g.instability_on ? g.instability_sigma[i] * dph : 0.0;
    n.bg_tau_s[i] = g.instability_tau_s[i];
    n.ba_sigma_mps2[i] = a.instability_on ? a.instability_sigma[i] * ug : 0.0;
    n.ba_tau_s[i] = a.instability_tau_s[i];
    n.sg_sigma[i] = g.scale_on ? g.scale_sigma_ppm[i] * 1e-6 : 0.0;
    n.sa_sigma[i] = a.scale_on ? a.scale_sigma_ppm[i] * 1e-6 : 0.0;
  }
  return n;
}

std::string imu_spec_format(const imu_spec &spec)
{
  imu_spec s = spec;
  std::vector<key_def> keys = keys_of(s);
  std::string out = "# IMU specification (docs/formats.md); written by borenav\n";
  char buf[128];
  for (const key_def &d : keys) {
    if (d.key.size() > 16 && d.key.compare(d.key.size() - 16, 16, ".misalign_arcsec") == 0)
      continue;  // urad form written instead
    if (d.kind != 's') {
      // A value outside the key's range can only be a zero of the built-in
      // ideal spec (a tau, LSB or range of a term that is off): the parser
      // would refuse it, and leaving the key out reads back the same zero.
      bool valid = true;
      for (int i = 0; i < d.n; ++i)
        if (d.lo_open ? !(d.v[i] > d.lo) : !(d.v[i] >= d.lo)) valid = false;
      if (!valid) continue;
    }
    out += d.key + " = ";
    if (d.kind == 's') {
      out += *d.sw ? "on" : "off";
    } else {
      for (int i = 0; i < d.n; ++i) {
        // the shortest of %.15g / %.16g / %.17g that reads back exactly
        const double x = d.v[i] / d.scale;
        for (int prec = 15; prec <= 17; ++prec) {
          std::snprintf(buf, sizeof buf, "%.*g", prec, x);
          if (std::strtod(buf, nullptr) == x) break;
        }
        if (i) out += ",";
        out += buf;
      }
    }
    out += "\n";
  }
  return out;
}

void imu_spec_log_limits(const imu_spec &spec, const std::string &name, ln200_options &lo)
{
  const double d2r = 3.14159265358979323846 / 180.0, g0 = 9.80665;
  auto top = [](const imu_triad_spec &t) {
    return t.range_on ? std::fmax(t.range[0], std::fmax(t.range[1], t.range[2])) : 0.0;
  };
  const double rg = top(spec.gyro), ra = top(spec.accel);
  lo.max_rate_rps = rg > 0.0 ? kLogLimitMargin * rg * d2r +
                                   (spec.spike_on ? spec.spike_gyro_dps * d2r : 0.0)
                             : 0.0;
  lo.max_accel_mps2 = ra > 0.0 ? kLogLimitMargin * ra * g0 +
                                     (spec.spike_on ? spec.spike_accel_mps2 : 0.0)
                               : 0.0;
  char note[200];
  std::snprintf(note, sizeof note, "%g x the --imu %s range of %g deg/s, %g g%s", kLogLimitMargin,
                name.c_str(), rg, ra, spec.spike_on ? ", plus its spike amplitude" : "");
  lo.limit_note = note;
}

bool imu_spec_set_log_limits(const std::string &name_or_path, ln200_options &lo, std::string &err)
{
  imu_spec spec;
  if (!imu_spec_load(name_or_path, spec, err)) return false;
  imu_spec_log_limits(spec, name_or_path, lo);
  return true;
}

}  // namespace bn
