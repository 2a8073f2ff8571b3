// The assessor on a bus (sil/bus.hpp): subscribes to trial events, truth and nav solutions, acknowledges each solution
// (SEPNAV_ACK, the lockstep signal) and publishes trial_result_t at the trial's end. The window and thresholds
// come from the trial_t start message's parameters (window_s, full_threshold_m, limited_threshold_m,
// first_fix_threshold_m), so the
// process needs no scenario. Used in-process (memq) and as the `sepnav assess` process (udpm).
#pragma once

#include <cstdint>
#include <string>


#include "lcmtypes/sepnav/epoch_ack_t.hpp"
#include "lcmtypes/sepnav/gnss_measurements_t.hpp"
#include "lcmtypes/sepnav/nav_solution_t.hpp"
#include "lcmtypes/sepnav/trial_t.hpp"
#include "sil/assessor.hpp"
#include "sil/bus.hpp"
#include "sil/reference_fix.hpp"

namespace sepnav {

class AssessorNode {
public:
    // report_undecodable: print each undecodable message on stderr (they are counted either way).
    AssessorNode(Bus& lc, std::string name = "assessor", bool report_undecodable = true);
    ~AssessorNode();
    AssessorNode(const AssessorNode&) = delete;
    AssessorNode& operator=(const AssessorNode&) = delete;

    int64_t trials_scored() const { return trials_scored_; }
    int64_t decode_errors() const { return decode_errors_; }
    const trial_result_t& last_result() const { return last_; }
    // The running trial's reported outcomes can no longer change (Assessor::decided; the campaign's early stop).
    bool decided() const { return active_ && assessor_.decided(); }

private:
    template <class MessageType>
    bool decode(const lcm::ReceiveBuffer* rbuf, const std::string& channel, MessageType& m);
    void on_trial(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
    void on_truth(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
    void on_solution(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
    void on_gps_eph(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
    void on_glo_eph(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
    void on_kep_eph(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
    void on_time_offset(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
    void on_measurements(const lcm::ReceiveBuffer* rbuf, const std::string& channel);

    Bus& lc_;
    std::string name_;
    bool report_undecodable_ = true;
    Assessor assessor_;
    int32_t trial_ = -1;
    bool active_ = false;
    int64_t trials_scored_ = 0;
    int64_t decode_errors_ = 0;
    trial_result_t last_{};
    EphemerisCache eph_;
    int64_t reference_every_ = 30;       // reference solution on every Nth epoch (0: never)
    std::optional<Eigen::Vector3d> last_reference_;
    int64_t last_reference_epoch_ = -1;
    Bus::Subscription* subs_[9] = {};
    // Decode buffers of the per-epoch messages: decoding into the same one keeps its vectors' capacity.
    nav_solution_t solution_buf_;
    gnss_measurements_t measurements_buf_;
};

// Parameter of a trial_t by name, or fallback.
double trial_param(const trial_t& t, const std::string& name, double fallback);

}  // namespace sepnav
