// Thermal-noise standard deviations of the code and frequency tracking loops as functions of C/N0
// (Kaplan & Hegarty, Understanding GPS/GNSS 3rd ed., ch. 8: Betz's early-minus-late DLL formula, and the FLL
// thermal jitter), used to draw pseudorange and Doppler noise:
//   DLL  sigma^2 [chip^2] = B_L d / (2 c/n0) * (1 + 2 / (T c/n0 (2 - d)))
//   FLL  sigma [Hz]       = 1 / (2 pi T) * sqrt(4 F B_n / (c/n0) * (1 + 1 / (T c/n0))), F = 1
// with c/n0 = 10^(C/N0/10) in Hz, B_L the DLL and B_n the FLL noise bandwidth, d the early-late spacing in chips
// and T the predetection integration time. Chip lengths: GPS C/A c/1.023 MHz, GLONASS C/A c/0.511 MHz.
#pragma once

#include "gnss/constellation.hpp"
#include "gnss/signal.hpp"

namespace sepnav {

struct TrackingNoiseConfig {
    double dll_bandwidth_hz = 1.0;       // carrier-aided code loop
    double correlator_spacing_chips = 1.0;
    double integration_time_s = 0.02;    // one navigation bit
    double fll_bandwidth_hz = 2.0;
};

void validate(const TrackingNoiseConfig& cfg);
// signal: gnss_obs_t SIGNAL_* (BeiDou B1C has 1.023 Mcps codes, B1I 2.046 Mcps).
double chip_length_m(GnssSystem system, int signal = kSignalPrimary);
double code_noise_sigma_m(GnssSystem system, double cn0_dbhz, const TrackingNoiseConfig& cfg, int signal = kSignalPrimary);
double doppler_noise_sigma_hz(double cn0_dbhz, const TrackingNoiseConfig& cfg);

// Both of one C/N0, its ratio 10^(C/N0/10) computed once (the measurement generator's call per signal); each the
// same double as the function above.
struct TrackingSigmas {
    double code_m = 0.0;
    double doppler_hz = 0.0;
};
TrackingSigmas tracking_sigmas(GnssSystem system, double cn0_dbhz, const TrackingNoiseConfig& cfg,
                               int signal = kSignalPrimary);

}  // namespace sepnav
