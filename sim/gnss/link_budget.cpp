#include "gnss/link_budget.hpp"

#include <cmath>
#include <string>

#include "environment/constants.hpp"
#include "gnss/input_error.hpp"

namespace sepnav {

double reference_range_m(double r, double el_deg)
{
    const double re = constants::kWgs84A;
    const double el = el_deg * constants::kDegToRad;
    // Law of cosines in the triangle Earth centre - user - satellite.
    return std::sqrt(r * r - re * re * std::cos(el) * std::cos(el)) - re * std::sin(el);
}

void validate(const LinkBudgetConfig& c)
{
    auto in = [](double v, double lo, double hi, const char* key) {
        if (!(v >= lo && v <= hi))
            throw GnssInputError(std::string("link budget: ") + key + " = " + std::to_string(v) + " outside [" +
                                 std::to_string(lo) + ", " + std::to_string(hi) + "]");
    };
    in(c.gps_min_power_dbw, -200.0, -100.0, "gps_min_power_dbw");
    in(c.glonass_min_power_dbw, -200.0, -100.0, "glonass_min_power_dbw");
    in(c.galileo_min_power_dbw, -200.0, -100.0, "galileo_min_power_dbw");
    in(c.beidou_min_power_dbw, -200.0, -100.0, "beidou_min_power_dbw");
    in(c.beidou_b1c_meo_min_power_dbw, -200.0, -100.0, "beidou_b1c_meo_min_power_dbw");
    in(c.beidou_b1c_igso_min_power_dbw, -200.0, -100.0, "beidou_b1c_igso_min_power_dbw");
    in(c.galileo_orbit_radius_m, 1e7, 5e7, "galileo_orbit_radius_m");
    in(c.beidou_meo_radius_m, 1e7, 5e7, "beidou_meo_radius_m");
    in(c.beidou_geo_radius_m, 1e7, 5e7, "beidou_geo_radius_m");
    in(c.gps_orbit_radius_m, 1e7, 5e7, "gps_orbit_radius_m");
    in(c.glonass_orbit_radius_m, 1e7, 5e7, "glonass_orbit_radius_m");
    in(c.reference_elevation_deg, 0.0, 90.0, "reference_elevation_deg");
    in(c.noise_density_dbw_hz, -230.0, -180.0, "noise_density_dbw_hz");
    in(c.noise_figure_db, 0.0, 20.0, "noise_figure_db");
}

LinkReference link_reference(GnssSystem system, const LinkBudgetConfig& c, bool high_orbit, int signal)
{
    double p_min = c.gps_min_power_dbw, radius = c.gps_orbit_radius_m;
    switch (system) {
    case GnssSystem::Gps: break;
    case GnssSystem::Glonass:
        p_min = c.glonass_min_power_dbw;
        radius = c.glonass_orbit_radius_m;
        break;
    case GnssSystem::Galileo:
        p_min = c.galileo_min_power_dbw;
        radius = c.galileo_orbit_radius_m;
        break;
    case GnssSystem::Beidou:
        p_min = signal != kSignalB1C ? c.beidou_min_power_dbw
                : high_orbit ? c.beidou_b1c_igso_min_power_dbw
                             : c.beidou_b1c_meo_min_power_dbw;
        radius = high_orbit ? c.beidou_geo_radius_m : c.beidou_meo_radius_m;
        break;
    }
    return LinkReference{p_min, reference_range_m(radius, c.reference_elevation_deg)};
}

double carrier_to_noise_dbhz(const LinkReference& ref, double range_m, double gain_dbic, const LinkBudgetConfig& c)
{
    if (!(range_m > 0.0 && std::isfinite(range_m)))
        throw GnssInputError("link budget: range " + std::to_string(range_m) + " m is not positive");
    const double received = ref.min_power_dbw + 20.0 * std::log10(ref.reference_range_m / range_m) + gain_dbic;
    return received - (c.noise_density_dbw_hz + c.noise_figure_db);
}

double carrier_to_noise_dbhz(GnssSystem system, double range_m, double gain_dbic, const LinkBudgetConfig& c,
                             bool high_orbit, int signal)
{
    return carrier_to_noise_dbhz(link_reference(system, c, high_orbit, signal), range_m, gain_dbic, c);
}

}  // namespace sepnav
