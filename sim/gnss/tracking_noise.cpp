#include "gnss/tracking_noise.hpp"

#include <cmath>
#include <string>

#include "environment/constants.hpp"
#include "gnss/input_error.hpp"

namespace sepnav {

void validate(const TrackingNoiseConfig& c)
{
    auto in = [](double v, double lo, double hi, const char* key) {
        if (!(v > lo && v <= hi))
            throw GnssInputError(std::string("tracking noise: ") + key + " = " + std::to_string(v) + " outside (" +
                                 std::to_string(lo) + ", " + std::to_string(hi) + "]");
    };
    in(c.dll_bandwidth_hz, 0.0, 50.0, "dll_bandwidth_hz");
    in(c.correlator_spacing_chips, 0.0, 1.0, "correlator_spacing_chips");
    in(c.integration_time_s, 0.0, 0.1, "integration_time_s");
    in(c.fll_bandwidth_hz, 0.0, 50.0, "fll_bandwidth_hz");
}

double chip_length_m(GnssSystem system, int signal)
{
    // chip rates: GPS L1 C/A, Galileo E1 OS and BeiDou B1C 1.023 Mcps (E1's and B1C's BOC(1,1) track a little better
    // than this BPSK model says), GLONASS L1OF 0.511 Mcps, BeiDou B1I 2.046 Mcps
    const double rate = system == GnssSystem::Glonass                     ? 0.511e6
                        : system == GnssSystem::Beidou && signal != kSignalB1C ? 2.046e6
                                                                        : 1.023e6;
    return constants::kSpeedOfLight / rate;
}

namespace {

// c/n0 in Hz from C/N0 in dB-Hz.
double cn0_ratio(double cn0_dbhz) { return std::pow(10.0, cn0_dbhz / 10.0); }

double code_sigma_at_ratio(GnssSystem system, double cn0, const TrackingNoiseConfig& c, int signal)
{
    const double d = c.correlator_spacing_chips;
    const double var = c.dll_bandwidth_hz * d / (2.0 * cn0) * (1.0 + 2.0 / (c.integration_time_s * cn0 * (2.0 - d)));
    return std::sqrt(var) * chip_length_m(system, signal);
}

double doppler_sigma_at_ratio(double cn0, const TrackingNoiseConfig& c)
{
    const double t = c.integration_time_s;
    return 1.0 / (2.0 * constants::kPi * t) *
           std::sqrt(4.0 * c.fll_bandwidth_hz / cn0 * (1.0 + 1.0 / (t * cn0)));
}

}  // namespace

double code_noise_sigma_m(GnssSystem system, double cn0_dbhz, const TrackingNoiseConfig& c, int signal)
{
    return code_sigma_at_ratio(system, cn0_ratio(cn0_dbhz), c, signal);
}

double doppler_noise_sigma_hz(double cn0_dbhz, const TrackingNoiseConfig& c)
{
    return doppler_sigma_at_ratio(cn0_ratio(cn0_dbhz), c);
}

TrackingSigmas tracking_sigmas(GnssSystem system, double cn0_dbhz, const TrackingNoiseConfig& c, int signal)
{
    const double cn0 = cn0_ratio(cn0_dbhz);
    return TrackingSigmas{code_sigma_at_ratio(system, cn0, c, signal), doppler_sigma_at_ratio(cn0, c)};
}

}  // namespace sepnav
