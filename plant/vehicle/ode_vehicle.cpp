#include "plant/vehicle/ode_vehicle.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <string>

#include <ode/ode.h>
#if defined(__SSE__)
#include <xmmintrin.h>
#endif

static_assert(sizeof(dReal) == sizeof(double), "ttesim needs ODE in double precision (dDOUBLE)");

namespace tte::plant {

namespace {

// dInitODE2 once for all vehicles alive, dCloseODE when the last one goes.
std::mutex library_mutex;
int library_users = 0;

void acquire_library() {
    std::lock_guard<std::mutex> lock(library_mutex);
    if (library_users == 0) {
        if (!dInitODE2(0)) throw std::runtime_error("ode_vehicle: dInitODE2 failed");
        if (!dCheckConfiguration("ODE_double_precision")) {
            dCloseODE();
            throw std::runtime_error("ode_vehicle: the ODE library is not built in double precision");
        }
    }
    ++library_users;
    dAllocateODEDataForThread(dAllocateMaskAll);
}

void release_library() {
    std::lock_guard<std::mutex> lock(library_mutex);
    if (--library_users == 0) dCloseODE();
}

// Flush-to-zero and denormals-are-zero while ODE runs: its unconverged Gauss-Seidel
// residuals decay into the subnormal range, where x86 arithmetic is very slow (measured:
// 5.3 us per step without, 3.8 us with). The caller's mode is restored afterwards, so the
// rest of the program keeps IEEE arithmetic. Deterministic either way.
class flush_denormals {
  public:
#if defined(__SSE__)
    flush_denormals() : saved_(_mm_getcsr()) { _mm_setcsr(saved_ | 0x8040); }   // FTZ | DAZ
    ~flush_denormals() { _mm_setcsr(saved_); }

  private:
    unsigned int saved_;
#endif
};

// A spring k and damper c as the constraint softness ODE integrates implicitly with step h
// (ODE user guide, "How To Use ERP and CFM"): at rest the constraint force is exactly k x.
double spring_erp(double h, double k, double c) { return h * k / (h * k + c); }
double spring_cfm(double h, double k, double c) { return 1 / (h * k + c); }

} // namespace

ode_vehicle::ode_vehicle(const vehicle_params& p, double x0_m, double v0_mps, const ode_options& o) : p_(p), o_(o) {
    auto problems = p.check();
    if (!std::isfinite(x0_m)) problems.push_back("initial position must be finite");
    if (!(std::isfinite(v0_mps) && v0_mps >= 0)) problems.push_back("initial speed must be >= 0");
    if (o.iterations < 1) problems.push_back("ode iterations must be >= 1");
    if (o.substeps < 1) problems.push_back("ode substeps must be >= 1");
    if (!(o.over_relaxation > 0 && o.over_relaxation < 2)) problems.push_back("ode over_relaxation must be in (0, 2)");
    require_valid(problems, "ode_vehicle");
    acquire_library();

    world_ = dWorldCreate();
    dWorldSetGravity(world_, 0, 0, -gravity_mps2);
    dWorldSetQuickStepNumIterations(world_, o_.iterations);
    dWorldSetAutoDisableFlag(world_, 0);
    dWorldSetQuickStepW(world_, o_.over_relaxation);
    space_ = dSimpleSpaceCreate(nullptr);
    dSpaceSetCleanup(space_, 1);
    ground_ = dCreatePlane(space_, 0, 0, 1, 0);
    contacts_ = dJointGroupCreate(0);
    rand_state_ = o_.seed;

    const double r = p_.wheel_radius_m;
    const double wheel_load = p_.mass_kg * gravity_mps2 / 4;   // CoG midway between the axles
    const double sprung = p_.mass_kg - 4 * p_.wheel_mass_kg;
    const double tyre_deflection = wheel_load / p_.tyre_stiffness_npm;
    const double spring_deflection = sprung * gravity_mps2 / 4 / p_.suspension_stiffness_npm;
    const double wheel_z = r - tyre_deflection;

    chassis_ = dBodyCreate(world_);
    dMass m;
    dMassSetBoxTotal(&m, sprung, p_.length_m, p_.track_m + 0.25, 1.2);
    dBodySetMass(chassis_, &m);
    // Joints are made with the springs unloaded, then the chassis goes down to its static
    // deflection so that each suspension carries a quarter of the sprung weight from the start.
    dBodySetPosition(chassis_, x0_m, 0, p_.cog_height_m + spring_deflection);
    dBodySetLinearVel(chassis_, v0_mps, 0, 0);

    const double axle_x[4] = {p_.wheelbase_m / 2, p_.wheelbase_m / 2, -p_.wheelbase_m / 2, -p_.wheelbase_m / 2};
    const double side_y[4] = {p_.track_m / 2, -p_.track_m / 2, p_.track_m / 2, -p_.track_m / 2};
    for (int i = 0; i < 4; ++i) {
        dBodyID w = dBodyCreate(world_);
        dMass wm;
        // Spin about y; about a diameter roughly 0.6 of it (a tyre is a thick ring).
        const double i_spin = p_.wheel_inertia_kgm2, i_diam = 0.6 * p_.wheel_inertia_kgm2;
        dMassSetParameters(&wm, p_.wheel_mass_kg, 0, 0, 0, i_diam, i_spin, i_diam, 0, 0, 0);
        dBodySetMass(w, &wm);
        dBodySetPosition(w, x0_m + axle_x[i], side_y[i], wheel_z);
        dBodySetLinearVel(w, v0_mps, 0, 0);
        dBodySetAngularVel(w, 0, v0_mps / r, 0);   // rolling: the contact point is r below the centre
        // A fast-spinning wheel integrated with an infinitesimal rotation tilts its spin axis
        // a little every step; the hinge2 then fights it and the car wanders off its heading
        // (0.05 rad in 20 s with 4 iterations). Finite rotation about the spin axis (ODE's own
        // advice for wheels) removes that; the axis is refreshed every substep.
        dBodySetFiniteRotationMode(w, 1);
        dBodySetFiniteRotationAxis(w, 0, 1, 0);
        wheels_[i] = w;
        wheel_geoms_[i] = dCreateSphere(space_, r);
        dGeomSetBody(wheel_geoms_[i], w);

        dJointID j = dJointCreateHinge2(world_, nullptr);
        dJointAttach(j, chassis_, w);
        dJointSetHinge2Anchor(j, x0_m + axle_x[i], side_y[i], wheel_z);
        const dReal steer_axis[3] = {0, 0, 1}, spin_axis[3] = {0, 1, 0};
        dJointSetHinge2Axes(j, steer_axis, spin_axis);
        dJointSetHinge2Param(j, dParamLoStop, 0);   // steering locked straight ahead
        dJointSetHinge2Param(j, dParamHiStop, 0);
        dJointSetHinge2Param(j, dParamVel2, 0);     // brake motor: hold the spin
        dJointSetHinge2Param(j, dParamFMax2, 0);
        suspensions_[i] = j;
    }
    dBodySetPosition(chassis_, x0_m, 0, p_.cog_height_m);
    driven_ = p_.driven == driven_axle::front ? std::array<int, 2>{0, 1} : std::array<int, 2>{2, 3};
}

ode_vehicle::~ode_vehicle() {
    dJointGroupDestroy(contacts_);
    dSpaceDestroy(space_);    // and the geoms
    dWorldDestroy(world_);    // and the bodies and joints
    release_library();
}

void ode_vehicle::set_commands(double throttle, double brake) {
    throttle_cmd_ = std::clamp(throttle, 0.0, 1.0);
    brake_cmd_ = std::clamp(brake, 0.0, 1.0);
}

void ode_vehicle::set_internal_step(double h) {
    h_ = h;
    const double erp = spring_erp(h, p_.suspension_stiffness_npm, p_.suspension_damping_nspm);
    const double cfm = spring_cfm(h, p_.suspension_stiffness_npm, p_.suspension_damping_nspm);
    for (dJointID j : suspensions_) {
        dJointSetHinge2Param(j, dParamSuspensionERP, erp);
        dJointSetHinge2Param(j, dParamSuspensionCFM, cfm);
    }
    tyre_erp_ = spring_erp(h, p_.tyre_stiffness_npm, p_.tyre_damping_nspm);
    tyre_cfm_ = spring_cfm(h, p_.tyre_stiffness_npm, p_.tyre_damping_nspm);
}

void ode_vehicle::step(double dt) {
    if (!(dt > 0)) throw std::invalid_argument("ode_vehicle: step must be > 0");
    const double h = dt / o_.substeps;
    if (h != h_) set_internal_step(h);
    const double v_start = speed();
    {
        flush_denormals ftz;
        for (int i = 0; i < o_.substeps; ++i) substep(h);
    }
    const double v_end = speed();
    if (!std::isfinite(v_end) || !std::isfinite(position()))
        throw std::runtime_error("ode_vehicle: the simulation diverged (non-finite chassis state)");
    accel_ = (v_end - v_start) / dt;
}

void ode_vehicle::substep(double h) {
    // Actuators: exact first-order lag; the joints get the mean over the substep.
    const double tau = p_.actuator_time_constant_s;
    double ut_mean = throttle_cmd_, ub_mean = brake_cmd_;
    if (tau > 0) {
        const double e = std::exp(-h / tau), mean_factor = tau / h * (1 - e);
        ut_mean = throttle_cmd_ + (ut_ - throttle_cmd_) * mean_factor;
        ub_mean = brake_cmd_ + (ub_ - brake_cmd_) * mean_factor;
        ut_ = throttle_cmd_ + (ut_ - throttle_cmd_) * e;
        ub_ = brake_cmd_ + (ub_ - brake_cmd_) * e;
    } else {
        ut_ = throttle_cmd_;
        ub_ = brake_cmd_;
    }

    // Engine at the speed of the driven wheels, torque through ratio and efficiency, half
    // to each driven wheel. hinge2 adds +torque to the chassis and -torque to the wheel.
    const double rpm = std::max(engine_speed_rpm(), 0.0);
    const double wheel_torque = ut_mean * full_throttle_torque(p_, rpm) * p_.gear_ratio * p_.driveline_efficiency / 2;
    for (int i : driven_) dJointAddHinge2Torques(suspensions_[i], 0, -wheel_torque);
    const double brake_torque = ub_mean * p_.max_brake_torque_nm / 4;
    if (brake_torque != brake_set_) {
        for (dJointID j : suspensions_) dJointSetHinge2Param(j, dParamFMax2, brake_torque);
        brake_set_ = brake_torque;
    }

    // Drag and rolling resistance against the chassis' horizontal velocity, at most what
    // stops it within this substep (so they never push it backwards).
    const dReal* v = dBodyGetLinearVel(chassis_);
    const double vh = std::hypot(v[0], v[1]);
    if (vh > 0) {
        const double total_mass = p_.mass_kg;
        const double f = std::min(drag_force(p_, vh) + rolling_force(p_), total_mass * vh / h);
        dBodyAddForce(chassis_, -f * v[0] / vh, -f * v[1] / vh, 0);
    }

    for (int i = 0; i < 4; ++i) {
        dVector3 axis;
        dJointGetHinge2Axis2(suspensions_[i], axis);
        dBodySetFiniteRotationAxis(wheels_[i], axis[0], axis[1], axis[2]);
    }

    // Wheel-ground contacts: each sphere against the plane directly (no space search).
    const dReal* rot = dBodyGetRotation(chassis_);
    const double hx = rot[0], hy = rot[4], hn = std::hypot(hx, hy);   // heading (chassis x) on the ground
    for (int i = 0; i < 4; ++i) {
        dContact c;
        if (dCollide(wheel_geoms_[i], ground_, 1, &c.geom, sizeof(dContact)) == 0) continue;
        c.surface.mode = dContactApprox1 | dContactFDir1 | dContactSoftERP | dContactSoftCFM;
        c.surface.mu = p_.tyre_road_mu;
        c.surface.soft_erp = tyre_erp_;
        c.surface.soft_cfm = tyre_cfm_;
        c.fdir1[0] = hx / hn;
        c.fdir1[1] = hy / hn;
        c.fdir1[2] = 0;
        c.fdir1[3] = 0;
        dJointAttach(dJointCreateContact(world_, contacts_, &c), wheels_[i], nullptr);
    }

    // ODE's random constraint order comes from one global generator: give it this
    // vehicle's own stream so that several vehicles do not influence each other.
    dRandSetSeed(rand_state_);
    dWorldQuickStep(world_, h);
    rand_state_ = dRandGetSeed();
    dJointGroupEmpty(contacts_);
}

double ode_vehicle::position() const { return dBodyGetPosition(chassis_)[0]; }
double ode_vehicle::speed() const { return dBodyGetLinearVel(chassis_)[0]; }
double ode_vehicle::chassis_height() const { return dBodyGetPosition(chassis_)[2]; }

double ode_vehicle::pitch() const {
    const dReal* rot = dBodyGetRotation(chassis_);
    return std::asin(std::clamp(-rot[8], -1.0, 1.0));   // the chassis x axis points down when nose down
}

double ode_vehicle::yaw() const {
    const dReal* rot = dBodyGetRotation(chassis_);
    return std::atan2(rot[4], rot[0]);
}

double ode_vehicle::lateral_speed() const { return dBodyGetLinearVel(chassis_)[1]; }

double ode_vehicle::wheel_spin(int wheel) const {
    // hinge2 reports chassis minus wheel about the spin axis.
    return -dJointGetHinge2Angle2Rate(suspensions_[static_cast<std::size_t>(wheel)]);
}

double ode_vehicle::engine_speed_rpm() const {
    return engine_rpm(p_, 0.5 * (wheel_spin(driven_[0]) + wheel_spin(driven_[1])));
}

} // namespace tte::plant
