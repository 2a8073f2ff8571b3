// Galileo almanac in the XML form the European GNSS Service Centre publishes (one <svAlmanac> element per
// satellite: <SVID> and an <almanac> element holding aSqRoot, ecc, deltai, omega0, omegaDot, w, m0, af0, af1, iod,
// t0a, wna, optionally a signal-status element whose <statusE1B> is the E1-B health). Units as the Galileo OS SIS
// ICD's almanac (5.1.10, Table 67): aSqRoot and deltai are differences from the reference A^1/2 = 5440.588203494
// m^1/2 and i = 56 deg, angles in semicircles, omegaDot in semicircles/s, af0 s, af1 s/s, t0a s of the GST week,
// wna the GST week modulo 4. The user algorithm is GPS's (IS-GPS-200 Table 20-IV) with Galileo's mu and omega_e;
// no delta_n. The header (issue date and so on) is not needed and not read.
//
// The reader is a scanner for this layout, not a general XML parser: elements by tag name (attributes allowed,
// comments skipped), values as strict numbers; a missing or bad value names file:line, the field and the text.
#pragma once

#include <string>
#include <vector>

#include "gnss/constellation.hpp"

namespace sepnav {

inline constexpr double kGalileoAlmanacSqrtARef = 5440.588203494;  // m^1/2 (Galileo OS SIS ICD Table 60)
inline constexpr double kGalileoAlmanacInclinationRefDeg = 56.0;

struct GalileoAlmanacEntry {
    int svid = 0;
    double delta_sqrt_a = 0.0;  // m^1/2
    double e = 0.0;
    double delta_i_sc = 0.0;    // semicircles
    double omega0_sc = 0.0;     // semicircles
    double omega_dot_sc_s = 0.0;
    double argp_sc = 0.0;
    double m0_sc = 0.0;
    double af0_s = 0.0;
    double af1 = 0.0;
    int iod = 0;
    double t0a_s = 0.0;         // seconds of the GST week
    int wna = 0;                // GST week modulo 4
    int health_e1b = 0;         // statusE1B (0 when absent)
    int source_line = 0;        // line of the <svAlmanac> element
};

// The entries of an XML almanac text (`name` in errors). GnssInputError for a file without <svAlmanac>, a
// missing element, a bad number or a value outside the ICD's range, a repeated SVID (naming both lines).
std::vector<GalileoAlmanacEntry> parse_galileo_almanac_xml(const std::string& text, const std::string& name);

// The constellation at the almanac's epoch: wna resolved to the full GST week nearest `near` (the 2-bit week
// repeats every 4 weeks), orbits with Galileo's mu and omega_e, clocks af0 / af1 (no BGD in an almanac: 0).
Constellation galileo_almanac_to_constellation(const std::vector<GalileoAlmanacEntry>& entries,
                                               const GpsTime& near, const std::string& name);
Constellation load_galileo_almanac_xml(const std::string& path, const GpsTime& near);

}  // namespace sepnav
