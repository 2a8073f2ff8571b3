// Earth frames: the simulator's ECI is a pseudo-inertial frame aligned with ECEF at the scenario's reference
// epoch rotated back by the Earth rotation angle; ECEF rotates about z at the WGS-84 rate. Precession, nutation
// and polar motion are neglected (their effect over one orbit is below the metre level that matters here).
#pragma once

#include <Eigen/Dense>

#include "environment/constants.hpp"

namespace sepnav {

// Angle of ECEF's x axis from ECI's x axis at simulation time t_s, given the angle at t = 0.
inline double earth_rotation_angle(double t_s, double theta0_rad)
{
    return theta0_rad + constants::kEarthRate * t_s;
}

// Rotation matrix taking ECI vectors to ECEF at Earth rotation angle theta.
inline Eigen::Matrix3d eci_to_ecef(double theta_rad)
{
    const double c = std::cos(theta_rad), s = std::sin(theta_rad);
    Eigen::Matrix3d r;
    r << c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0;
    return r;
}

struct StateEcef {
    Eigen::Vector3d r_m;
    Eigen::Vector3d v_m_s;
};

// ECI position/velocity to ECEF (transport term omega x r included in the velocity).
// rot: eci_to_ecef(theta) of the same instant (for a caller that needs the matrix too: one sincos, not two).
inline StateEcef eci_to_ecef_state(const Eigen::Vector3d& r_eci, const Eigen::Vector3d& v_eci, const Eigen::Matrix3d& rot)
{
    const Eigen::Vector3d w(0.0, 0.0, constants::kEarthRate);
    StateEcef out;
    out.r_m = rot * r_eci;
    out.v_m_s = rot * v_eci - w.cross(out.r_m);
    return out;
}

inline StateEcef eci_to_ecef_state(const Eigen::Vector3d& r_eci, const Eigen::Vector3d& v_eci, double theta_rad)
{
    return eci_to_ecef_state(r_eci, v_eci, eci_to_ecef(theta_rad));
}

struct Geodetic {
    double lat_rad;
    double lon_rad;
    double height_m;
};

// WGS-84 ECEF to geodetic latitude, longitude, ellipsoidal height (Bowring's iteration, converges to < 1 mm
// in three steps for heights from the ground to GNSS orbits).
inline Geodetic ecef_to_geodetic(const Eigen::Vector3d& r)
{
    using namespace constants;
    const double p = std::hypot(r.x(), r.y());
    const double lon = std::atan2(r.y(), r.x());
    double lat = std::atan2(r.z(), p * (1.0 - kWgs84E2));
    double h = 0.0;
    for (int i = 0; i < 6; ++i) {
        const double s = std::sin(lat);
        const double n = kWgs84A / std::sqrt(1.0 - kWgs84E2 * s * s);
        h = (p > 1e-9) ? p / std::cos(lat) - n : std::fabs(r.z()) - n * (1.0 - kWgs84E2);
        lat = std::atan2(r.z(), p * (1.0 - kWgs84E2 * n / (n + h)));
    }
    return {lat, lon, h};
}

inline Eigen::Vector3d geodetic_to_ecef(const Geodetic& g)
{
    using namespace constants;
    const double s = std::sin(g.lat_rad), c = std::cos(g.lat_rad);
    const double n = kWgs84A / std::sqrt(1.0 - kWgs84E2 * s * s);
    return {(n + g.height_m) * c * std::cos(g.lon_rad), (n + g.height_m) * c * std::sin(g.lon_rad),
            (n * (1.0 - kWgs84E2) + g.height_m) * s};
}

}  // namespace sepnav
