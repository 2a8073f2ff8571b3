#include "sil/lcm_messages.hpp"

#include <stdexcept>
#include <string>

namespace sepnav {

gps_ephemeris_t to_lcm(const GpsEphemeris& e, int64_t utime)
{
    gps_ephemeris_t m{};
    m.utime = utime;
    m.prn = static_cast<int16_t>(e.prn);
    m.week = static_cast<int16_t>(e.week);
    m.toe_s = e.toe_s;
    m.toc_s = e.toc_s;
    m.sqrt_a = e.sqrt_a;
    m.e = e.e;
    m.i0 = e.i0;
    m.omega0 = e.omega0;
    m.omega = e.omega;
    m.m0 = e.m0;
    m.delta_n = e.delta_n;
    m.idot = e.idot;
    m.omega_dot = e.omega_dot;
    m.cuc = e.cuc;
    m.cus = e.cus;
    m.cic = e.cic;
    m.cis = e.cis;
    m.crc = e.crc;
    m.crs = e.crs;
    m.af0 = e.af0;
    m.af1 = e.af1;
    m.af2 = e.af2;
    m.tgd_s = e.tgd_s;
    m.iode = static_cast<int16_t>(e.iode);
    m.health = static_cast<int8_t>(e.health);
    m.ura_m = e.ura_m;
    m.fit_interval_s = e.fit_interval_s;
    return m;
}

glonass_ephemeris_t to_lcm(const GlonassEphemeris& e, int64_t utime)
{
    glonass_ephemeris_t m{};
    m.utime = utime;
    m.slot = static_cast<int16_t>(e.slot);
    m.freq_channel = static_cast<int8_t>(e.freq_channel);
    m.week = static_cast<int16_t>(e.week);
    m.tb_tow_s = e.tb_tow_s;
    for (int k = 0; k < 3; ++k) {
        m.pos_m[k] = e.pos_m[k];
        m.vel_m_s[k] = e.vel_m_s[k];
        m.acc_m_s2[k] = e.acc_m_s2[k];
    }
    m.tau_n_s = e.tau_n_s;
    m.gamma_n = e.gamma_n;
    m.tau_gps_s = e.tau_gps_s;
    m.health = static_cast<int8_t>(e.health);
    return m;
}

kepler_ephemeris_t to_lcm(const KeplerEphemeris& e, int64_t utime)
{
    kepler_ephemeris_t m{};
    m.utime = utime;
    m.system = to_lcm(e.system);
    m.prn = static_cast<int16_t>(e.prn);
    m.nav_type = static_cast<int8_t>(e.nav_type);
    m.week = static_cast<int16_t>(e.week);
    m.toe_s = e.toe_s;
    m.toc_s = e.toc_s;
    m.sqrt_a = e.sqrt_a;
    m.e = e.e;
    m.i0 = e.i0;
    m.omega0 = e.omega0;
    m.omega = e.omega;
    m.m0 = e.m0;
    m.delta_n = e.delta_n;
    m.idot = e.idot;
    m.omega_dot = e.omega_dot;
    m.cuc = e.cuc;
    m.cus = e.cus;
    m.cic = e.cic;
    m.cis = e.cis;
    m.crc = e.crc;
    m.crs = e.crs;
    m.af0 = e.af0;
    m.af1 = e.af1;
    m.af2 = e.af2;
    m.tgd1_s = e.tgd1_s;
    m.tgd2_s = e.tgd2_s;
    m.iod = static_cast<int16_t>(e.iod);
    m.iodc = static_cast<int16_t>(e.iodc);
    m.health = static_cast<int8_t>(e.health);
    m.accuracy_m = e.accuracy_m;
    return m;
}

system_time_offset_t to_lcm(const SystemTimeOffset& o, int64_t utime)
{
    system_time_offset_t m{};
    m.utime = utime;
    m.system = to_lcm(o.system);
    const SystemTime st = to_system_time(o.system, o.t_ref);
    m.week = static_cast<int16_t>(st.week);
    m.t_ref_s = st.sow_s;
    m.a0_s = o.a0_s;
    m.a1 = o.a1;
    return m;
}

int8_t to_lcm(GnssSystem s)
{
    switch (s) {
    case GnssSystem::Gps: return gnss_obs_t::SYSTEM_GPS;
    case GnssSystem::Glonass: return gnss_obs_t::SYSTEM_GLONASS;
    case GnssSystem::Galileo: return gnss_obs_t::SYSTEM_GALILEO;
    case GnssSystem::Beidou: return gnss_obs_t::SYSTEM_BEIDOU;
    }
    throw std::invalid_argument("to_lcm: no gnss_obs_t system code for GnssSystem " + std::to_string(static_cast<int>(s)));
}

gnss_measurements_t to_lcm(const GnssEpoch& ep, int64_t utime, int32_t trial, int64_t epoch)
{
    gnss_measurements_t m{};
    m.utime = utime;
    m.trial = trial;
    m.epoch = epoch;
    m.week = static_cast<int16_t>(ep.receiver_time.week);
    m.tow_s = ep.receiver_time.tow_s;
    m.num_obs = static_cast<int16_t>(ep.obs.size());
    m.obs.reserve(ep.obs.size());
    for (const auto& o : ep.obs) {
        gnss_obs_t g{};
        g.system = to_lcm(o.system);
        g.prn = static_cast<int16_t>(o.id);
        g.pseudorange_m = o.pseudorange_m;
        g.doppler_hz = o.doppler_hz;
        g.cn0_dbhz = static_cast<float>(o.cn0_dbhz);
        g.signal = static_cast<int8_t>(o.signal);
        m.obs.push_back(g);
    }
    return m;
}

attitude_t to_lcm(const SixDofSample& s, const StateEcef& ecef, int64_t utime, int32_t trial)
{
    attitude_t a{};
    a.utime = utime;
    a.trial = trial;
    a.q_eci_body[0] = s.q_eci_body.w();
    a.q_eci_body[1] = s.q_eci_body.x();
    a.q_eci_body[2] = s.q_eci_body.y();
    a.q_eci_body[3] = s.q_eci_body.z();
    for (int k = 0; k < 3; ++k) {
        a.omega_body_rad_s[k] = s.omega_b[k];
        a.r_eci_m[k] = s.r_eci_m[k];
        a.v_eci_m_s[k] = s.v_eci_m_s[k];
        a.r_ecef_m[k] = ecef.r_m[k];
        a.v_ecef_m_s[k] = ecef.v_m_s[k];
    }
    a.angle_of_attack_rad = s.angle_of_attack_rad;
    a.altitude_m = s.altitude_m;
    return a;
}

GpsEphemeris from_lcm(const gps_ephemeris_t& m)
{
    GpsEphemeris e;
    e.prn = m.prn;
    e.week = m.week;
    e.toe_s = m.toe_s;
    e.toc_s = m.toc_s;
    e.sqrt_a = m.sqrt_a;
    e.e = m.e;
    e.i0 = m.i0;
    e.omega0 = m.omega0;
    e.omega = m.omega;
    e.m0 = m.m0;
    e.delta_n = m.delta_n;
    e.idot = m.idot;
    e.omega_dot = m.omega_dot;
    e.cuc = m.cuc;
    e.cus = m.cus;
    e.cic = m.cic;
    e.cis = m.cis;
    e.crc = m.crc;
    e.crs = m.crs;
    e.af0 = m.af0;
    e.af1 = m.af1;
    e.af2 = m.af2;
    e.tgd_s = m.tgd_s;
    e.iode = m.iode;
    e.health = m.health;
    e.ura_m = m.ura_m;
    e.fit_interval_s = m.fit_interval_s;
        return e;
}

GnssSystem system_from_lcm(int8_t code)
{
    switch (code) {
    case gnss_obs_t::SYSTEM_GPS: return GnssSystem::Gps;
    case gnss_obs_t::SYSTEM_GLONASS: return GnssSystem::Glonass;
    case gnss_obs_t::SYSTEM_GALILEO: return GnssSystem::Galileo;
    case gnss_obs_t::SYSTEM_BEIDOU: return GnssSystem::Beidou;
    default: break;
    }
    throw std::invalid_argument("unknown gnss_obs_t system code " + std::to_string(code));
}

KeplerEphemeris from_lcm(const kepler_ephemeris_t& m)
{
    KeplerEphemeris e;
    e.system = system_from_lcm(m.system);
    if (e.system != GnssSystem::Galileo && e.system != GnssSystem::Beidou)
        throw std::invalid_argument("kepler_ephemeris_t of system " + std::to_string(m.system) +
                                    ": only Galileo and BeiDou");
    e.prn = m.prn;
    e.nav_type = m.nav_type;
    e.week = m.week;
    e.toe_s = m.toe_s;
    e.toc_s = m.toc_s;
    e.sqrt_a = m.sqrt_a;
    e.e = m.e;
    e.i0 = m.i0;
    e.omega0 = m.omega0;
    e.omega = m.omega;
    e.m0 = m.m0;
    e.delta_n = m.delta_n;
    e.idot = m.idot;
    e.omega_dot = m.omega_dot;
    e.cuc = m.cuc;
    e.cus = m.cus;
    e.cic = m.cic;
    e.cis = m.cis;
    e.crc = m.crc;
    e.crs = m.crs;
    e.af0 = m.af0;
    e.af1 = m.af1;
    e.af2 = m.af2;
    e.tgd1_s = m.tgd1_s;
    e.tgd2_s = m.tgd2_s;
    e.iod = m.iod;
    e.iodc = m.iodc;
    e.health = m.health;
    e.accuracy_m = m.accuracy_m;
    return e;
}

SystemTimeOffset from_lcm(const system_time_offset_t& m)
{
    SystemTimeOffset o;
    o.system = system_from_lcm(m.system);
    if (o.system != GnssSystem::Galileo && o.system != GnssSystem::Beidou)
        throw std::invalid_argument("system_time_offset_t of system " + std::to_string(m.system) +
                                    ": only Galileo and BeiDou");
    o.t_ref = from_system_time(o.system, m.week, m.t_ref_s);
    o.a0_s = m.a0_s;
    o.a1 = m.a1;
    return o;
}

GlonassEphemeris from_lcm(const glonass_ephemeris_t& m)
{
    GlonassEphemeris e;
    e.slot = m.slot;
    e.freq_channel = m.freq_channel;
    e.week = m.week;
    e.tb_tow_s = m.tb_tow_s;
    for (int k = 0; k < 3; ++k) {
        e.pos_m[k] = m.pos_m[k];
        e.vel_m_s[k] = m.vel_m_s[k];
        e.acc_m_s2[k] = m.acc_m_s2[k];
    }
    e.tau_n_s = m.tau_n_s;
    e.gamma_n = m.gamma_n;
    e.tau_gps_s = m.tau_gps_s;
    e.health = m.health;
        return e;
}

}  // namespace sepnav
