// stream_guard.h: the host side of the core's sensor-stream guard
// (bn_guard.h, docs/reliability.md "The sensor stream"): its configuration
// from the IMU specification, the reason a sample was refused, and the fault
// summary `borenav replay` prints at the end.
#ifndef BN_CLI_STREAM_GUARD_H
#define BN_CLI_STREAM_GUARD_H

#include <cstdio>
#include <string>

#include "borenav/bn_guard.h"
#include "imu_spec.h"

namespace bn {

// The guard for a log at rate_hz from the IMU specification: the ranges
// (range_on), the LSBs (quant_on), the per-sample noise of each channel's
// mean rate (sw_rps, sf_mps2: the detector's, white noise and quantization)
// for the spike threshold, and the stuck counts from the white noise and
// LSB at a false-alarm probability of 1e-9 per sample (bn_guard_stuck_count).
// increments: the log is in increment form (a gap line's increments cover
// one nominal interval); else rates times dt (they cover the whole gap).
// spike_filter false: spikes flagged and counted, not replaced; gap_fill
// false: gaps flagged, passed as the reader made them.
bn_guard_cfg guard_cfg_from_spec(const imu_spec &spec, double rate_hz, bool increments,
                                 double sw_rps, double sf_mps2, bool spike_filter, bool gap_fill);

// Why bn_guard_step refused sample s (st < 0), for "file:line: reason";
// dt_s is the interval as read (before any conversion to bn_real).
std::string guard_refusal(int st, double dt_s, const bn_sample &s, const bn_guard_cfg &c);

// The fault summary on stderr (one line, or nothing when the stream was
// clean): gaps and lost samples, spikes (and level changes), saturated
// samples, stuck episodes.
void print_stream_faults(std::FILE *f, const std::string &name, const bn_guard &g);

}  // namespace bn
#endif
