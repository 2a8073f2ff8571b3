// All broadcast ephemerides of a trial: GPS toe every 2 h, GLONASS tb every 30 min, Galileo and BeiDou toe every
// 2 h, generated over the trial span from the constellations, with the selection of the ephemeris in force at a
// time, and the trial's Galileo / BeiDou time offsets from GPS time. The simulator's truth satellite states are
// computed from exactly these ephemerides (the same ones the publisher sends to the fsw).
//
// GLONASS is made as far as it is asked for (issue 15.2: a campaign's trial usually stops before its window ends):
// a slot's RK4 chain is taken on to the latest tb a query needs, and a data set's track is made on its first
// query. The chain is sequential, so every data set and state is the same doubles as with the whole span made up
// front. The const queries fill these caches, so a store (and its copies, which share the tracks) serves one
// thread.
#pragma once

#include <map>
#include <memory>
#include <vector>

#include "gnss/ephemeris_glonass.hpp"
#include "gnss/ephemeris_gps.hpp"
#include "gnss/ephemeris_kepler.hpp"
#include "gnss/system_time_offset.hpp"

namespace sepnav {

struct EphemerisStoreOptions {
    double gps_toe_interval_s = 7200.0;  // new LNAV data set every 2 h (toe on even hours of the week)
    GpsEphemerisOptions gps;
    GlonassEphemerisOptions glonass;
    // Galileo and BeiDou: a new data set every 2 h as well. Galileo uploads every ~100 min and its data sets are
    // valid 4 h; BeiDou refreshes hourly. A longer spacing only means fewer messages; the orbit and clock are the
    // same (nominal orbits are exactly Keplerian with J2 drifts), and one assisted set covers an orbit.
    double kepler_toe_interval_s = 7200.0;
    KeplerEphemerisOptions kepler;
};

// The constellations of a store: any may be empty.
struct StoreConstellations {
    const Constellation* gps = nullptr;
    const Constellation* glonass = nullptr;
    const Constellation* galileo = nullptr;
    const Constellation* beidou = nullptr;
};

// Truth state of one satellite at a GPS time, from the ephemeris in force (system-independent form).
struct SatTruthState {
    Eigen::Vector3d pos_m;      // Earth-fixed (WGS-84 / PZ-90 taken as coincident) at that time
    Eigen::Vector3d vel_m_s;
    double clock_s = 0.0;       // satellite clock offset to GPS time as the user corrects it (incl. TGD for GPS L1,
                                // BGD / TGD1 and the system's time offset for Galileo / BeiDou)
    double clock_drift = 0.0;
    bool valid = false;         // false when no ephemeris covers the time
};

class EphemerisStore {
public:
    EphemerisStore() = default;
    // Copies rebuild the flat lookup (it points into the maps); moves keep it (map nodes do not move).
    EphemerisStore(const EphemerisStore& o)
        : opt_(o.opt_), gps_(o.gps_), glo_(o.glo_), gal_(o.gal_), bds_(o.bds_), glo_slots_(o.glo_slots_),
          offsets_(o.offsets_)
    {
        build_grids();
    }
    EphemerisStore& operator=(const EphemerisStore& o)
    {
        if (this != &o) {
            opt_ = o.opt_;
            gps_ = o.gps_;
            glo_ = o.glo_;
            gal_ = o.gal_;
            bds_ = o.bds_;
            glo_slots_ = o.glo_slots_;
            offsets_ = o.offsets_;
            gps_grid_.clear();
            glo_grid_.clear();
            gal_grid_.clear();
            bds_grid_.clear();
            build_grids();
        }
        return *this;
    }
    EphemerisStore(EphemerisStore&&) = default;
    EphemerisStore& operator=(EphemerisStore&&) = default;
    // Generates ephemerides covering [t_start, t_end] for each satellite of the constellations given (either
    // may be empty). Throws GnssInputError on a bad span or options.
    EphemerisStore(const Constellation& gps, const Constellation& glonass, const GpsTime& t_start,
                   const GpsTime& t_end, const EphemerisStoreOptions& opt = {});
    // All four systems, with the true Galileo / BeiDou time offsets (at most one per system; a system without one
    // has offset 0). Throws GnssInputError as above, and for an offset of GPS or GLONASS or a repeated system.
    EphemerisStore(const StoreConstellations& c, const std::vector<SystemTimeOffset>& offsets,
                   const GpsTime& t_start, const GpsTime& t_end, const EphemerisStoreOptions& opt = {});

    const std::map<int, std::vector<GpsEphemeris>>& gps() const { return gps_; }
    // Every GLONASS data set of the span (makes the chains to their ends).
    const std::map<int, std::vector<GlonassEphemeris>>& glonass() const;
    const std::map<int, std::vector<KeplerEphemeris>>& galileo() const { return gal_; }
    const std::map<int, std::vector<KeplerEphemeris>>& beidou() const { return bds_; }
    const std::vector<SystemTimeOffset>& time_offsets() const { return offsets_; }
    // The system's offset from GPS time at t (0 for GPS, GLONASS, or none given).
    double time_offset_s(GnssSystem system, const GpsTime& t) const;

    // The ephemeris in force at t (nearest toe / tb), or nullptr if the satellite is unknown or t is outside the
    // generated span by more than half an interval.
    const GpsEphemeris* gps_at(int prn, const GpsTime& t) const;
    const GlonassEphemeris* glonass_at(int slot, const GpsTime& t) const;
    const KeplerEphemeris* kepler_at(GnssSystem system, int prn, const GpsTime& t) const;
    // A time up to which the selection above certainly gives, for every t' in [t, until], the data set it gives at
    // t: the next boundary between reference times (or the end of the span) less 1 ms, far beyond the rounding of
    // the selection's arithmetic (1e-10 s). t itself when there is no such promise (no data set at t, an irregular
    // list, or a boundary within 1 ms). A caller asking every epoch (the SIL publisher) asks again only after it.
    GpsTime in_force_until(GnssSystem system, int id, const GpsTime& t) const;

    SatTruthState gps_state(int prn, const GpsTime& t) const;
    SatTruthState glonass_state(int slot, const GpsTime& t) const;
    SatTruthState kepler_state(GnssSystem system, int prn, const GpsTime& t) const;
    // Any system.
    SatTruthState state(GnssSystem system, int id, const GpsTime& t) const;
    // The state at t from one given data set of this store (t need not be in its interval: nodes of an
    // interpolation segment may reach past it; GLONASS within the track's span).
    SatTruthState state_of(const GpsEphemeris& e, const GpsTime& t) const;
    SatTruthState state_of(int slot, const GlonassEphemeris& e, const GpsTime& t) const;
    SatTruthState state_of(const KeplerEphemeris& e, const GpsTime& t) const;

private:
    // Flat lookup by PRN / slot (the maps stay the public view): each list's reference times are on a regular grid,
    // so the nearest one is found by rounding instead of a search.
    struct Grid {
        const void* list = nullptr;  // the map's vector (GpsEphemeris or GlonassEphemeris), nullptr: unknown id
        GpsTime first;               // reference time of entry 0
        double step_s = 0.0;
        int count = 0;
    };
    // A GLONASS slot: its chain, taken as far as made (glo_'s list, reserved to the chain's count so pointers into
    // it stay valid), and the tracks of the data sets made so far, each made on its first query.
    struct GloSlot {
        GlonassEphemerisChain chain;
        std::vector<std::shared_ptr<const GlonassTrack>> tracks;  // index: data set; nullptr: not queried yet
    };
    static int nearest_on_grid(const Grid& g, const GpsTime& t, double half);
    void build_grids();
    // glo_[slot] made through entry k (k < the chain's count).
    const GlonassEphemeris& glonass_made_through(int slot, size_t k) const;
    void add_kepler(const Constellation& c, GnssSystem system, const GpsTime& t_start, const GpsTime& t_end);

    EphemerisStoreOptions opt_;
    std::vector<Grid> gps_grid_, glo_grid_, gal_grid_, bds_grid_;  // index: PRN / slot
    std::map<int, std::vector<GpsEphemeris>> gps_;
    mutable std::map<int, std::vector<GlonassEphemeris>> glo_;
    std::map<int, std::vector<KeplerEphemeris>> gal_, bds_;
    mutable std::map<int, GloSlot> glo_slots_;
    std::vector<SystemTimeOffset> offsets_;
};

}  // namespace sepnav
