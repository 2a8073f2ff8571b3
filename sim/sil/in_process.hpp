// Mode (b) of the SIL: simulator, fsw and assessor in one process on a local bus (sil/bus.hpp: a FIFO in user
// space, no system call per message). The fsw is the same C adapter the fsw_node process runs
// (fsw/app/fsw_lcm_node, detached from lcm_t), so both modes exchange the same encoded messages. Optionally every
// message is also written to an LCM log file.
//
// Normally all three share one bus. When fault injection is to reach the fsw's own outputs
// (SEPNAV_NAV_SOLUTION, SEPNAV_CHANNELS), the fsw gets a private bus and a relay carries its inputs to it
// and its outputs, through the injector's FswOutput gate, back to the shared bus.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sil/assessor_node.hpp"
#include "sil/bus.hpp"
#include "sil/fault_injection.hpp"
#include "sil/lockstep.hpp"
#include "sil/log_tap.hpp"

extern "C" {
#include "fsw_lcm_node.h"
}

namespace sepnav {

// The fsw LCM adapter on a bus (its four input channels subscribed, its answers published), stopped
// (unsubscribed) when it goes out of scope.
class FswNode {
public:
    // Throws std::runtime_error when the configuration is rejected.
    FswNode(Bus& bus, const fsw_nav_config_t& cfg);
    ~FswNode();
    FswNode(const FswNode&) = delete;
    FswNode& operator=(const FswNode&) = delete;
    const fsw_lcm_node_stats_t& stats() const { return node_->stats; }

private:
    static int publish(void* user, const char* channel, const void* data, unsigned int size);
    void on_message(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
    Bus& bus_;
    std::unique_ptr<fsw_lcm_node_t> node_;
    std::vector<ScopedSubscription> subs_;
};

struct InProcessOptions {
    const fsw_nav_config_t* fsw = nullptr;  // the defaults when null
    std::string log_path;                   // empty: no log
    bool assessor = true;                   // the replay has none
    FaultInjector* faults = nullptr;        // not owned; outlives the loop
    bool quiet = false;                     // the assessor counts undecodable messages without printing each
};

class InProcessLoop {
public:
    explicit InProcessLoop(const InProcessOptions& opt = {});
    // fsw_config: the module's configuration (the defaults when null).
    explicit InProcessLoop(const fsw_nav_config_t* fsw_config, const std::string& log_path = "");
    ~InProcessLoop();
    InProcessLoop(const InProcessLoop&) = delete;
    InProcessLoop& operator=(const InProcessLoop&) = delete;

    Bus& shared_bus() { return *lc_; }
    LoopBus bus();
    const fsw_lcm_node_stats_t& fsw_stats() const { return fsw_->stats(); }
    const AssessorNode& assessor() const { return *assessor_; }
    bool fsw_on_private_bus() const { return flight_ != nullptr; }

private:
    void relay_to_fsw(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
    void relay_from_fsw(const lcm::ReceiveBuffer* rbuf, const std::string& channel);

    FaultInjector* faults_ = nullptr;
    std::unique_ptr<Bus> lc_;       // the shared bus: simulator, assessor, log
    std::unique_ptr<Bus> flight_;   // the fsw's own bus, when its outputs are faulted
    std::unique_ptr<LogTap> log_;
    std::unique_ptr<FswNode> fsw_;
    std::unique_ptr<AssessorNode> assessor_;
    std::vector<ScopedSubscription> relay_;
};

}  // namespace sepnav
