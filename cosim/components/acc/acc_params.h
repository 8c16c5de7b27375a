#pragma once
// Parameters of the adaptive cruise controller of paper §5.2 (Fig. 8): a two-level design
// after Rajamani, "Vehicle Dynamics and Control", ch. 5 (upper level: desired acceleration
// from speed or constant time-gap spacing control) and ch. 6 (lower level: throttle or
// brake from an inverse model of the engine and driveline). SI units. The controller's
// vehicle model is its own copy (software does not link the plant); the defaults equal the
// plant's default car (plant/vehicle/vehicle_params.h).
#include <string>
#include <vector>

namespace tte::components {

struct engine_point {
    double rpm = 0;
    double torque_nm = 0;   // full-throttle torque
};

// The lower level's nominal vehicle: what it believes it drives.
struct nominal_vehicle {
    double mass_kg = 1500;
    double rotating_mass_kg = 40;   // four wheels' inertia as translating mass, 4 I / r^2
    double wheel_radius_m = 0.31;
    double gear_ratio = 4.0;
    double driveline_efficiency = 0.9;
    std::vector<engine_point> torque_map = {{1000, 150}, {2000, 190}, {3000, 210},
                                            {4000, 215}, {5000, 200}, {6000, 175}};
    double drag_area_m2 = 0.66;
    double air_density_kgpm3 = 1.2;
    double rolling_coefficient = 0.012;
};

struct acc_params {
    // Driver settings (defaults; the upper controller takes the current ones as inputs).
    double set_speed_mps = 80 / 3.6;
    double time_gap_s = 1.5;        // within ISO 15622's 0.8 s minimum .. usual 1..2 s settings
    double standstill_gap_m = 5;    // desired gap = standstill_gap + time_gap * v_host

    // Upper level. Speed control a = speed_gain (v_set - v); spacing control
    // a = gap_gain (gap - desired gap) + range_rate_gain (v_lead - v_host). With
    // range_rate_gain = 1 / time_gap the spacing error decays as e^{-lambda t}, lambda =
    // gap_gain * time_gap (Rajamani's constant time-gap law), here 0.3 1/s.
    double speed_gain = 0.3;        // 1/s
    double gap_gain = 0.2;          // 1/s^2
    double range_rate_gain = 1 / 1.5;   // 1/s
    // Comfort and ISO 15622 limits: at most 2 m/s^2 up; down 3.5 m/s^2 (ISO's limit above
    // 20 m/s; harder braking is left to the driver or an emergency system).
    double max_accel_mps2 = 2.0;
    double min_accel_mps2 = -3.5;

    // Lower level.
    nominal_vehicle vehicle;
    // Brake command per newton of braking force wanted at the road: r / (full brake torque).
    double brake_gain_per_n = 0.31 / 8000;
    // Throttle <-> brake switching: brake only once the wanted force is below
    // -hysteresis * m (coasting covers small decelerations), throttle again only above
    // +hysteresis * m, so that a wanted force near zero does not chatter between pedals.
    double hysteresis_mps2 = 0.1;
    // Optional correction with the measured acceleration: a_cmd = a_des + gain (a_des - a_meas).
    double accel_feedback_gain = 0;

    // Every bad value, one message each ("time_gap_s must be > 0 (got 0)"); empty if valid.
    std::vector<std::string> check() const;
};

} // namespace tte::components
