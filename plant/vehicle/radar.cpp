#include "plant/vehicle/radar.h"

namespace tte::plant {

radar_reading measure(const radar_params& p, double gap_m, double v_lead_mps, double v_host_mps) {
    if (!(gap_m <= p.range_m)) return {};
    return {true, gap_m > 0 ? gap_m : 0, v_lead_mps - v_host_mps};
}

} // namespace tte::plant
