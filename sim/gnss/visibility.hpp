// Earth occultation of a receiver-satellite line of sight: the segment must clear the WGS-84 ellipsoid inflated
// by a grazing-height margin (default 50 km, which stands for the lower atmosphere and ionosphere the signal
// should not cross). The inflated body is the ellipsoid with semi-axes (a + m, a + m, b + m); the test maps it to
// the unit sphere (x/(a+m), y/(a+m), z/(b+m)), where a segment-sphere intersection is exact. That body differs from
// the true surface at constant height m by less than m * e^2 / 2 (about 170 m for m = 50 km).
#pragma once

#include <Eigen/Dense>

namespace sepnav {

struct OccultationResult {
    bool clear = false;           // line of sight above the inflated ellipsoid
    double grazing_height_m = 0;  // geodetic height of the point of the segment nearest the Earth's centre
};

// r_rx, r_sv: Earth-fixed positions (m). A receiver below the margin height uses its own height as the margin
// (so a ray going up from it is clear). Throws GnssInputError on a negative or non-finite margin.
OccultationResult earth_occultation(const Eigen::Vector3d& r_rx, const Eigen::Vector3d& r_sv,
                                    double margin_m = 50e3);
// Same, with the receiver's geodetic height already known (the measurement generator computes it once an epoch).
// grazing_height_m is then the height above the ellipsoid along the geocentric radius (within ~50 m of the
// geodetic height for heights below 1000 km; exact on the equator and at the poles).
OccultationResult earth_occultation(const Eigen::Vector3d& r_rx, double receiver_height_m,
                                    const Eigen::Vector3d& r_sv, double margin_m);

// earth_occultation's clear test with the receiver's side (the inflated ellipsoid's scale, the receiver's mapped
// position) computed once for many satellites of one epoch; clear(r_sv) is earth_occultation(r_rx, h, r_sv,
// margin).clear, bit for bit (the same arithmetic), without the grazing height. The cone estimator's inner loop.
class OccultationGate {
public:
    // Throws GnssInputError on a margin outside [0, 1e6) or a non-finite receiver position or height.
    OccultationGate(const Eigen::Vector3d& r_rx, double receiver_height_m, double margin_m);
    // Throws GnssInputError on a non-finite satellite position.
    bool clear(const Eigen::Vector3d& r_sv) const;

private:
    Eigen::Vector3d r_rx_, scale_, q0_;
};

}  // namespace sepnav
