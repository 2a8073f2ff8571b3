#include "dynamics/six_dof.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "dynamics/step_limits.hpp"
#include "dynamics/torques.hpp"
#include "environment/constants.hpp"
#include "environment/earth_frames.hpp"

namespace sepnav {

namespace {
DormandPrince45<13>::Tolerances make_tolerances(const DynamicsOptions& o)
{
    // Checked here, before the integrator is made from them (it refuses degenerate tolerances too).
    if (!(o.rtol > 0.0) || !(o.max_step_s >= kMinMaxStepS) || !std::isfinite(o.max_step_s)) {
        char b[160];
        std::snprintf(b, sizeof b, "6-DOF: rtol must be > 0 and max_step at least %g s (got rtol %g, max_step %g s)",
                      kMinMaxStepS, o.rtol, o.max_step_s);
        throw std::invalid_argument(b);
    }
    DormandPrince45<13>::Tolerances t;
    t.rtol = o.rtol;
    // Absolute floors per component, scaled with rtol: quaternion and rates near zero (rad, rad/s), position
    // metres, velocity m/s. They matter only where a component crosses zero.
    const double s = o.rtol / 1e-10;
    for (int i = 0; i < 4; ++i) t.atol[i] = 1e-10 * s;
    for (int i = 4; i < 7; ++i) t.atol[i] = 1e-11 * s;
    for (int i = 7; i < 10; ++i) t.atol[i] = 1e-3 * s;
    for (int i = 10; i < 13; ++i) t.atol[i] = 1e-6 * s;
    t.max_step = o.max_step_s;
    t.min_step = kMinStepS;
    t.max_steps_per_s = kMaxStepsPerSimSecond;
    t.min_budget = kStepBudgetFloor;
    return t;
}
bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }
}  // namespace

SixDofPropagator::SixDofPropagator(const SatelliteParams& sat, const Eigen::Matrix3d& inertia,
                                   std::shared_ptr<const AtmosphereModel> atmosphere, const DynamicsOptions& options,
                                   const SixDofState& initial)
    : sat_(sat), inertia_(inertia), atm_(std::move(atmosphere)), opt_(options), state_(initial),
      integ_(make_tolerances(options))
{
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(0.5 * (inertia + inertia.transpose()));
    if (!inertia.allFinite() || es.eigenvalues().minCoeff() <= 0.0)
        throw std::invalid_argument("6-DOF: inertia tensor must be symmetric positive definite");
    if (!finite(initial.omega_b) || !finite(initial.r_eci_m) || !finite(initial.v_eci_m_s) ||
        !initial.q_ib.coeffs().allFinite() || initial.q_ib.norm() < 1e-6)
        throw std::invalid_argument("6-DOF: initial state has non-finite values or a zero quaternion");
    if (opt_.orbital_motion && initial.r_eci_m.norm() < constants::kWgs84A * 0.5)
        throw std::invalid_argument("6-DOF: initial position is inside the Earth");
    if ((opt_.drag || sat_.aero_model != AeroTorqueModel::None) && !atm_)
        throw std::invalid_argument("6-DOF: aerodynamics requested without an atmosphere model");
    inertia_inv_ = inertia_.inverse();
    state_.q_ib.normalize();
    y_ << state_.q_ib.w(), state_.q_ib.x(), state_.q_ib.y(), state_.q_ib.z(), state_.omega_b, state_.r_eci_m,
        state_.v_eci_m_s;
}

Eigen::Vector3d SixDofPropagator::air_velocity_eci(const Eigen::Vector3d& r, const Eigen::Vector3d& v) const
{
    if (!opt_.corotating_atmosphere) return v;
    return v - Eigen::Vector3d(0.0, 0.0, constants::kEarthRate).cross(r);
}

void SixDofPropagator::derivative(const Vec& y, Vec& dydt) const
{
    const Eigen::Quaterniond q(y[0], y[1], y[2], y[3]);
    const Eigen::Vector3d w = y.segment<3>(4);
    const Eigen::Vector3d r = y.segment<3>(7);
    const Eigen::Vector3d v = y.segment<3>(10);
    // Rotation matrix of the (possibly slightly unnormalized) quaternion, normalized for the physics.
    const Eigen::Matrix3d r_ib = q.normalized().toRotationMatrix();

    Eigen::Vector3d torque = Eigen::Vector3d::Zero();
    Eigen::Vector3d accel = Eigen::Vector3d::Zero();
    const bool aero = opt_.drag || sat_.aero_model != AeroTorqueModel::None;
    if (aero) {
        const double rho = atm_->density_kg_m3(approx_ellipsoidal_height_m(r));
        const Eigen::Vector3d v_air_b = r_ib.transpose() * air_velocity_eci(r, v);
        const AeroLoads loads = aero_loads(sat_, v_air_b, rho);
        torque += loads.torque_body;
        if (opt_.drag) accel += r_ib * loads.force_body / sat_.mass_kg;
    }
    if (opt_.gravity_gradient) torque += gravity_gradient_torque(inertia_, r_ib.transpose() * r, constants::kEarthGm);

    // q_dot = 1/2 q (x) (0, w): components of the quaternion product written out.
    dydt[0] = -0.5 * (y[1] * w.x() + y[2] * w.y() + y[3] * w.z());
    dydt[1] = 0.5 * (y[0] * w.x() + y[2] * w.z() - y[3] * w.y());
    dydt[2] = 0.5 * (y[0] * w.y() + y[3] * w.x() - y[1] * w.z());
    dydt[3] = 0.5 * (y[0] * w.z() + y[1] * w.y() - y[2] * w.x());
    dydt.segment<3>(4) = inertia_inv_ * (torque - w.cross(inertia_ * w));
    if (opt_.orbital_motion) {
        dydt.segment<3>(7) = v;
        dydt.segment<3>(10) = gravity_acceleration(r, opt_.gravity) + accel;
    } else {
        dydt.segment<6>(7).setZero();
    }
}

void SixDofPropagator::advance_to(double t_s)
{
    if (!(t_s >= state_.t_s) || !std::isfinite(t_s))
        throw std::invalid_argument("6-DOF: advance_to(" + std::to_string(t_s) + ") is before the current time " +
                                    std::to_string(state_.t_s));
    double t = state_.t_s;
    integ_.integrate([this](double, const Vec& y, Vec& d) { derivative(y, d); },
                     [](Vec& y) { y.head<4>().normalize(); }, t, y_, t_s);
    state_.t_s = t_s;
    state_.q_ib = Eigen::Quaterniond(y_[0], y_[1], y_[2], y_[3]);
    state_.omega_b = y_.segment<3>(4);
    state_.r_eci_m = y_.segment<3>(7);
    state_.v_eci_m_s = y_.segment<3>(10);
    if (opt_.orbital_motion && approx_ellipsoidal_height_m(state_.r_eci_m) < 0.0)
        throw std::runtime_error("6-DOF: the NS reached the ground at t = " + std::to_string(t_s) + " s");
}

double SixDofPropagator::kinetic_energy_j() const { return 0.5 * state_.omega_b.dot(inertia_ * state_.omega_b); }

Eigen::Vector3d SixDofPropagator::angular_momentum_eci() const
{
    return state_.q_ib.toRotationMatrix() * (inertia_ * state_.omega_b);
}

double SixDofPropagator::angle_of_attack_rad() const
{
    const Eigen::Vector3d x_i = state_.q_ib.toRotationMatrix().col(0);
    const Eigen::Vector3d va = air_velocity_eci(state_.r_eci_m, state_.v_eci_m_s);
    return std::atan2(x_i.cross(va).norm(), x_i.dot(va));
}

SixDofSample SixDofPropagator::sample() const
{
    SixDofSample s;
    s.t_s = state_.t_s;
    s.q_eci_body = state_.q_ib.conjugate();
    if (s.q_eci_body.w() < 0.0) s.q_eci_body.coeffs() *= -1.0;  // one sign convention for the output
    s.omega_b = state_.omega_b;
    s.r_eci_m = state_.r_eci_m;
    s.v_eci_m_s = state_.v_eci_m_s;
    s.angle_of_attack_rad = angle_of_attack_rad();
    const double theta = earth_rotation_angle(state_.t_s, opt_.earth_rotation_angle0_rad);
    s.r_ecef_m = eci_to_ecef(theta) * state_.r_eci_m;
    s.altitude_m = ecef_to_geodetic(s.r_ecef_m).height_m;
    return s;
}

}  // namespace sepnav
