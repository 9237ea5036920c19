// help.cpp: the help topics of help.h.
#include "help.h"

#include <cstring>

namespace bn {

namespace {

struct topic {
  const char *name, *summary, *text;
};

const topic topics[] = {
    {"formats", "the file formats (one per kind of content)",
     "File formats (docs/formats.md has each with an example):\n"
     "  LN-200 text log     one IMU sample per line: wx wy wz fx fy fz (rad/s,\n"
     "                      m/s^2, interval averages); --time-column adds a leading\n"
     "                      t_s, --increments makes them increments (rad, m/s)\n"
     "  trajectory CSV      t_s,lat_deg,lon_deg,h_m,east_m,north_m,up_m,ve_mps,vn_mps,\n"
     "                      vu_mps,pitch_deg,roll_deg,azimuth_deg [+ the filter's\n"
     "                      sigma_* columns, stationary, *_ratio]\n"
     "  survey plan         md_m,inc_deg,azi_deg (other columns ignored)\n"
     "  survey listing      md_m,inc_deg,azi_deg,tvd_m,north_m,east_m,dls_deg30m,vs_m\n"
     "  stationary schedule t_start_s,t_end_s\n"
     "  height profile      t_s,h_m\n"
     "  depth log           t_s,md_m\n"
     "  calibration file    key = value text (borenav calibrate -o, replay --calibration)\n"
     "  scenario, IMU spec  key = value text (borenav simulate)\n"
     "  Allan table         tau_s,m,clusters,adev_wx_dph,...,adev_fz_ug (borenav allan -o)\n"
     "  SVG plots           borenav plot (docs/cli.md, \"SVG conventions\")\n"
     "Rules: CSV with one header line of column names carrying their units\n"
     "(t_s, md_m, inc_deg); '#' lines and blank lines skipped; every cell a\n"
     "finite number, read exactly; columns are found by name and never change\n"
     "meaning (new ones may be appended).  Configuration is 'key = value' text\n"
     "with '#' comments.  A bad line stops the run with 'file:line: reason'\n"
     "(--on-bad-line skip, in replay, allan and calibrate, skips and counts bad\n"
     "log lines instead).\n"
     "Refused everywhere: control bytes, lines over 65535 bytes, NaN/Inf,\n"
     "values beyond physical limits, times that do not increase; CRLF and a\n"
     "missing final newline are fine (docs/formats.md, \"What the readers accept\n"
     "and refuse\").\n"},
    {"exit-codes", "the exit status of every subcommand",
     "Exit status (cli/commands.h, enum exit_code; the same for every subcommand):\n"
     "  0  EXIT_OK     success\n"
     "  1  EXIT_DATA   bad input data: a malformed line of a log, table or\n"
     "                 configuration file ('file:line: reason' on stderr)\n"
     "  2  EXIT_USAGE  bad usage: unknown option, missing or out-of-range value\n"
     "                 (the message gives the valid range)\n"
     "  3  EXIT_IO     I/O error: a file cannot be opened, read or written\n"
     "  4  EXIT_NAV    navigation failure: the core returned an error\n"
     "A run that fails on bad input leaves no output file behind (replay and\n"
     "plot write FILE.part and rename it at the end; survey writes only after\n"
     "the whole plan was read); rows already written to stdout are valid.\n"},
    {"conventions", "frames, angles, units, time",
     "Conventions (docs/conventions.md):\n"
     "  body frame     x right, y forward, z up (the LN-200's case axes)\n"
     "  local level    East-North-Up (ENU), WGS84 ellipsoid\n"
     "  attitude       azimuth: heading of body y from TRUE north toward east,\n"
     "                 [0, 360); pitch about body x, nose up positive; roll about\n"
     "                 body y, right side down positive\n"
     "  drilling       inclination 0 = straight down, 90 = horizontal; borehole\n"
     "                 azimuth from true north; gravity toolface from the high side\n"
     "                 (tool axis a_b and reference r_b are configuration)\n"
     "  specific force an IMU at rest reads f = -gravity (+9.8 m/s^2 on an upward z)\n"
     "  units          SI; angles in files are degrees (_deg), in the library\n"
     "                 radians; lengths m (feet only where asked: --units ft)\n"
     "  time           t_s marks the END of a sample's interval\n"
     "  TVD            positive down; survey north/east are minimum-curvature\n"
     "                 survey coordinates, not the trajectory's tangent plane\n"},
    {"pipes", "'-' for stdin and stdout, composing subcommands",
     "Composing subcommands: every FILE argument may be '-' for stdin, and tables\n"
     "go to stdout unless -o FILE is given (-o - is stdout too); messages go to\n"
     "stderr only, so a pipe carries data alone.  For example\n"
     "  borenav replay - --rate 1 --lat 51.0794278 --lon -114.132858 \\\n"
     "      --height 1106.6 --attitude 2,-1.5,30 < data/sample_1hz.log \\\n"
     "    | borenav plot - --kind angles -o angles.svg\n"
     "  borenav survey --plan data/iscwsa/iscwsa_1.csv | borenav plot - --kind well > well.svg\n"
     "A failed stage exits non-zero (set -o pipefail in the shell to see it).\n"},
    {"progress", "the progress display and --quiet",
     "Progress: long runs (borenav replay) show on stderr, when stderr is a\n"
     "terminal, one line redrawn every 0.25 s: percent of the input read (when it\n"
     "is a regular file, not a pipe), samples done, rate, elapsed time.  Nothing\n"
     "when stderr is a file or a pipe, or with --quiet.  The environment variable\n"
     "BORENAV_PROGRESS=1 shows it anyway (a CI log), BORENAV_PROGRESS=0 never.\n"},
    {"parallel", "many logs at once with xargs -P or GNU parallel",
     "Many logs in parallel: each run is independent (no shared state; the only\n"
     "temporary files are OUT.part beside each output, so names cannot collide),\n"
     "so run one process per log, as many at a time as there are cores:\n"
     "  ls logs/*.log | xargs -P 2 -I{} borenav replay {} --rate 400 \\\n"
     "      --lat 51.0794278 --lon -114.132858 --height 1106.6 \\\n"
     "      --attitude 2,-1.5,30 --quiet -o {}.csv\n"
     "  parallel -j 2 borenav replay {} --rate 400 ... --quiet -o {.}.csv ::: logs/*.log\n"
     "xargs exits 123 when any run failed; each run's messages name its file.\n"},
};

}  // namespace

bool help_topic(const char *name, std::FILE *f)
{
  for (const topic &t : topics)
    if (!std::strcmp(name, t.name)) {
      std::fputs(t.text, f);
      return true;
    }
  return false;
}

void help_topics(std::FILE *f)
{
  for (const topic &t : topics) std::fprintf(f, "  %-12s %s\n", t.name, t.summary);
}

}  // namespace bn
