// Writes every message seen on a bus into an LCM log file (file://, the format lcm-logger writes and
// lcm-logplayer replays). Used by the simulator in both SIL modes: it runs in lockstep, so every message of an
// epoch has arrived before the next epoch is published and none can be lost to a log writer falling behind.
#pragma once

#include <memory>
#include <string>

#include <lcm/lcm-cpp.hpp>

#include "sil/bus.hpp"

namespace sepnav {

class LogTap {
public:
    // Throws std::runtime_error when the file cannot be opened for writing.
    LogTap(Bus& bus, const std::string& path);
    ~LogTap();
    LogTap(const LogTap&) = delete;
    LogTap& operator=(const LogTap&) = delete;
    long messages() const { return messages_; }

private:
    void on_any(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
    Bus& bus_;
    std::unique_ptr<lcm::LCM> file_;
    Bus::Subscription* sub_ = nullptr;
    long messages_ = 0;
};

}  // namespace sepnav
