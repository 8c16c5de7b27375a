#pragma once
// The `measured` kind of validation suite (validation/measured/README.md): a live network on
// this machine against the simulator, run by `ttesim validate`.
//
//  1. the suite's live script builds the network (namespaces, veth, bridge, tc), sends TT
//     frames of every swept size at fixed slots under best-effort floods and captures them;
//  2. the measured delay of each frame = receiver capture time − the sender's stamp in the
//     frame (traces::extract_send_delays);
//  3. the equivalent scenario is simulated with the sender's software_latency base 0, the
//     base is calibrated from the measured mean at ONE size, and the scenario is simulated
//     again with that base;
//  4. per size: measured mean and p99, simulated mean and p99; the slope of both mean
//     curves (least squares); checks: slopes within `slope_tolerance`, means within
//     `mean_tolerance` for every size above the calibration size;
//  5. figures (traces/plot): delay against size (measured, simulated, analytical) and one
//     delay histogram per VL (size), linked from the report.
// Where the machine cannot run the live network (not root, no ip netns, no tbf/htb), the suite
// is skipped with the reason and counts as neither passed nor failed.
#include <iosfwd>
#include <string>

namespace tte::app {

enum class suite_status { passed, failed, skipped };

struct measured_outcome {
    suite_status status = suite_status::failed;
    std::string markdown;   // the report section, figures linked relative to the report
};

// True when DIR/suite.yaml says `kind: measured`.
bool is_measured_suite(const std::string& dir);

// Reads DIR/suite.yaml only: throws std::invalid_argument as run_measured_suite would.
void check_measured_suite(const std::string& dir);

// Throws std::invalid_argument ("suite.yaml:LINE:COL: ...") for a bad suite file. `out` is
// the report directory; the suite writes under out/<name>/. `self` is the ttesim executable
// (its folder holds the live tools).
measured_outcome run_measured_suite(const std::string& name, const std::string& dir, const std::string& out,
                                    const std::string& self, std::ostream& console);

} // namespace tte::app
