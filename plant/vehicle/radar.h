#pragma once
// Forward radar of the host: sees the lead when the bumper-to-bumper gap is within range.
// Without a target it reports gap 0 and relative speed 0 (target 0): consumers must look
// at `target` first, as with a real sensor's "no object" flag.
namespace tte::plant {

struct radar_params {
    double range_m = 100;
};

struct radar_reading {
    bool target = false;
    double gap_m = 0;          // lead rear bumper - host front bumper
    double rel_speed_mps = 0;  // v_lead - v_host (> 0: opening)
};

// A target is seen when gap <= range; a negative gap (the cars overlap: a collision) is
// reported as 0.
radar_reading measure(const radar_params& p, double gap_m, double v_lead_mps, double v_host_mps);

} // namespace tte::plant
