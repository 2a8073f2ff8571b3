#include "rinex/replay.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>

#include <lcm/lcm-cpp.hpp>

#include "environment/earth_frames.hpp"
#include "lcmtypes/sepnav/nav_solution_t.hpp"
#include "lcmtypes/sepnav/trial_t.hpp"
#include "lcmtypes/sepnav_channels.h"
#include "gnss/ionosphere.hpp"
#include "gnss/text_fields.hpp"
#include "gnss/measurement_generator.hpp"
#include "rinex/station_sim.hpp"
#include "sil/in_process.hpp"
#include "sil/lcm_messages.hpp"
#include "sil/lockstep.hpp"
#include "sil/reference_fix.hpp"

extern "C" {
#include "fsw/fsw_config_table.h"
}

namespace sepnav::rinex {

ReferenceTrajectory ReferenceTrajectory::fixed(const Eigen::Vector3d& ecef_m)
{
    ReferenceTrajectory r;
    r.fixed_ = true;
    r.p_ = ecef_m;
    return r;
}

ReferenceTrajectory ReferenceTrajectory::load(const std::string& path)
{
    ReferenceTrajectory r;
    LineSource src(path);
    std::string line;
    bool first = true;
    while (src.next(line)) {
        const std::string t = trim(line);
        if (t.empty() || t[0] == '#') continue;
        const std::vector<std::string> f = split_csv(t);
        if (first && !f.empty() && !f[0].empty() && !(std::isdigit(static_cast<unsigned char>(f[0][0])) || f[0][0] == '-')) {
            first = false;  // header line of names
            continue;
        }
        first = false;
        if (f.size() != 5) src.raise("5 comma-separated values week,tow_s,x_m,y_m,z_m", t);
        const int week = parse_int(src, f[0], "a GPS week");
        const double tow = parse_double(src, f[1], "seconds of week");
        if (week < 0 || tow < 0.0 || tow >= 604800.0) src.raise("a GPS week >= 0 and 0 <= tow < 604800", t);
        Eigen::Vector3d p;
        for (int k = 0; k < 3; ++k) p[k] = parse_double(src, f[static_cast<std::size_t>(k + 2)], "an ECEF coordinate in m");
        const GpsTime gt{week, tow};
        if (!r.t_.empty() && !(gps_diff_s(gt, r.t_.back()) > 0.0)) src.raise("times increasing from line to line", t);
        r.t_.push_back(gt);
        r.r_.push_back(p);
    }
    if (r.t_.empty()) src.raise("at least one trajectory line", "end of file");
    return r;
}

bool ReferenceTrajectory::at(const GpsTime& t, Eigen::Vector3d& out) const
{
    if (fixed_) {
        out = p_;
        return true;
    }
    if (t_.empty()) return false;
    const auto it = std::lower_bound(t_.begin(), t_.end(), t,
                                     [](const GpsTime& a, const GpsTime& b) { return gps_diff_s(a, b) < 0.0; });
    if (it == t_.end()) return false;
    const std::size_t i = static_cast<std::size_t>(it - t_.begin());
    const double d = gps_diff_s(t_[i], t);
    if (std::fabs(d) < 1e-9) {
        out = r_[i];
        return true;
    }
    if (i == 0) return false;
    const double span = gps_diff_s(t_[i], t_[i - 1]);
    const double w = gps_diff_s(t, t_[i - 1]) / span;
    out = r_[i - 1] + w * (r_[i] - r_[i - 1]);
    return true;
}

Eigen::Vector3d ecef_to_enu(const Eigen::Vector3d& ref, const Eigen::Vector3d& d)
{
    const Geodetic g = ecef_to_geodetic(ref);
    const double sl = std::sin(g.lat_rad), cl = std::cos(g.lat_rad);
    const double so = std::sin(g.lon_rad), co = std::cos(g.lon_rad);
    return {-so * d.x() + co * d.y(), -sl * co * d.x() - sl * so * d.y() + cl * d.z(),
            cl * co * d.x() + cl * so * d.y() + sl * d.z()};
}

namespace {
double percentile95(std::vector<double> v)
{
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    // Nearest rank: the smallest value with at least 95 % of the samples at or below it.
    const std::size_t k = static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(v.size())));
    return v[std::max<std::size_t>(k, 1) - 1];
}
}  // namespace

ErrorStats error_stats(const std::vector<Eigen::Vector3d>& enu)
{
    ErrorStats s;
    s.n = static_cast<long>(enu.size());
    if (enu.empty()) return s;
    std::vector<double> h, v, d3;
    double se = 0, sn = 0, su = 0, me = 0, mn = 0, mu = 0;
    for (const Eigen::Vector3d& e : enu) {
        se += e.x() * e.x();
        sn += e.y() * e.y();
        su += e.z() * e.z();
        me += e.x();
        mn += e.y();
        mu += e.z();
        h.push_back(std::hypot(e.x(), e.y()));
        v.push_back(std::fabs(e.z()));
        d3.push_back(e.norm());
        s.max_3d_m = std::max(s.max_3d_m, e.norm());
    }
    const double n = static_cast<double>(enu.size());
    s.rms_e_m = std::sqrt(se / n);
    s.rms_n_m = std::sqrt(sn / n);
    s.rms_u_m = std::sqrt(su / n);
    s.rms_h_m = std::sqrt((se + sn) / n);
    s.rms_3d_m = std::sqrt((se + sn + su) / n);
    s.mean_e_m = me / n;
    s.mean_n_m = mn / n;
    s.mean_u_m = mu / n;
    s.p95_h_m = percentile95(h);
    s.p95_v_m = percentile95(v);
    s.p95_3d_m = percentile95(d3);
    return s;
}

void apply_ground_options(fsw_nav_config_t& cfg, const NavHeader& nav, double interval_s, bool have_doppler)
{
    // Through the fsw's configuration table (fsw/include/fsw/fsw_config_table.h): the keys, bounds and checks of a
    // --config file, so a value the fsw would refuse is an error here, naming the key.
    const auto set = [&cfg](const std::string& key, double v) {
        if (fsw_nav_config_set(&cfg, key.c_str(), v) != FSW_OK)
            throw std::runtime_error("replay: ground option " + key + " = " + std::to_string(v) +
                                     " refused by the fsw configuration table");
    };
    const auto get = [&cfg](const std::string& key) {
        return fsw_config_field_get(&cfg, fsw_config_field_index(key.c_str(), key.size()));
    };
    if (nav.has_iono_alpha && nav.has_iono_beta) {
        set("iono_enable", 2);  // automatic: applied while the receiver is below the ground gate
        for (int k = 0; k < 4; ++k) {
            set("iono_alpha" + std::to_string(k), nav.iono_alpha[k]);
            set("iono_beta" + std::to_string(k), nav.iono_beta[k]);
        }
    }
    set("tropo_enable", 1);
    set("tropo_model", FSW_TROPO_SAASTAMOINEN);
    set("elev_mask_rad", 10.0 * 3.14159265358979323846 / 180.0);
    // Validation and weights of a ground receiver (docs/fsw.md "Ground receivers"): RTKLIB's GDOP limit, the
    // elevation weight model with the table's a and b; a station's first epoch is already tracked (no hot mode).
    set("gdop_max", 30.0);
    set("weight_model", FSW_WEIGHT_ELEVATION);
    set("hot_s", 0.0);
    if (interval_s > 0.0) set("max_gap_s", std::max(get("max_gap_s"), 2.5 * interval_s));
    // A station file may pause for hours (the spacecraft's 10 min bound is for a receiver that is never off).
    set("max_time_jump_s", std::max(get("max_time_jump_s"), 86400.0));
    if (!have_doppler) set("pr_jump_m", 1e9);
}

NavData read_nav_files(const std::vector<std::string>& paths)
{
    NavData all;
    std::set<std::pair<int, double>> seen_gps, seen_glo, seen_gal, seen_bds;
    bool have_iono = false, have_tau = false;
    for (const std::string& p : paths) {
        NavData d = read_nav_file(p);
        if (!have_iono && d.header.has_iono_alpha && d.header.has_iono_beta) {
            for (int k = 0; k < 4; ++k) {
                all.header.iono_alpha[k] = d.header.iono_alpha[k];
                all.header.iono_beta[k] = d.header.iono_beta[k];
            }
            all.header.has_iono_alpha = all.header.has_iono_beta = have_iono = true;
        }
        if (!have_tau && d.header.has_tau_gps) {
            all.header.tau_gps_s = d.header.tau_gps_s;
            all.header.has_tau_gps = have_tau = true;
        }
        if (all.header.leap_seconds < 0) all.header.leap_seconds = d.header.leap_seconds;
        for (const SystemTimeOffset& o : d.header.time_offsets) {
            bool have = false;
            for (const SystemTimeOffset& a : all.header.time_offsets) have = have || a.system == o.system;
            if (!have) all.header.time_offsets.push_back(o);
            if (o.system == GnssSystem::Beidou && !have) all.header.beidou_offset_source = d.header.beidou_offset_source;
        }
        for (const GpsEphemeris& e : d.gps)
            if (seen_gps.insert({e.prn, e.week * 604800.0 + e.toe_s}).second) all.gps.push_back(e);
        for (const GlonassEphemeris& e : d.glonass)
            if (seen_glo.insert({e.slot, e.week * 604800.0 + e.tb_tow_s}).second) all.glonass.push_back(e);
        // Galileo: the same data set may come as I/NAV and as F/NAV (two records, one toe): both are kept apart by
        // nav_type in the key, and the replay publishes the one in force (the later in the file at a tie).
        for (const KeplerEphemeris& e : d.galileo)
            if (seen_gal.insert({e.prn * 8 + e.nav_type, e.week * 604800.0 + e.toe_s}).second) all.galileo.push_back(e);
        for (const KeplerEphemeris& e : d.beidou)
            if (seen_bds.insert({e.prn, e.week * 604800.0 + e.toe_s}).second) all.beidou.push_back(e);
        all.stats.gps += d.stats.gps;
        all.stats.glonass += d.stats.glonass;
        all.stats.galileo += d.stats.galileo;
        all.stats.beidou += d.stats.beidou;
        all.stats.other_system_records += d.stats.other_system_records;
    }
    return all;
}

namespace {

// Per satellite, its ephemerides by reference time; the one in force at t is the nearest (ties: the newer).
template <class E>
struct EphTrack {
    std::vector<E> list;
    std::vector<GpsTime> ref;
    std::size_t cur = 0;
    long published = -1;
    // Index in force at t (times must not decrease between calls).
    std::size_t select(const GpsTime& t)
    {
        while (cur + 1 < list.size() && std::fabs(gps_diff_s(t, ref[cur + 1])) <= std::fabs(gps_diff_s(t, ref[cur])))
            ++cur;
        return cur;
    }
};

GpsTime ref_time(const GpsEphemeris& e) { return GpsTime{e.week, e.toe_s}; }
GpsTime ref_time(const GlonassEphemeris& e) { return GpsTime{e.week, e.tb_tow_s}; }
GpsTime ref_time(const KeplerEphemeris& e) { return from_system_time(e.system, e.week, e.toe_s); }

template <class E>
std::map<int, EphTrack<E>> make_tracks(const std::vector<E>& v, int (*id)(const E&))
{
    std::map<int, EphTrack<E>> m;
    std::vector<E> sorted = v;
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](const E& a, const E& b) { return gps_diff_s(ref_time(a), ref_time(b)) < 0.0; });
    for (const E& e : sorted) {
        EphTrack<E>& t = m[id(e)];
        t.list.push_back(e);
        t.ref.push_back(ref_time(e));
    }
    return m;
}

int gps_id(const GpsEphemeris& e) { return e.prn; }
int glo_id(const GlonassEphemeris& e) { return e.slot; }
int kep_id(const KeplerEphemeris& e) { return e.prn; }

// A Galileo I/NAV and F/NAV set of one toe would alternate in a track (they tie in distance): the file's
// single-frequency E1 user takes I/NAV (E1-B), so F/NAV sets are kept only for a satellite that has no I/NAV one.
std::vector<KeplerEphemeris> galileo_sets(const std::vector<KeplerEphemeris>& v)
{
    std::set<int> inav;
    for (const KeplerEphemeris& e : v)
        if (e.nav_type == kNavGalInav) inav.insert(e.prn);
    std::vector<KeplerEphemeris> out;
    for (const KeplerEphemeris& e : v)
        if (e.nav_type == kNavGalInav || !inav.count(e.prn)) out.push_back(e);
    return out;
}

// Pseudoranges of m corrected for the ionosphere (Klobuchar of the header) and the troposphere (Saastamoinen) seen
// from x (the simulator's models), for the Ceres reference on ground data.
gnss_measurements_t corrected(const gnss_measurements_t& m, const EphemerisCache& eph, const Eigen::Vector3d& x,
                              const NavHeader& nav)
{
    gnss_measurements_t c = m;
    const Geodetic g = ecef_to_geodetic(x);
    if (!(g.height_m < 50e3)) return c;
    IonosphereConfig iono;
    iono.enabled = nav.has_iono_alpha && nav.has_iono_beta;
    for (int k = 0; k < 4; ++k) {
        iono.alpha[static_cast<std::size_t>(k)] = nav.iono_alpha[k];
        iono.beta[static_cast<std::size_t>(k)] = nav.iono_beta[k];
    }
    const GpsTime t{m.week, m.tow_s - 0.075};
    for (gnss_obs_t& o : c.obs) {
        Eigen::Vector3d sv;
        double f = carrier_frequency_hz(GnssSystem::Gps, 0);
        if (o.system == gnss_obs_t::SYSTEM_GPS) {
            const GpsEphemeris* e = eph.gps(o.prn);
            if (!e) continue;
            sv = gps_ephemeris_state(*e, t).pos_m;
        } else if (o.system == gnss_obs_t::SYSTEM_GALILEO || o.system == gnss_obs_t::SYSTEM_BEIDOU) {
            const GnssSystem sys = system_from_lcm(o.system);
            const KeplerEphemeris* e = eph.kepler(sys, o.prn);
            if (!e) continue;
            sv = kepler_ephemeris_state(*e, t).pos_m;
            f = carrier_frequency_hz(sys, 0, o.signal);
        } else {
            const GlonassEphemeris* e = eph.glonass(o.prn);
            if (!e) continue;
            sv = glonass_ephemeris_state(*e, t, 60.0).pos_m;
            f = carrier_frequency_hz(GnssSystem::Glonass, e->freq_channel);
        }
        const Eigen::Vector3d up(std::cos(g.lat_rad) * std::cos(g.lon_rad), std::cos(g.lat_rad) * std::sin(g.lon_rad),
                                 std::sin(g.lat_rad));
        const double el = std::asin(std::clamp(up.dot((sv - x).normalized()), -1.0, 1.0));
        o.pseudorange_m -= saastamoinen_delay_m(g.lat_rad, g.height_m, el);
        if (iono.enabled) o.pseudorange_m -= ionosphere_delay_m(iono, x, sv, m.tow_s, f, 1.0);
    }
    return c;
}

// The RINEX files as the lockstep engine's epoch source (trial 0), and the scoring of each answered epoch.
class RinexSource : public EpochSource, public LockstepObserver {
public:
    RinexSource(const ReplayOptions& opt, const NavData& nav, ReplaySummary& sum,
                const std::function<void(const ReplayEpoch&)>& on_epoch)
        : opt_(opt), nav_(nav), sum_(sum), on_epoch_(on_epoch), obs_(opt.obs_path, opt.beidou_signal),
          gps_tracks_(make_tracks<GpsEphemeris>(nav.gps, &gps_id)),
          glo_tracks_(make_tracks<GlonassEphemeris>(nav.glonass, &glo_id)),
          gal_tracks_(make_tracks<KeplerEphemeris>(galileo_sets(nav.galileo), &kep_id)),
          bds_tracks_(make_tracks<KeplerEphemeris>(nav.beidou, &kep_id))
    {
        start_.trial = 0;
        start_.event = trial_t::EVENT_START;
        start_.scenario = "replay " + opt.obs_path;
        start_.num_params = 0;
    }

    int32_t trial() const override { return 0; }
    trial_t start_message() override { return start_; }
    trial_t end_message(const LoopAccount& a) override
    {
        trial_t end = start_;
        end.event = trial_t::EVENT_END;
        end.num_epochs = a.epochs_published;
        return end;
    }

    bool next(SourceEpoch& out) override
    {
        if (!obs_.next(ep_)) return false;
        if (have_t0_ && !(gps_diff_s(ep_.time, last_time_) > 0.0))
            throw RinexError(obs_.path() + ":" + std::to_string(ep_.line) +
                             ": expected an epoch later than the previous one, got '" + std::to_string(ep_.time.week) +
                             " " + std::to_string(ep_.time.tow_s) + "'");
        if (!have_t0_) {
            t0_ = ep_.time;
            have_t0_ = true;
        }
        last_time_ = ep_.time;
        out = SourceEpoch{};
        out.index = k_;
        out.t_s = gps_diff_s(ep_.time, t0_);
        const auto utime = static_cast<int64_t>(std::llround(out.t_s * 1e6));
        // Ephemerides in force at this epoch, when they change.
        if (opt_.use_gps) publish_changed(gps_tracks_, SEPNAV_CH_GPS_EPH, ep_.time, utime, out);
        if (opt_.use_glonass) publish_changed(glo_tracks_, SEPNAV_CH_GLO_EPH, ep_.time, utime, out);
        if (opt_.use_galileo) publish_changed(gal_tracks_, SEPNAV_CH_GAL_EPH, ep_.time, utime, out);
        if (opt_.use_beidou) publish_changed(bds_tracks_, SEPNAV_CH_BDS_EPH, ep_.time, utime, out);
        // The navigation header's Galileo / BeiDou offsets from GPS time, once, with the first epoch (as the SIL
        // publishes its trial's: one reference time each).
        // An offset referenced more than two weeks from the first epoch (a mislabelled week) would carry its rate over
        // that span: it is left out and counted (the fsw then takes the offset as 0).
        if (k_ == 0)
            for (const SystemTimeOffset& o : nav_.header.time_offsets) {
                if ((o.system == GnssSystem::Galileo && !opt_.use_galileo) ||
                    (o.system == GnssSystem::Beidou && !opt_.use_beidou))
                    continue;
                if (std::fabs(gps_diff_s(o.t_ref, ep_.time)) > 2.0 * 604800.0) {
                    ++sum_.time_offsets_stale;
                    continue;
                }
                const system_time_offset_t m = to_lcm(o, utime);
                out.add(SEPNAV_CH_TIME_OFFSET, m);
                cache_.add(m);
                ++sum_.time_offsets_published;
            }
        meas_ = gnss_measurements_t{};
        meas_.utime = utime;
        meas_.trial = 0;
        meas_.epoch = k_;
        meas_.week = static_cast<int16_t>(ep_.time.week);
        meas_.tow_s = ep_.time.tow_s;
        for (const SatObservation& s : ep_.sats) {
            if (!s.has_pseudorange) continue;
            if ((s.system == 'G' && !opt_.use_gps) || (s.system == 'R' && !opt_.use_glonass) ||
                (s.system == 'E' && !opt_.use_galileo) || (s.system == 'C' && !opt_.use_beidou))
                continue;
            gnss_obs_t o{};
            o.system = s.system == 'G'   ? gnss_obs_t::SYSTEM_GPS
                       : s.system == 'R' ? gnss_obs_t::SYSTEM_GLONASS
                       : s.system == 'E' ? gnss_obs_t::SYSTEM_GALILEO
                                         : gnss_obs_t::SYSTEM_BEIDOU;
            o.prn = static_cast<int16_t>(s.prn);
            o.pseudorange_m = s.pseudorange_m;
            o.doppler_hz = s.has_doppler ? s.doppler_hz : 0.0;
            o.cn0_dbhz = static_cast<float>(s.has_cn0 ? s.cn0_dbhz : opt_.default_cn0_dbhz);
            o.signal = static_cast<int8_t>(s.signal);
            meas_.obs.push_back(o);
        }
        meas_.num_obs = static_cast<int16_t>(meas_.obs.size());
        sum_.observations += meas_.num_obs;
        out.add(SEPNAV_CH_GNSS_MEAS, meas_);
        ++k_;
        return true;
    }

    void on_epoch_done(const SourceEpoch&, bool answered, const nav_solution_t* s) override
    {
        ReplayEpoch r;
        r.epoch = sum_.epochs;
        r.time = ep_.time;
        r.num_obs = meas_.num_obs;
        r.answered = answered && s;
        if (r.answered) {
            ++sum_.answered;
            r.status = s->status;
            r.problem = s->problem;
            r.num_used = s->num_used;
            for (int i = 0; i < s->num_used && i < static_cast<int>(s->used_system.size()); ++i)
                if (s->used_system[static_cast<std::size_t>(i)] >= 1 && s->used_system[static_cast<std::size_t>(i)] <= 4)
                    ++r.used_per_system[s->used_system[static_cast<std::size_t>(i)]];
            r.fix = s->status == 0 && s->problem != nav_solution_t::PROBLEM_NONE;
            r.pos_m = Eigen::Vector3d(s->pos_ecef_m[0], s->pos_ecef_m[1], s->pos_ecef_m[2]);
            r.clock_bias_m = s->clock_bias_m;
            r.gdop = s->gdop;
            r.pdop = s->pdop;
            r.residual_rms_m = s->residual_rms_m;
            if (r.fix) {
                ++sum_.fixes;
                if (s->problem == nav_solution_t::PROBLEM_FULL) ++sum_.full_fixes;
                else ++sum_.limited_fixes;
                Eigen::Vector3d ref;
                if (opt_.reference.at(ep_.time, ref)) {
                    r.has_ref = true;
                    r.enu_m = ecef_to_enu(ref, r.pos_m - ref);
                    errors_.push_back(r.enu_m);
                }
            }
        }
        if (opt_.reference_every > 0 && sum_.epochs % opt_.reference_every == 0 && meas_.num_obs >= 4) {
            ++sum_.ceres_epochs;
            ReferenceFix f = reference_fix(meas_, cache_, ceres_prev_);
            if (f.ok && opt_.reference_ground_models)
                f = reference_fix(corrected(meas_, cache_, f.pos_ecef_m, nav_.header), cache_, f.pos_ecef_m);
            if (f.ok) {
                ++sum_.ceres_fixes;
                ceres_prev_ = f.pos_ecef_m;
                r.ceres_fix = true;
                r.ceres_pos_m = f.pos_ecef_m;
                Eigen::Vector3d ref;
                if (opt_.reference.at(ep_.time, ref)) {
                    r.ceres_has_ref = true;
                    r.ceres_enu_m = ecef_to_enu(ref, f.pos_ecef_m - ref);
                    ceres_errors_.push_back(r.ceres_enu_m);
                }
                if (r.fix) fsw_minus_ceres_.push_back(ecef_to_enu(f.pos_ecef_m, r.pos_m - f.pos_ecef_m));
            }
        }
        if (on_epoch_) on_epoch_(r);
        ++sum_.epochs;
    }

    void finish()
    {
        sum_.scored = static_cast<long>(errors_.size());
        sum_.errors = error_stats(errors_);
        sum_.ceres_errors = error_stats(ceres_errors_);
        sum_.fsw_minus_ceres = error_stats(fsw_minus_ceres_);
        sum_.obs_stats = obs_.stats();
    }

private:
    template <class E>
    void publish_changed(std::map<int, EphTrack<E>>& tracks, const char* channel, const GpsTime& t, int64_t utime,
                         SourceEpoch& out)
    {
        for (auto& [id, tr] : tracks) {
            (void)id;
            const std::size_t i = tr.select(t);
            if (static_cast<long>(i) == tr.published) continue;
            const auto m = to_lcm(tr.list[i], utime);
            out.add(channel, m);
            if (tr.list[i].health == 0) cache_.add(m);
            tr.published = static_cast<long>(i);
            ++out.ephemerides;
            ++sum_.ephemerides_published;
        }
    }

    const ReplayOptions& opt_;
    const NavData& nav_;
    ReplaySummary& sum_;
    const std::function<void(const ReplayEpoch&)>& on_epoch_;
    ObsReader obs_;
    std::map<int, EphTrack<GpsEphemeris>> gps_tracks_;
    std::map<int, EphTrack<GlonassEphemeris>> glo_tracks_;
    std::map<int, EphTrack<KeplerEphemeris>> gal_tracks_, bds_tracks_;
    EphemerisCache cache_;
    std::optional<Eigen::Vector3d> ceres_prev_;
    std::vector<Eigen::Vector3d> errors_, ceres_errors_, fsw_minus_ceres_;
    trial_t start_{};
    ObsEpoch ep_;
    gnss_measurements_t meas_{};
    GpsTime t0_, last_time_;
    bool have_t0_ = false;
    int64_t k_ = 0;
};

}  // namespace

ReplaySummary run_replay(const ReplayOptions& opt, const std::function<void(const ReplayEpoch&)>& on_epoch)
{
    using Clock = std::chrono::steady_clock;
    const auto t_start = Clock::now();
    ReplaySummary sum;
    const NavData nav = read_nav_files(opt.nav_paths);
    sum.gps_ephemerides = static_cast<long>(nav.gps.size());
    sum.glonass_ephemerides = static_cast<long>(nav.glonass.size());
    sum.galileo_ephemerides = static_cast<long>(nav.galileo.size());
    sum.beidou_ephemerides = static_cast<long>(nav.beidou.size());
    RinexSource source(opt, nav, sum, on_epoch);

    // The fsw: the adapter in this process on a local bus, or an fsw_node answering on another URL.
    const bool in_process = opt.lcm_url.empty() || opt.lcm_url.rfind("memq://", 0) == 0;
    std::unique_ptr<InProcessLoop> loop;
    std::unique_ptr<lcm::LCM> lc;
    std::unique_ptr<Bus> bus;
    LoopBus where;
    if (in_process) {
        InProcessOptions io;
        io.fsw = &opt.fsw;
        io.assessor = false;
        loop = std::make_unique<InProcessLoop>(io);
        where = loop->bus();
    } else {
        lc = std::make_unique<lcm::LCM>(opt.lcm_url);
        if (!lc->good()) throw std::runtime_error("replay: cannot open LCM '" + opt.lcm_url + "'");
        bus = Bus::over(*lc);
        where.bus = bus.get();
    }
    LockstepOptions lo;
    lo.answer = AnswerSignal::Solution;
    lo.timeout_s = opt.timeout_s;
    lo.max_consecutive_missed = opt.max_consecutive_missed;
    lo.await_result = false;
    lo.name = "replay";
    LockstepEngine engine(where, lo);
    LockstepRun run;
    try {
        run = engine.run(source, &source);
    } catch (const PeerLost& e) {
        throw std::runtime_error(std::string("replay: ") + e.what());
    }
    if (run.account.stopped_early) throw std::runtime_error("replay: " + run.account.stop_reason);
    source.finish();
    sum.fixes_per_epoch = sum.epochs > 0 ? static_cast<double>(sum.fixes) / static_cast<double>(sum.epochs) : 0.0;
    sum.wall_s = std::chrono::duration<double>(Clock::now() - t_start).count();
    return sum;
}

}  // namespace sepnav::rinex
