#pragma once
// One car's longitudinal motion driven by throttle and brake: what vehicle_pair needs of a
// host model, implemented by longitudinal_model (Eigen, point mass) and ode_vehicle (ODE
// multibody). Plain C++.
namespace tte::plant {

class host_vehicle {
  public:
    virtual ~host_vehicle() = default;
    // Commands for the following steps, clamped to [0, 1] (the actuators' travel); they
    // reach the road through the actuators' first-order lag.
    virtual void set_commands(double throttle, double brake) = 0;
    virtual void step(double dt_s) = 0;
    virtual double position() const = 0;      // centre of gravity, m (x grows forwards)
    // Forward speed of the centre of gravity, m/s. No force drives a car backwards (no
    // reverse gear); the ODE car's body may still rock back a few cm/s right after a stop.
    virtual double speed() const = 0;
    // Mean acceleration over the last step, (v_end - v_start) / dt, m/s^2; 0 before the first.
    virtual double acceleration() const = 0;
};

} // namespace tte::plant
