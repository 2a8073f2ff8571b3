// Coupled attitude (quaternion kinematics + Euler's equations with the full inertia tensor) and orbit
// (two-body + J2 + drag) of the NS, integrated together by Dormand-Prince 5(4) with error control.
//   q_dot = 1/2 q (x) (0, omega_b)                 q = q_IB, scalar first: v_eci = q v_body q*
//   J omega_dot = tau - omega x J omega            tau = aerodynamic + gravity gradient (body axes)
//   r_dot = v,  v_dot = g(r) + F_aero / m          F_aero from the current attitude (ballistic coefficient)
// The atmosphere co-rotates with the Earth (v_air = v - omega_E x r); the density uses the height above the
// ellipsoid (orbit.hpp). Precession, nutation and polar motion of the Earth are neglected (earth_frames.hpp).
#pragma once

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <memory>

#include "dynamics/integrator.hpp"
#include "dynamics/orbit.hpp"
#include "dynamics/spacecraft.hpp"
#include "environment/atmosphere.hpp"

namespace sepnav {

struct DynamicsOptions {
    GravityModel gravity = GravityModel::J2;
    bool drag = true;                  // aerodynamic force on the orbit
    bool gravity_gradient = true;      // gravity-gradient torque
    // false: the position and velocity stay frozen at their initial values (no orbital rate, constant density
    // and flow direction), the assumptions of the paper's eq. 8.
    bool orbital_motion = true;
    bool corotating_atmosphere = true;
    double earth_rotation_angle0_rad = 0.0;  // ECEF x from ECI x at t = 0
    double rtol = 1e-11;  // torque-free energy and momentum drift ~5e-10 per orbit at this value (1e-9 budget)
    double max_step_s = 30.0;
};

struct SixDofState {
    double t_s = 0.0;
    Eigen::Quaterniond q_ib = Eigen::Quaterniond::Identity();  // body-to-ECI
    Eigen::Vector3d omega_b = Eigen::Vector3d::Zero();         // rad/s, body axes
    Eigen::Vector3d r_eci_m = Eigen::Vector3d::Zero();
    Eigen::Vector3d v_eci_m_s = Eigen::Vector3d::Zero();
};

// The derived quantities published with each sample.
struct SixDofSample {
    double t_s;
    Eigen::Quaterniond q_eci_body;  // rotates ECI vectors into body axes (conjugate of q_IB), scalar first
    Eigen::Vector3d omega_b;
    Eigen::Vector3d r_eci_m;
    Eigen::Vector3d v_eci_m_s;
    double angle_of_attack_rad;  // body +x against the air-relative velocity
    double altitude_m;           // geodetic height above WGS-84
    Eigen::Vector3d r_ecef_m;    // the Earth-fixed position altitude_m is the height of
};

class SixDofPropagator {
public:
    // Throws std::invalid_argument for a non-positive-definite inertia, a zero position with orbital motion, or
    // non-finite initial values.
    SixDofPropagator(const SatelliteParams& sat, const Eigen::Matrix3d& inertia,
                     std::shared_ptr<const AtmosphereModel> atmosphere, const DynamicsOptions& options,
                     const SixDofState& initial);

    // Integrates to t_s >= state().t_s exactly (so a caller can sample at 1 Hz).
    void advance_to(double t_s);
    const SixDofState& state() const { return state_; }
    SixDofSample sample() const;

    double kinetic_energy_j() const;             // 1/2 omega^T J omega
    Eigen::Vector3d angular_momentum_eci() const; // R_IB J omega
    double angle_of_attack_rad() const;
    long accepted_steps() const { return integ_.accepted_steps(); }
    const Eigen::Matrix3d& inertia() const { return inertia_; }

private:
    using Vec = Eigen::Matrix<double, 13, 1>;
    void derivative(const Vec& y, Vec& dydt) const;
    Eigen::Vector3d air_velocity_eci(const Eigen::Vector3d& r, const Eigen::Vector3d& v) const;

    SatelliteParams sat_;
    Eigen::Matrix3d inertia_;
    Eigen::Matrix3d inertia_inv_;
    std::shared_ptr<const AtmosphereModel> atm_;
    DynamicsOptions opt_;
    SixDofState state_;
    Vec y_;
    DormandPrince45<13> integ_;
};

}  // namespace sepnav
