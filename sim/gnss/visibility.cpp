#include "gnss/visibility.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "environment/constants.hpp"
#include "environment/earth_frames.hpp"
#include "gnss/input_error.hpp"

namespace sepnav {

namespace {

// Height of p above the ellipsoid along its geocentric radius: |p| - a b / sqrt((b cos phi)^2 + (a sin phi)^2).
double radial_height(const Eigen::Vector3d& p)
{
    using namespace constants;
    const double b = kWgs84A * (1.0 - kWgs84F);
    const double rn = p.norm();
    if (rn < 1.0) return -kWgs84A;
    const double sz = p.z() / rn, cz2 = 1.0 - sz * sz;
    return rn - kWgs84A * b / std::sqrt(b * b * cz2 + kWgs84A * kWgs84A * sz * sz);
}

}  // namespace

OccultationResult earth_occultation(const Eigen::Vector3d& r_rx, const Eigen::Vector3d& r_sv, double margin_m)
{
    if (!r_rx.allFinite()) throw GnssInputError("occultation: receiver position is not finite");
    OccultationResult out = earth_occultation(r_rx, ecef_to_geodetic(r_rx).height_m, r_sv, margin_m);
    return out;
}

OccultationGate::OccultationGate(const Eigen::Vector3d& r_rx, double h_rx, double margin_m) : r_rx_(r_rx)
{
    using namespace constants;
    if (!(margin_m >= 0.0 && margin_m < 1e6))
        throw GnssInputError("grazing_margin_m " + std::to_string(margin_m) + " outside [0, 1e6)");
    if (!r_rx.allFinite() || !std::isfinite(h_rx))
        throw GnssInputError("occultation: receiver or satellite position is not finite");
    const double b = kWgs84A * (1.0 - kWgs84F);
    const double m = std::clamp(std::min(margin_m, h_rx), 0.0, margin_m);
    scale_ = Eigen::Vector3d(1.0 / (kWgs84A + m), 1.0 / (kWgs84A + m), 1.0 / (b + m));
    q0_ = r_rx.cwiseProduct(scale_);
}

bool OccultationGate::clear(const Eigen::Vector3d& r_sv) const
{
    if (!r_sv.allFinite()) throw GnssInputError("occultation: receiver or satellite position is not finite");
    // The segment in coordinates where the inflated ellipsoid is the unit sphere: clear when its point nearest
    // the centre is outside. Points on the surface (the receiver at exactly the margin height) count as clear.
    const Eigen::Vector3d dq = (r_sv - r_rx_).cwiseProduct(scale_);
    const double s_star = std::clamp(-q0_.dot(dq) / dq.squaredNorm(), 0.0, 1.0);
    return (q0_ + s_star * dq).norm() >= 1.0 - 1e-12;
}

OccultationResult earth_occultation(const Eigen::Vector3d& r_rx, double h_rx, const Eigen::Vector3d& r_sv,
                                    double margin_m)
{
    OccultationResult out;
    out.clear = OccultationGate(r_rx, h_rx, margin_m).clear(r_sv);
    const Eigen::Vector3d d = r_sv - r_rx;
    const double s_metric = std::clamp(-r_rx.dot(d) / d.squaredNorm(), 0.0, 1.0);
    out.grazing_height_m = radial_height(r_rx + s_metric * d);
    return out;
}

}  // namespace sepnav
