#pragma once
// Multibody vehicle on the Open Dynamics Engine: a chassis box and four wheels, each on a
// hinge2 joint (steering locked, suspension spring-damper along the vertical axis, free
// spin), on a flat ground plane with Coulomb friction mu (friction pyramid scaled by the
// normal force, so load transfer matters). Front (or rear) wheels are driven by the engine
// torque of vehicle_params through the driveline, split equally (open differential); the
// brakes are joint motors holding each wheel's spin relative to the chassis with at most a
// quarter of the brake torque, so they can lock a wheel but never spin it backwards. Drag and
// rolling resistance act on the chassis against its velocity and never reverse it.
//
// The car starts at rest on its springs (suspension and tyres at their static deflection,
// computed from the weight) with every body moving at v0 and the wheels rolling, so there
// is no start-up transient. Deterministic: ODE's constraint reordering draws from a stream
// each vehicle keeps to itself (seeded from ode_options::seed).
//
// Not thread-safe: use every ode_vehicle from one thread (ODE's global state).
#include <array>
#include <cstdint>

#include "plant/vehicle/host_vehicle.h"
#include "plant/vehicle/vehicle_params.h"

struct dxWorld;
struct dxSpace;
struct dxBody;
struct dxGeom;
struct dxJoint;
struct dxJointGroup;

namespace tte::plant {

struct ode_options {
    // dWorldQuickStep iterations per internal step, and its over-relaxation factor. The
    // projected Gauss-Seidel solver is not run to convergence: what is left of the
    // constraint error is corrected in the next steps, and in a car cruising on a plane the
    // constraint forces change slowly. Plain Gauss-Seidel (1.0) is far better here than
    // ODE's default 1.3, which made the car yaw away (0.26 rad in 20 s at 4 iterations).
    // With 3 iterations and 1.0 the speed after 100 s of a throttle step is within 1e-5
    // of the 20-iteration result; see plant/README.md for the cost.
    int iterations = 3;
    double over_relaxation = 1.0;
    int substeps = 1;            // internal steps per step() call
    std::uint32_t seed = 1;      // constraint reordering stream
};

class ode_vehicle : public host_vehicle {
  public:
    // Throws std::invalid_argument listing every bad parameter, option or initial value.
    ode_vehicle(const vehicle_params& p, double x0_m, double v0_mps, const ode_options& o = {});
    ~ode_vehicle() override;
    ode_vehicle(const ode_vehicle&) = delete;
    ode_vehicle& operator=(const ode_vehicle&) = delete;

    void set_commands(double throttle, double brake) override;
    // Throws std::runtime_error if the simulation diverged (non-finite state).
    void step(double dt_s) override;
    double position() const override;   // chassis centre of gravity, x
    double speed() const override;      // chassis velocity, x
    double acceleration() const override { return accel_; }

    // Diagnostics.
    double chassis_height() const;      // centre of gravity above ground, m
    double pitch() const;               // rad, nose down positive
    double yaw() const;                 // rad, heading left of +x positive
    double lateral_speed() const;       // chassis velocity, y
    double wheel_spin(int wheel) const; // rad/s, forward positive; 0,1 front left/right, 2,3 rear
    double engine_speed_rpm() const;
    double throttle_actuator() const { return ut_; }
    double brake_actuator() const { return ub_; }

  private:
    void set_internal_step(double h);
    void substep(double h);

    vehicle_params p_;
    ode_options o_;
    dxWorld* world_ = nullptr;
    dxSpace* space_ = nullptr;   // owns the geoms (never collided as a space)
    dxGeom* ground_ = nullptr;
    dxJointGroup* contacts_ = nullptr;
    dxBody* chassis_ = nullptr;
    std::array<dxBody*, 4> wheels_{};
    std::array<dxGeom*, 4> wheel_geoms_{};
    std::array<dxJoint*, 4> suspensions_{};
    std::array<int, 2> driven_{};
    double h_ = 0;               // internal step the ERP/CFM values were computed for
    double tyre_erp_ = 0, tyre_cfm_ = 0;
    double brake_set_ = -1;      // brake motor torque last given to the joints
    unsigned long rand_state_ = 0;
    double throttle_cmd_ = 0, brake_cmd_ = 0, ut_ = 0, ub_ = 0;
    double accel_ = 0;
};

} // namespace tte::plant
