// scenario.h: the simulator's scenario file and its named presets
// (docs/formats.md, "Scenario"; docs/simulator.md).
//
// `key = value` text, '#' comments, blank lines ignored.  Site and geometry
// keys (lat_deg, station, ...) are given once each; drilling settings
// (rop_mph, rpm, ...) take effect for the timeline lines after them;
// timeline lines (hold, rotate, spin, drill) run one after the other.
#ifndef BN_CLI_SCENARIO_H
#define BN_CLI_SCENARIO_H

#include <memory>
#include <string>
#include <vector>

#include "sim_motion.h"

namespace bn {
namespace sim {

struct scenario {
  std::string name;                 // the preset's name or the file's path
  double lat_rad = 0, lon_rad = 0, h_m = 0;  // start point (geodetic, WGS84)
  double rate_hz = 400;             // sensor rate (Hz)
  double log_rate_hz = 0;           // log rate (Hz); 0 = the sensor rate
  vec3 a_b{0, 0, -1}, r_b{0, 1, 0}; // tool axis (downhole) and toolface reference (body)
  bool is_well = false;             // a plan of stations was given
  std::unique_ptr<trajectory> traj; // the built motion (finished)
  double duration_s = 0;            // end of the timeline (s)
};

// Parse a scenario from text.  where: the name used in messages (file path);
// base_dir: directory that `plan = FILE` is relative to.  Returns false with
// err = "where:line: reason".
bool parse_scenario(const std::string &text, const std::string &where,
                    const std::string &base_dir, scenario &sc, std::string &err);

// Read and parse a scenario file.
bool load_scenario(const std::string &path, scenario &sc, std::string &err);

// The named presets: their names and one-line descriptions, and their text
// (a scenario file embedded in the program); nullptr for an unknown name.
struct preset_info {
  const char *name;
  const char *summary;
  const char *text;
};
const std::vector<preset_info> &presets();
const preset_info *find_preset(const std::string &name);

}  // namespace sim
}  // namespace bn
#endif
