#include "sil/assessor_node.hpp"

#include <cmath>
#include <cstdio>

#include "lcmtypes/sepnav/attitude_t.hpp"
#include "lcmtypes/sepnav/nav_solution_t.hpp"
#include "lcmtypes/sepnav/trial_result_t.hpp"
#include "lcmtypes/sepnav_channels.h"
#include "sil/lcm_decode.hpp"

namespace sepnav {

template <class MessageType>
bool AssessorNode::decode(const lcm::ReceiveBuffer* rbuf, const std::string& channel, MessageType& m)
{
    if (decode_message(m, rbuf->data, rbuf->data_size)) return true;
    ++decode_errors_;
    if (report_undecodable_) std::fprintf(stderr, "%s: undecodable message on %s\n", name_.c_str(), channel.c_str());
    return false;
}

double trial_param(const trial_t& t, const std::string& name, double fallback)
{
    for (int i = 0; i < t.num_params; ++i) {
        if (t.param_name[i] == name) return t.param_value[i];
    }
    return fallback;
}

AssessorNode::AssessorNode(Bus& lc, std::string name, bool report_undecodable)
    : lc_(lc), name_(std::move(name)), report_undecodable_(report_undecodable)
{
    subs_[0] = lc_.subscribe(SEPNAV_CH_TRIAL, &AssessorNode::on_trial, this);
    subs_[1] = lc_.subscribe(SEPNAV_CH_ATTITUDE, &AssessorNode::on_truth, this);
    subs_[2] = lc_.subscribe(SEPNAV_CH_NAV_SOLUTION, &AssessorNode::on_solution, this);
    subs_[3] = lc_.subscribe(SEPNAV_CH_GPS_EPH, &AssessorNode::on_gps_eph, this);
    subs_[4] = lc_.subscribe(SEPNAV_CH_GLO_EPH, &AssessorNode::on_glo_eph, this);
    subs_[5] = lc_.subscribe(SEPNAV_CH_GNSS_MEAS, &AssessorNode::on_measurements, this);
    subs_[6] = lc_.subscribe(SEPNAV_CH_GAL_EPH, &AssessorNode::on_kep_eph, this);
    subs_[7] = lc_.subscribe(SEPNAV_CH_BDS_EPH, &AssessorNode::on_kep_eph, this);
    subs_[8] = lc_.subscribe(SEPNAV_CH_TIME_OFFSET, &AssessorNode::on_time_offset, this);
}

AssessorNode::~AssessorNode()
{
    for (auto* s : subs_) {
        if (s) lc_.unsubscribe(s);
    }
}

void AssessorNode::on_trial(const lcm::ReceiveBuffer* rbuf, const std::string& channel)
{
    trial_t t;
    if (!decode(rbuf, channel, t)) return;
    if (t.event == trial_t::EVENT_START) {
        AssessorOptions opt;
        opt.window_s = trial_param(t, "window_s", opt.window_s);
        opt.full_threshold_m = trial_param(t, "full_threshold_m", opt.full_threshold_m);
        opt.limited_threshold_m = trial_param(t, "limited_threshold_m", opt.limited_threshold_m);
        // A trial_t without it (an older simulator): the full problem's threshold, the key's default meaning.
        opt.first_fix_threshold_m = trial_param(t, "first_fix_threshold_m", opt.full_threshold_m);
        assessor_.reset(t.trial, opt);
        trial_ = t.trial;
        eph_.clear();
        last_reference_.reset();
        last_reference_epoch_ = -1;
        reference_every_ = static_cast<int64_t>(trial_param(t, "reference_every", 30.0));
        active_ = true;
    } else if (t.event == trial_t::EVENT_END && active_ && t.trial == trial_) {
        const auto missed = static_cast<int64_t>(trial_param(t, "missed_epochs", 0.0));
        // A trial stopped once decided (the campaign's early stop): its outage counts up to the last epoch run.
        const double stopped = trial_param(t, "stopped_at_s", -1.0);
        if (std::isfinite(stopped) && stopped >= 0.0) assessor_.stopped_at(stopped);
        last_ = assessor_.finish(t.num_epochs, missed);
        lc_.publish(SEPNAV_CH_TRIAL_RESULT, &last_);
        ++trials_scored_;
        active_ = false;
    }
}

void AssessorNode::on_truth(const lcm::ReceiveBuffer* rbuf, const std::string& channel)
{
    attitude_t a;
    if (!decode(rbuf, channel, a)) return;
    if (active_) assessor_.on_truth(a);
}

void AssessorNode::on_gps_eph(const lcm::ReceiveBuffer* rbuf, const std::string& channel)
{
    gps_ephemeris_t m;
    if (!decode(rbuf, channel, m)) return;
    if (active_) eph_.add(m);
}

void AssessorNode::on_glo_eph(const lcm::ReceiveBuffer* rbuf, const std::string& channel)
{
    glonass_ephemeris_t m;
    if (!decode(rbuf, channel, m)) return;
    if (active_) eph_.add(m);
}

void AssessorNode::on_kep_eph(const lcm::ReceiveBuffer* rbuf, const std::string& channel)
{
    kepler_ephemeris_t m;
    if (!decode(rbuf, channel, m)) return;
    if (active_) eph_.add(m);
}

void AssessorNode::on_time_offset(const lcm::ReceiveBuffer* rbuf, const std::string& channel)
{
    system_time_offset_t m;
    if (!decode(rbuf, channel, m)) return;
    if (active_) eph_.add(m);
}

void AssessorNode::on_measurements(const lcm::ReceiveBuffer* rbuf, const std::string& channel)
{
    gnss_measurements_t& m = measurements_buf_;
    if (!decode(rbuf, channel, m)) return;
    // Duplicated and late epochs are skipped here as in the fsw node.
    if (!active_ || m.trial != trial_ || reference_every_ <= 0 || m.epoch <= last_reference_epoch_ ||
        m.epoch % reference_every_ != 0)
        return;
    last_reference_epoch_ = m.epoch;
    const ReferenceFix f = reference_fix(m, eph_, last_reference_);
    if (f.ok) {
        last_reference_ = f.pos_ecef_m;
        assessor_.on_reference(m.epoch, m.utime, f.pos_ecef_m);
    }
}

void AssessorNode::on_solution(const lcm::ReceiveBuffer* rbuf, const std::string& channel)
{
    nav_solution_t& s = solution_buf_;
    if (!decode(rbuf, channel, s)) return;
    if (!active_ || s.trial != trial_) return;
    assessor_.on_solution(s);
    epoch_ack_t ack;
    ack.utime = s.utime;
    ack.trial = s.trial;
    ack.epoch = s.epoch;
    ack.sender = name_;
    lc_.publish(SEPNAV_CH_ACK, &ack);
}

}  // namespace sepnav
