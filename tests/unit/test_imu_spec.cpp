// test_imu_spec.cpp: the IMU specification file: built-in specs, parsing,
// the written form read back, and every refusal with its file:line.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "check.h"
#include "imu_spec.h"

static bool refused(const char *label, const std::string &text, const char *want_prefix)
{
  bn::imu_spec s;
  std::string err;
  bool ok = bn::imu_spec_parse(text, "t.imu", s, err);
  bool good = !ok && err.compare(0, std::strlen(want_prefix), want_prefix) == 0;
  std::printf("   %s -> %s\n", label, ok ? "(accepted)" : err.c_str());
  return check_true(label, good);
}

int main()
{
  bn::imu_spec ln, id;
  check_true("builtin ln200", bn::imu_spec_builtin("ln200", ln));
  check_true("builtin ideal", bn::imu_spec_builtin("ideal", id));
  check_true("unknown builtin refused", !bn::imu_spec_builtin("ln201", id));
  // the defaults docs/imu_model.md states
  check_near("ln200 gyro ARW (deg/sqrt(h))", ln.gyro.random_walk[1], 0.07, 0, 0);
  check_near("ln200 accel VRW (m/s/sqrt(h))", ln.accel.random_walk[2], 0.07, 0, 0);
  check_near("ln200 gyro turn-on bias (deg/h)", ln.gyro.bias_sigma[0], 1.0, 0, 0);
  check_near("ln200 accel turn-on bias (ug)", ln.accel.bias_sigma[0], 300.0, 0, 0);
  check_near("ln200 gyro range (deg/s)", ln.gyro.range[2], 1000.0, 0, 0);
  check_near("ln200 accel range (g)", ln.accel.range[2], 40.0, 0, 0);
  check_near("ln200 gyro LSB = 2^-19 rad", ln.gyro.lsb[0], std::ldexp(1.0, -19), 0, 0);
  check_near("ln200 accel LSB = 2^-14 m/s", ln.accel.lsb[0], std::ldexp(1.0, -14), 0, 0);
  check_true("ideal: every term off",
             !id.gyro.bias_on && !id.gyro.white_on && !id.accel.quant_on && !id.drop_on);

  // SI view for the filter: 0.07 deg/sqrt(h) = 0.07 pi/180/60 rad/sqrt(s)
  {
    bn::imu_noise_si n = bn::imu_spec_noise_si(ln);
    check_near("SI ARW (rad/sqrt(s))", n.arw_rad_rts[0], 0.07 * 3.14159265358979323846 / 180 / 60, 1e-20, 1e-15);
    check_near("SI VRW (m/s/sqrt(s))", n.vrw_mps_rts[2], 0.07 / 60, 0, 1e-15);
    check_near("SI accel turn-on bias (m/s^2)", n.ba_turn_on_mps2[1], 300e-6 * 9.80665, 0, 1e-15);
    check_near("SI gyro turn-on bias (rad/s)", n.bg_turn_on_rps[1], 3.14159265358979323846 / 180 / 3600, 0, 1e-15);
    bn::imu_noise_si z = bn::imu_spec_noise_si(id);
    check_near("SI of ideal: ARW 0", z.arw_rad_rts[0], 0, 0, 0);
  }
  // A file: base, switches, per-axis and single values, comments, CRLF.
  {
    const std::string text =
        "# test spec\r\n"
        "base = ln200\n"
        "\n"
        "gyro.arw_dpsh = 0.1, 0.2 ,0.3   # per axis\n"
        "accel.bias_ug = 100\n"
        "gyro.misalign_arcsec = 10\n"
        "board.spike = on\n"
        "board.spike_rate = 1e-4\n"
        "accel.quant = off\r\n"
        "vib.band_hz = 70,130\n";
    bn::imu_spec s;
    std::string err;
    bool ok = bn::imu_spec_parse(text, "t.imu", s, err);
    if (!ok) std::printf("   %s\n", err.c_str());
    check_true("example parses", ok);
    check_near("gyro ARW z", s.gyro.random_walk[2], 0.3, 0, 0);
    check_near("accel bias y (one value for three)", s.accel.bias_sigma[1], 100.0, 0, 0);
    check_near("arcsec -> urad", s.gyro.misalign_sigma_urad[0], 48.4813681109536, 1e-12, 0);
    check_true("spike on", s.spike_on);
    check_true("accel quant off", !s.accel.quant_on);
    check_true("from base: gyro bias on", s.gyro.bias_on);
    check_near("from base: gyro range", s.gyro.range[0], 1000.0, 0, 0);
    check_near("band low", s.vib_band_hz[0], 70.0, 0, 0);
    // written form reads back to the same values
    bn::imu_spec r;
    ok = bn::imu_spec_parse(bn::imu_spec_format(s), "w.imu", r, err);
    if (!ok) std::printf("   %s\n", err.c_str());
    check_true("formatted spec parses", ok);
    check_true("round trip", bn::imu_spec_format(r) == bn::imu_spec_format(s));
    bn::imu_spec l2;
    ok = bn::imu_spec_parse(bn::imu_spec_format(ln), "w.imu", l2, err);
    check_true("ln200 round trip", ok && bn::imu_spec_format(l2) == bn::imu_spec_format(ln));
  }

  // Refusals, each with file:line.
  refused("unknown key", "base = ideal\ngyro.arw = 1\n", "t.imu:2: unknown key 'gyro.arw'");
  refused("repeated key", "gyro.arw_dpsh = 1\n\ngyro.arw_dpsh = 2\n", "t.imu:3: repeated key");
  refused("not a number", "gyro.arw_dpsh = 0.07x\n", "t.imu:1: 'gyro.arw_dpsh': '0.07x'");
  refused("NaN", "gyro.arw_dpsh = nan\n", "t.imu:1: 'gyro.arw_dpsh': 'nan' is not a finite");
  refused("two values for three", "gyro.arw_dpsh = 1,2\n", "t.imu:1: 'gyro.arw_dpsh' takes 3");
  refused("negative sigma", "accel.bias_ug = -3\n", "t.imu:1: 'accel.bias_ug': -3 is out of range");
  refused("zero correlation time", "gyro.instability_tau_s = 0\n", "t.imu:1:");
  refused("rate >= 1", "board.drop_rate = 1\n", "t.imu:1: 'board.drop_rate': 1 is out of range");
  refused("bad switch", "gyro.white = yes\n", "t.imu:1: 'gyro.white' takes on or off");
  refused("base not first", "gyro.white = on\nbase = ln200\n", "t.imu:2: 'base' must come before");
  refused("unknown base", "base = ln100\n", "t.imu:1: unknown base");
  refused("no equals sign", "gyro.white on\n", "t.imu:1: expected `key = value`");
  refused("urad and arcsec", "gyro.misalign_urad = 1\ngyro.misalign_arcsec = 1\n",
          "t.imu:2: 'gyro.misalign_arcsec' and 'gyro.misalign_urad' both given");
  refused("band order", "vib.band_hz = 120,80\n", "t.imu:1: 'vib.band_hz': the low edge");
  refused("empty value", "gyro.arw_dpsh =\n", "t.imu:1: missing value");
  {
    bn::imu_spec s;
    std::string err;
    bool ok = bn::imu_spec_load("/nonexistent/x.imu", s, err);
    std::printf("   %s\n", err.c_str());
    check_true("missing file refused with :0:", !ok && err.find("x.imu:0:") != std::string::npos);
  }
  return check_failures();
}
