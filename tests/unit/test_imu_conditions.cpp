// test_imu_conditions.cpp: the conditions schedule (cli/imu_conditions.h):
// piecewise-constant vibration, piecewise-linear temperature and its rate,
// and the refusals with file:line.
#include <cstdio>
#include <string>

#include "check.h"
#include "imu_conditions.h"

static std::string write(const char *name, const char *text)
{
  std::string p = std::string("imu_conditions_") + name + ".csv";
  std::FILE *f = std::fopen(p.c_str(), "wb");
  std::fputs(text, f);
  std::fclose(f);
  return p;
}

int main()
{
  bn_check_verbose = 1;
  // the thesis's vibration test: 2 min still, 2 min at 6/6/20 g p-p, ...;
  // temperature 22 -> 75 deg C in 7 min (7.571 deg C/min), then held
  std::string p = write("good",
                        "# t_s,vib levels (g p-p),temperature\n"
                        "t_s,vib_x_gpp,vib_y_gpp,vib_z_gpp,temp_degc\n"
                        "0,0,0,0,22\n"
                        "120,6,6,20,\n"
                        "240,0,0,0,\n"
                        "420,0,0,0,75\n");
  bn::imu_schedule s;
  std::string err;
  // an empty cell is not a number: the reader refuses it
  check_true("empty cell refused", !s.load(p, err));
  std::printf("   %s\n", err.c_str());
  p = write("good2",
            "t_s,vib_x_gpp,vib_y_gpp,vib_z_gpp,temp_degc\n"
            "0,0,0,0,22\n"
            "120,6,6,20,34.1142857142857\n"
            "240,0,0,0,46.2285714285714\n"
            "420,0,0,0,64.4\n"
            "462,0,0,0,75\n");
  bool ok = s.load(p, err);
  if (!ok) std::printf("   %s\n", err.c_str());
  check_true("schedule loads", ok);
  bn::imu_conditions c = s.at(10, 11);
  check_true("still at 10 s", !c.vibrating);
  check_near("temperature at 10.5 s", c.temp_degC, 22 + 12.1142857142857 / 120 * 10.5, 1e-9, 0);
  check_near("temperature rate (deg C/min)", c.temp_rate_degC_per_min, 12.1142857142857 / 2, 1e-9, 0);
  c = s.at(130, 131);
  check_true("vibrating at 130 s", c.vibrating);
  check_near("vib z level", c.vib_g_pp[2], 20, 0, 0);
  c = s.at(239.5, 240.5);  // midpoint 240: the next segment
  check_true("still from 240 s", !c.vibrating);
  c = s.at(500, 501);
  check_near("after the last row: held", c.temp_degC, 75, 0, 0);
  check_near("after the last row: rate 0", c.temp_rate_degC_per_min, 0, 0, 0);
  c = s.at(440, 441);
  check_near("rate on the last ramp (deg C/min)", c.temp_rate_degC_per_min, 10.6 / 42 * 60, 1e-9, 0);
  c = s.at(130, 131);  // back in time (hint reset)
  check_true("random access works", c.vibrating);
  // only t_s and one level
  p = write("min", "t_s,vib_z_gpp\n0,0\n5,22\n");
  check_true("partial columns load", s.load(p, err));
  c = s.at(6, 7);
  check_true("vibrating on z only", c.vibrating && c.vib_g_pp[0] == 0 && c.vib_g_pp[2] == 22);
  check_near("default temperature 22", c.temp_degC, 22, 0, 0);
  // refusals
  struct bad {
    const char *name, *text, *want;
  } bads[] = {
      {"unknown", "t_s,vib_q_gpp\n0,1\n", "imu_conditions_unknown.csv:1: unknown column 'vib_q_gpp'"},
      {"not", "t_s,vib_x_gpp\n0,1\n0,2\n", "imu_conditions_not.csv:3: t_s = 0 does not increase"},
      {"neg", "t_s,vib_x_gpp\n0,1\n1,-2\n", "imu_conditions_neg.csv:3: vib_x_gpp = -2 is outside the valid range [0, 1000]"},
      {"not_t", "vib_x_gpp\n1\n", "imu_conditions_not_t.csv:1: no t_s column"},
  };
  for (const bad &b : bads) {
    std::string q = write(b.name, b.text);
    bool r = s.load(q, err);
    std::printf("   %s\n", err.c_str());
    check_true(b.name, !r && err.compare(0, std::string(b.want).size(), b.want) == 0);
  }
  return check_failures();
}
