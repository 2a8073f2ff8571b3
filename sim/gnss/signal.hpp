// The signal a receiver tracks on each system. One per system: each system's first open civil signal (GPS L1 C/A,
// GLONASS L1OF, Galileo E1-B/C, BeiDou B1I), or, for BeiDou, B1C instead of B1I (a receiver tracks one of them:
// [gnss] beidou_signal). The codes are gnss_obs_t's SIGNAL_* (docs/icd.md, "Signals").
//
// B1C (BDS-SIS-ICD-B1C 1.0): 1575.42 MHz (GPS L1's carrier), 1.023 Mcps primary codes on BOC(1,1) data and
// QMBOC(6,1,4/33) pilot components, broadcast by the BeiDou-3 MEO and IGSO satellites only (PRN 19 and above; the
// GEO satellites and BeiDou-2 do not). Its B-CNAV1 message is not modelled: a B1C receiver here is given the D1 / D2
// ephemeris and clock (the same orbit and clock; the model has one group delay per satellite, so TGD_B1Cp is the
// satellite's tgd_s, carried in TGD1).
#pragma once

#include "gnss/constellation.hpp"

namespace sepnav {

inline constexpr int kSignalPrimary = 0;  // gnss_obs_t SIGNAL_PRIMARY
inline constexpr int kSignalB1C = 1;      // gnss_obs_t SIGNAL_B1C

enum class BeidouSignal { B1I, B1C };

// The signal code a satellite of `system` is tracked on.
inline int signal_of(GnssSystem system, BeidouSignal beidou)
{
    return system == GnssSystem::Beidou && beidou == BeidouSignal::B1C ? kSignalB1C : kSignalPrimary;
}

// Does the satellite broadcast the signal the receiver tracks on its system? B1C: BeiDou-3 MEO / IGSO, PRN >= 19.
inline bool broadcasts_tracked_signal(const SatelliteRecord& s, BeidouSignal beidou)
{
    if (s.system != GnssSystem::Beidou || beidou == BeidouSignal::B1I) return true;
    return s.id >= 19 && s.orbit_type != kOrbitGeo;
}

}  // namespace sepnav
