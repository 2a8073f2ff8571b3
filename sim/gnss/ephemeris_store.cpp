#include "gnss/ephemeris_store.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "gnss/input_error.hpp"

namespace sepnav {

namespace {

// Index of the entry whose reference time is nearest t, or -1 if t is more than `half` from all of them.
template <typename T, typename RefTime>
int nearest(const std::vector<T>& v, const GpsTime& t, double half, RefTime ref)
{
    int best = -1;
    double best_d = 0.0;
    for (size_t k = 0; k < v.size(); ++k) {
        const double d = std::fabs(gps_diff_s(t, ref(v[k])));
        // Ties (exactly on a boundary) go to the later data set, as a receiver switches to the new upload.
        if (best < 0 || d < best_d || (d == best_d)) {
            best = static_cast<int>(k);
            best_d = d;
        }
    }
    if (best >= 0 && best_d > half + 1e-9) return -1;
    return best;
}

}  // namespace

EphemerisStore::EphemerisStore(const Constellation& gps, const Constellation& glonass, const GpsTime& t_start,
                               const GpsTime& t_end, const EphemerisStoreOptions& opt)
    : EphemerisStore(StoreConstellations{&gps, &glonass, nullptr, nullptr}, {}, t_start, t_end, opt)
{
}

EphemerisStore::EphemerisStore(const StoreConstellations& c, const std::vector<SystemTimeOffset>& offsets,
                               const GpsTime& t_start, const GpsTime& t_end, const EphemerisStoreOptions& opt)
    : opt_(opt), offsets_(offsets)
{
    static const Constellation kNone;
    const Constellation& gps = c.gps ? *c.gps : kNone;
    const Constellation& glonass = c.glonass ? *c.glonass : kNone;
    for (size_t i = 0; i < offsets_.size(); ++i) {
        const GnssSystem sys = offsets_[i].system;
        if (sys != GnssSystem::Galileo && sys != GnssSystem::Beidou)
            throw GnssInputError("ephemeris store: a time offset for system " + std::to_string(static_cast<int>(sys)) +
                                 " (only Galileo and BeiDou have one)");
        for (size_t j = 0; j < i; ++j)
            if (offsets_[j].system == sys)
                throw GnssInputError("ephemeris store: two time offsets for system " +
                                     std::to_string(static_cast<int>(sys)));
    }
    const double span = gps_diff_s(t_end, t_start);
    if (!(span >= 0.0 && span <= 30.0 * 86400.0))
        throw GnssInputError("ephemeris span " + std::to_string(span) + " s outside [0, 30 days]");
    const double gi = opt.gps_toe_interval_s;
    if (!(gi >= 960.0 && gi <= 14400.0 && std::fmod(gi, 16.0) == 0.0))
        throw GnssInputError("gps_toe_interval_s " + std::to_string(gi) +
                             " must be a multiple of 16 s (toe scale factor) in [960, 14400]");
    for (const SatelliteRecord& s : gps.sats) {
        if (s.system != GnssSystem::Gps) throw GnssInputError("GPS constellation holds a non-GPS satellite");
        // toe on the grid of the week nearest t_start, through the one nearest t_end.
        const GpsTime week0{t_start.week, 0.0};
        GpsTime toe = gps_add_s(week0, std::floor(t_start.tow_s / gi + 0.5) * gi);
        std::vector<GpsEphemeris>& list = gps_[s.id];
        while (true) {
            list.push_back(make_gps_ephemeris(s, toe, opt.gps));
            if (gps_diff_s(toe, t_end) + 0.5 * gi > 0.0) break;
            toe = gps_add_s(toe, gi);
        }
    }
    for (const SatelliteRecord& s : glonass.sats) {
        if (s.system != GnssSystem::Glonass)
            throw GnssInputError("GLONASS constellation holds a non-GLONASS satellite");
        GloSlot slot{GlonassEphemerisChain(s, t_start, t_end, opt.glonass), {}};
        slot.tracks.resize(static_cast<size_t>(slot.chain.count()));
        glo_slots_.insert_or_assign(s.id, std::move(slot));
        glo_[s.id].clear();  // (build_grids reserves it)
    }
    const double ki = opt.kepler_toe_interval_s;
    if ((c.galileo || c.beidou) && !(ki >= 600.0 && ki <= 14400.0 && std::fmod(ki, 60.0) == 0.0))
        throw GnssInputError("kepler_toe_interval_s " + std::to_string(ki) +
                             " must be a multiple of 60 s (the Galileo toe scale) in [600, 14400]");
    if (c.galileo) add_kepler(*c.galileo, GnssSystem::Galileo, t_start, t_end);
    if (c.beidou) add_kepler(*c.beidou, GnssSystem::Beidou, t_start, t_end);
    build_grids();
}

void EphemerisStore::add_kepler(const Constellation& c, GnssSystem system, const GpsTime& t_start,
                                const GpsTime& t_end)
{
    const double ki = opt_.kepler_toe_interval_s;
    auto& map = system == GnssSystem::Galileo ? gal_ : bds_;
    for (const SatelliteRecord& s : c.sats) {
        if (s.system != system)
            throw GnssInputError(std::string(system == GnssSystem::Galileo ? "Galileo" : "BeiDou") +
                                 " constellation holds a satellite of another system (id " + std::to_string(s.id) + ")");
        // toe on the grid of the system's own week, nearest t_start through the one nearest t_end: BDT is 14 s
        // behind GPS time, and BeiDou's toe is broadcast in units of 8 s (BDS-SIS-ICD-B1I 5.2.4.11; MGA-BDS-EPH
        // carries it so), so a GPS-grid toe (BDT 7186 s) could not be sent.
        const SystemTime s0 = to_system_time(system, t_start);
        double sow = std::floor(s0.sow_s / ki + 0.5) * ki;
        int week = s0.week;
        if (sow >= kSecondsPerGpsWeek) {  // rounded up to the next week's start
            sow -= kSecondsPerGpsWeek;
            ++week;
        }
        GpsTime toe = from_system_time(system, week, sow);
        std::vector<KeplerEphemeris>& list = map[s.id];
        while (true) {
            list.push_back(make_kepler_ephemeris(s, toe, opt_.kepler));
            if (gps_diff_s(toe, t_end) + 0.5 * ki > 0.0) break;
            toe = gps_add_s(toe, ki);
        }
    }
}

double EphemerisStore::time_offset_s(GnssSystem system, const GpsTime& t) const
{
    for (const SystemTimeOffset& o : offsets_)
        if (o.system == system) return o.at(t);
    return 0.0;
}

namespace {

// The grid of a list's reference times, or step 0 when they are not equally spaced (then the search is used).
template <typename T, typename RefTime>
void grid_of(const std::vector<T>& v, RefTime ref, GpsTime& first, double& step)
{
    first = ref(v.front());
    step = v.size() > 1 ? gps_diff_s(ref(v[1]), first) : 1.0;
    for (size_t k = 1; k < v.size(); ++k)
        if (!(step > 0.0) || gps_diff_s(ref(v[k]), first) != static_cast<double>(k) * step) step = 0.0;
}

GpsTime gps_ref(const GpsEphemeris& e) { return GpsTime{e.week, e.toe_s}; }
GpsTime kep_ref(const KeplerEphemeris& e) { return from_system_time(e.system, e.week, e.toe_s); }

}  // namespace

void EphemerisStore::build_grids()
{
    auto fill = [](auto& map, std::vector<Grid>& grids, auto ref) {
        for (const auto& [id, list] : map) {
            if (id < 0 || id > 1024 || list.empty()) continue;
            if (grids.size() <= static_cast<size_t>(id)) grids.resize(static_cast<size_t>(id) + 1);
            Grid& g = grids[static_cast<size_t>(id)];
            g.list = &list;
            g.count = static_cast<int>(list.size());
            grid_of(list, ref, g.first, g.step_s);
        }
    };
    fill(gps_, gps_grid_, gps_ref);
    // GLONASS: the grid of the chain's tb times (its data sets are made later, into the reserved list).
    for (auto& [id, slot] : glo_slots_) {
        const std::vector<GpsTime>& tbs = slot.chain.tbs();
        if (id < 0 || id > 1024 || tbs.empty()) continue;
        std::vector<GlonassEphemeris>& list = glo_[id];
        list.reserve(tbs.size());
        if (glo_grid_.size() <= static_cast<size_t>(id)) glo_grid_.resize(static_cast<size_t>(id) + 1);
        Grid& g = glo_grid_[static_cast<size_t>(id)];
        g.list = &list;
        g.count = static_cast<int>(tbs.size());
        grid_of(tbs, [](const GpsTime& t) { return t; }, g.first, g.step_s);
    }
    fill(gal_, gal_grid_, kep_ref);
    fill(bds_, bds_grid_, kep_ref);
}

// Same answer as nearest(): the entry with the nearest reference time, ties to the later one, -1 beyond half.
int EphemerisStore::nearest_on_grid(const Grid& g, const GpsTime& t, double half)
{
    const double x = gps_diff_s(t, g.first) / g.step_s;
    double k = std::floor(x + 0.5);
    if (k < 0.0) k = 0.0;
    if (k > g.count - 1) k = g.count - 1;
    const double d = std::fabs(gps_diff_s(t, g.first) - k * g.step_s);
    return d > half + 1e-9 ? -1 : static_cast<int>(k);
}

GpsTime EphemerisStore::in_force_until(GnssSystem system, int id, const GpsTime& t) const
{
    const std::vector<Grid>* grids = nullptr;
    double half = 0.0;
    switch (system) {
    case GnssSystem::Gps: grids = &gps_grid_; half = 0.5 * opt_.gps_toe_interval_s; break;
    case GnssSystem::Glonass: grids = &glo_grid_; half = 0.5 * opt_.glonass.tb_interval_s; break;
    case GnssSystem::Galileo: grids = &gal_grid_; half = 0.5 * opt_.kepler_toe_interval_s; break;
    case GnssSystem::Beidou: grids = &bds_grid_; half = 0.5 * opt_.kepler_toe_interval_s; break;
    }
    if (!grids || id < 0 || static_cast<size_t>(id) >= grids->size()) return t;
    const Grid& g = (*grids)[static_cast<size_t>(id)];
    if (!g.list || !(g.step_s > 0.0)) return t;
    const int k = nearest_on_grid(g, t, half);
    if (k < 0) return t;
    // Entry k gives way to k + 1 at half a step past its reference time, and (the last, or with half < step / 2)
    // to nothing once more than `half` past it.
    const double kd = static_cast<double>(k);
    double boundary_s = kd * g.step_s + half;
    if (k + 1 < g.count) boundary_s = std::min(boundary_s, (kd + 0.5) * g.step_s);
    constexpr double kMarginS = 1e-3;
    const double until_s = boundary_s - kMarginS;
    return until_s > gps_diff_s(t, g.first) ? gps_add_s(g.first, until_s) : t;
}

const GpsEphemeris* EphemerisStore::gps_at(int prn, const GpsTime& t) const
{
    const Grid* g = (prn >= 0 && static_cast<size_t>(prn) < gps_grid_.size()) ? &gps_grid_[static_cast<size_t>(prn)] : nullptr;
    if (!g || !g->list) return nullptr;
    const auto& list = *static_cast<const std::vector<GpsEphemeris>*>(g->list);
    const double half = 0.5 * opt_.gps_toe_interval_s;
    const int k = g->step_s > 0.0 ? nearest_on_grid(*g, t, half) : nearest(list, t, half, gps_ref);
    return k < 0 ? nullptr : &list[static_cast<size_t>(k)];
}

const GlonassEphemeris* EphemerisStore::glonass_at(int slot, const GpsTime& t) const
{
    const Grid* g = (slot >= 0 && static_cast<size_t>(slot) < glo_grid_.size()) ? &glo_grid_[static_cast<size_t>(slot)] : nullptr;
    if (!g || !g->list) return nullptr;
    const double half = 0.5 * opt_.glonass.tb_interval_s;
    const int k = g->step_s > 0.0 ? nearest_on_grid(*g, t, half)
                                  : nearest(glo_slots_.at(slot).chain.tbs(), t, half, [](const GpsTime& tb) { return tb; });
    if (k < 0) return nullptr;
    // Already made (the usual case): no map lookup on the per-epoch path.
    const auto& list = *static_cast<const std::vector<GlonassEphemeris>*>(g->list);
    return static_cast<size_t>(k) < list.size() ? &list[static_cast<size_t>(k)]
                                                : &glonass_made_through(slot, static_cast<size_t>(k));
}

const GlonassEphemeris& EphemerisStore::glonass_made_through(int slot, size_t k) const
{
    std::vector<GlonassEphemeris>& list = glo_.at(slot);
    GlonassEphemerisChain& chain = glo_slots_.at(slot).chain;
    // Within the capacity reserved for the chain's count: no reallocation, the pointers given out stay valid.
    while (list.size() <= k) list.push_back(chain.next());
    return list[k];
}

const std::map<int, std::vector<GlonassEphemeris>>& EphemerisStore::glonass() const
{
    for (const auto& [slot, s] : glo_slots_)
        if (s.chain.count() > 0) glonass_made_through(slot, static_cast<size_t>(s.chain.count() - 1));
    return glo_;
}

const KeplerEphemeris* EphemerisStore::kepler_at(GnssSystem system, int prn, const GpsTime& t) const
{
    const std::vector<Grid>& grids = system == GnssSystem::Galileo ? gal_grid_ : bds_grid_;
    if (system != GnssSystem::Galileo && system != GnssSystem::Beidou) return nullptr;
    const Grid* g = (prn >= 0 && static_cast<size_t>(prn) < grids.size()) ? &grids[static_cast<size_t>(prn)] : nullptr;
    if (!g || !g->list) return nullptr;
    const auto& list = *static_cast<const std::vector<KeplerEphemeris>*>(g->list);
    const double half = 0.5 * opt_.kepler_toe_interval_s;
    const int k = g->step_s > 0.0 ? nearest_on_grid(*g, t, half) : nearest(list, t, half, kep_ref);
    return k < 0 ? nullptr : &list[static_cast<size_t>(k)];
}

SatTruthState EphemerisStore::state_of(const KeplerEphemeris& e, const GpsTime& t) const
{
    SatTruthState out;
    const KeplerSatState s = kepler_ephemeris_state(e, t);
    out.pos_m = s.pos_m;
    out.vel_m_s = s.vel_m_s;
    // against GPS time: (satellite - system) + (system - GPS); the offset's rate (< 1e-9) is in the drift too
    out.clock_s = kepler_single_frequency_clock_s(e, s) + time_offset_s(e.system, t);
    double rate = 0.0;
    for (const SystemTimeOffset& o : offsets_)
        if (o.system == e.system) rate = o.a1;
    out.clock_drift = s.clock_drift + rate;
    out.valid = true;
    return out;
}

SatTruthState EphemerisStore::kepler_state(GnssSystem system, int prn, const GpsTime& t) const
{
    const KeplerEphemeris* e = kepler_at(system, prn, t);
    return e ? state_of(*e, t) : SatTruthState{};
}

SatTruthState EphemerisStore::state(GnssSystem system, int id, const GpsTime& t) const
{
    switch (system) {
    case GnssSystem::Gps: return gps_state(id, t);
    case GnssSystem::Glonass: return glonass_state(id, t);
    case GnssSystem::Galileo:
    case GnssSystem::Beidou: return kepler_state(system, id, t);
    }
    return SatTruthState{};
}

SatTruthState EphemerisStore::state_of(const GpsEphemeris& e, const GpsTime& t) const
{
    SatTruthState out;
    const GpsSatState s = gps_ephemeris_state(e, t);
    out.pos_m = s.pos_m;
    out.vel_m_s = s.vel_m_s;
    out.clock_s = gps_l1_clock_s(e, s);
    out.clock_drift = s.clock_drift;
    out.valid = true;
    return out;
}

SatTruthState EphemerisStore::state_of(int slot, const GlonassEphemeris& e, const GpsTime& t) const
{
    const auto& list = glo_.at(slot);
    const size_t k = static_cast<size_t>(&e - list.data());
    if (k >= list.size()) throw GnssInputError("GLONASS data set not of slot " + std::to_string(slot));
    std::shared_ptr<const GlonassTrack>& track = glo_slots_.at(slot).tracks[k];
    if (!track) track = std::make_shared<const GlonassTrack>(e, opt_.glonass.step_s, 0.5 * opt_.glonass.tb_interval_s + 60.0);
    const GlonassSatState s = track->state(t);
    SatTruthState out;
    out.pos_m = s.pos_m;
    out.vel_m_s = s.vel_m_s;
    out.clock_s = s.clock_s;
    out.clock_drift = s.clock_drift;
    out.valid = true;
    return out;
}

SatTruthState EphemerisStore::gps_state(int prn, const GpsTime& t) const
{
    const GpsEphemeris* e = gps_at(prn, t);
    return e ? state_of(*e, t) : SatTruthState{};
}

SatTruthState EphemerisStore::glonass_state(int slot, const GpsTime& t) const
{
    const GlonassEphemeris* e = glonass_at(slot, t);
    return e ? state_of(slot, *e, t) : SatTruthState{};
}

}  // namespace sepnav
