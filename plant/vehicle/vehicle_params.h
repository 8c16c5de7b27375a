#pragma once
// Parameters of one car, SI units, shared by both host models (longitudinal_model, ode_vehicle).
// Defaults: a front-driven mid-size saloon (1.5 t, 2.2 l petrol engine in a single
// effective gear chosen for 50..130 km/h cruising).
#include <string>
#include <vector>

namespace tte::plant {

inline constexpr double gravity_mps2 = 9.81;

struct torque_point {
    double rpm = 0;         // engine speed, rev/min
    double torque_nm = 0;   // full-throttle torque at that speed
};

enum class driven_axle { front, rear };

struct vehicle_params {
    double mass_kg = 1500;          // whole car, wheels included
    double length_m = 4.5;          // bumper to bumper (the radar gap is bumper to bumper)
    double wheel_radius_m = 0.31;   // rolling radius
    double wheel_mass_kg = 20;      // one wheel with tyre (part of mass_kg)
    double wheel_inertia_kgm2 = 0.9;  // one wheel about its spin axis

    // Engine and driveline: full-throttle torque (linear between points, the first value
    // below the first point, the last up to max_engine_rpm, none above it: fuel cut-off),
    // times the throttle, times one effective gear x final-drive ratio and efficiency.
    std::vector<torque_point> torque_map = {{1000, 150}, {2000, 190}, {3000, 210},
                                            {4000, 215}, {5000, 200}, {6000, 175}};
    double max_engine_rpm = 6500;
    double gear_ratio = 4.0;              // engine revolutions per wheel revolution
    double driveline_efficiency = 0.9;
    driven_axle driven = driven_axle::front;

    // Brakes: brake command 1 = max_brake_torque_nm in total, split equally over the four
    // wheels; enough to lock them on dry asphalt (friction-limited full braking).
    double max_brake_torque_nm = 8000;
    double tyre_road_mu = 0.9;            // dry asphalt

    // Resistances: aerodynamic drag 0.5 rho CdA v^2 and rolling resistance c_rr m g.
    double drag_area_m2 = 0.66;           // Cd 0.30 x frontal area 2.2 m^2
    double air_density_kgpm3 = 1.2;
    double rolling_coefficient = 0.012;

    // Throttle and brake actuators (engine torque build-up, brake pressure): first-order lag.
    double actuator_time_constant_s = 0.1;

    // Chassis geometry for the multibody model; the centre of gravity is midway between
    // the axles, so each wheel carries a quarter of the weight at rest.
    double wheelbase_m = 2.7;
    double track_m = 1.55;
    double cog_height_m = 0.55;
    double suspension_stiffness_npm = 35000;   // per wheel
    double suspension_damping_nspm = 3500;     // per wheel (about 0.35 of critical)
    double tyre_stiffness_npm = 250000;        // per wheel, vertical
    double tyre_damping_nspm = 1500;

    // Every bad value, one message each ("mass_kg must be > 0 (got -3)"); empty if valid.
    std::vector<std::string> check() const;
};

// Full-throttle engine torque at `rpm` from the map (see vehicle_params::torque_map).
double full_throttle_torque(const vehicle_params& p, double rpm);
// Engine speed, rev/min, when the driven wheels turn at `wheel_radps`.
double engine_rpm(const vehicle_params& p, double wheel_radps);
// Tractive force at the road, N, at vehicle speed v (wheels rolling) and throttle u in [0,1].
double drive_force(const vehicle_params& p, double v_mps, double throttle);
// Aerodynamic drag, N, at v (always >= 0; opposes the motion).
double drag_force(const vehicle_params& p, double v_mps);
// Rolling resistance while moving, N.
double rolling_force(const vehicle_params& p);
// Brake force at the road, N, for brake command b in [0,1] (wheels not locked).
double brake_force(const vehicle_params& p, double brake);
// Mass plus the wheels' rotational inertia as translating mass, kg (what longitudinal
// acceleration sees: m + 4 I / r^2).
double effective_mass(const vehicle_params& p);

// Throws std::invalid_argument listing every problem of p.check(), prefixed by `what`.
void require_valid(const std::vector<std::string>& problems, const std::string& what);

} // namespace tte::plant
