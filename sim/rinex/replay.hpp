// Replay of RINEX files through the flight module: the navigation files' ephemerides (GPS, GLONASS, Galileo, BeiDou
// on SEPNAV_GPS_EPH / GLO_EPH / GAL_EPH / BDS_EPH), the header's Galileo / BeiDou offsets from GPS time (once, on
// SEPNAV_TIME_OFFSET) and the observation file's epochs are published as the contract's messages (docs/icd.md) in
// lockstep with the fsw (the fsw LCM adapter in this process on memq://, or an fsw_node on another LCM URL), and
// every epoch's nav_solution_t is scored against a reference (a fixed ECEF point or a trajectory file):
// east/north/up error, RMS and 95th percentile, fixes per epoch. See docs/replay.md.
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <string>
#include <vector>

#include "gnss/gps_time.hpp"
#include "rinex/rinex_nav.hpp"
#include "rinex/rinex_obs.hpp"

extern "C" {
#include "fsw/fsw_nav.h"
}

namespace sepnav::rinex {

// Reference trajectory: `week,tow_s,x_m,y_m,z_m` lines (WGS-84 ECEF; '#' comments and one optional header line
// of names), increasing time, interpolated linearly; outside its span an epoch has no reference.
class ReferenceTrajectory {
public:
    ReferenceTrajectory() = default;
    static ReferenceTrajectory fixed(const Eigen::Vector3d& ecef_m);
    static ReferenceTrajectory load(const std::string& path);
    bool empty() const { return !fixed_ && t_.empty(); }
    bool at(const GpsTime& t, Eigen::Vector3d& r) const;

private:
    bool fixed_ = false;
    Eigen::Vector3d p_ = Eigen::Vector3d::Zero();
    std::vector<GpsTime> t_;
    std::vector<Eigen::Vector3d> r_;
};

struct ReplayOptions {
    std::string obs_path;
    std::vector<std::string> nav_paths;
    ReferenceTrajectory reference;        // empty: not scored
    std::string lcm_url;                  // empty or memq://: the fsw adapter in this process
    fsw_nav_config_t fsw{};               // configuration of the in-process fsw (after ground_options)
    double timeout_s = 2.0;               // lockstep wait per epoch
    int max_consecutive_missed = 5;       // the fsw is not answering: the replay fails
    double default_cn0_dbhz = 45.0;       // for observations without S1 / SSI
    bool use_gps = true, use_glonass = true, use_galileo = true, use_beidou = true;
    BeidouSignal beidou_signal = BeidouSignal::B1I;  // which BeiDou codes of the file are read (B1I or B1C)
    // The Ceres reference solution (sim/sil/reference_fix.hpp: the simulator's propagators, no fsw code) on every
    // Nth epoch, scored like the fsw's fixes; 0 off. With ground_models its pseudoranges are first corrected by the
    // simulator's Klobuchar (header coefficients) and Saastamoinen at the previous reference position.
    int reference_every = 0;
    bool reference_ground_models = true;
};

// Settings a ground receiver's data needs on top of cfg: Klobuchar from the navigation header (when it has
// alpha and beta; automatic: only below the fsw's ground gate), the Saastamoinen troposphere, a 10 deg elevation
// mask (also only below the gate), an inter-epoch gap that the file's interval does not break, and, without
// Doppler in the file, no Doppler-predicted pseudorange jump test (the Doppler that would predict it is missing).
void apply_ground_options(fsw_nav_config_t& cfg, const NavHeader& nav, double interval_s, bool have_doppler);

struct ReplayEpoch {
    long epoch = 0;
    GpsTime time;
    int num_obs = 0;
    bool answered = false;     // a nav_solution_t came back
    int status = 0;
    int problem = 0;
    int num_used = 0;
    int used_per_system[5] = {0, 0, 0, 0, 0};  // satellites of the fix by gnss_obs_t::SYSTEM_* (1 GPS .. 4 BeiDou)
    bool fix = false;
    Eigen::Vector3d pos_m = Eigen::Vector3d::Zero();
    double clock_bias_m = 0.0, gdop = 0.0, pdop = 0.0, residual_rms_m = 0.0;
    bool has_ref = false;
    Eigen::Vector3d enu_m = Eigen::Vector3d::Zero();  // fix minus reference, local east/north/up at the reference
    bool ceres_fix = false;    // the Ceres reference solution was computed and converged this epoch
    Eigen::Vector3d ceres_pos_m = Eigen::Vector3d::Zero();
    bool ceres_has_ref = false;
    Eigen::Vector3d ceres_enu_m = Eigen::Vector3d::Zero();
};

struct ErrorStats {
    long n = 0;
    double rms_e_m = 0, rms_n_m = 0, rms_u_m = 0, rms_h_m = 0, rms_3d_m = 0;
    double p95_h_m = 0, p95_v_m = 0, p95_3d_m = 0;
    double max_3d_m = 0;
    double mean_e_m = 0, mean_n_m = 0, mean_u_m = 0;
};
ErrorStats error_stats(const std::vector<Eigen::Vector3d>& enu);

struct ReplaySummary {
    long epochs = 0, answered = 0, fixes = 0, full_fixes = 0, limited_fixes = 0, scored = 0;
    long observations = 0;
    long gps_ephemerides = 0, glonass_ephemerides = 0, galileo_ephemerides = 0, beidou_ephemerides = 0;
    long ephemerides_published = 0;
    long time_offsets_published = 0;  // Galileo / BeiDou offsets from GPS time (SEPNAV_TIME_OFFSET), at the first epoch
    long time_offsets_stale = 0;      // ... left out: referenced more than two weeks from the first epoch
    double fixes_per_epoch = 0.0;
    ErrorStats errors;
    long ceres_epochs = 0, ceres_fixes = 0;
    ErrorStats ceres_errors;         // the Ceres solution against the reference
    ErrorStats fsw_minus_ceres;      // ENU of fsw fix minus Ceres fix where both exist
    ObsStats obs_stats;
    double wall_s = 0.0;
};

// Runs the replay; on_epoch (optional) sees every epoch as it is scored. Throws RinexError for bad files and
// std::runtime_error when the fsw does not answer (max_consecutive_missed timeouts in a row). The lockstep loop is
// sim/sil's engine (sil/lockstep.hpp) with these files as its epoch source.
ReplaySummary run_replay(const ReplayOptions& opt, const std::function<void(const ReplayEpoch&)>& on_epoch = {});

// Reads and merges the navigation files (header values from the first file that has them; a Galileo or BeiDou time
// offset from the first file that has one of that system).
NavData read_nav_files(const std::vector<std::string>& paths);

// ENU components of d at the geodetic position of ref.
Eigen::Vector3d ecef_to_enu(const Eigen::Vector3d& ref, const Eigen::Vector3d& d);

}  // namespace sepnav::rinex
