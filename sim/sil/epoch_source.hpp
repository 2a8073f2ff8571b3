// What the lockstep engine (sil/lockstep.hpp) publishes, and where it comes from. A source hands the engine one
// trial: its trial_t start, then epoch after epoch the messages of that epoch (ephemerides newly in force, truth,
// the measurement the fsw answers), then its trial_t end. The engine publishes them, waits for the answer and
// accounts for each epoch; the source knows nothing of the bus. Two sources today: the SIL's TrialWorld
// (sil/trial_runner.hpp) and the RINEX reader (rinex/replay.hpp). A source of another constellation's data only
// adds messages on its own channels: the engine carries encoded bytes, whatever their type.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lcmtypes/sepnav/nav_solution_t.hpp"
#include "lcmtypes/sepnav/trial_t.hpp"

namespace sepnav {

// One message as it goes on the bus.
struct BusMessage {
    std::string channel;
    std::vector<std::uint8_t> bytes;
};

// Encodes m into b, reusing b's buffers (a channel name and bytes of an earlier message keep their capacity).
template <class MessageType>
void encode_into(BusMessage& b, const std::string& channel, const MessageType& m)
{
    b.channel = channel;
    b.bytes.resize(static_cast<std::size_t>(m.getEncodedSize()));
    m.encode(b.bytes.data(), 0, static_cast<int>(b.bytes.size()));
}

template <class MessageType>
BusMessage encode_message(const std::string& channel, const MessageType& m)
{
    BusMessage b;
    encode_into(b, channel, m);
    return b;
}

struct SourceEpoch {
    int64_t index = 0;           // the epoch the answer must echo (gnss_measurements_t.epoch)
    double t_s = 0.0;            // since the trial's start (pacing of --realtime)
    std::vector<BusMessage> messages;  // in publication order; the measurement the fsw answers comes last
    int64_t ephemerides = 0;     // how many of them are broadcast ephemerides
    void add(BusMessage m) { messages.push_back(std::move(m)); }
    template <class MessageType>
    void add(const std::string& channel, const MessageType& m)
    {
        BusMessage b;
        if (!spare_.empty()) {
            b = std::move(spare_.back());
            spare_.pop_back();
        }
        encode_into(b, channel, m);
        messages.push_back(std::move(b));
    }
    // Empties the epoch for the next one; its messages' buffers are kept for the next add()s, so a source that
    // clears one SourceEpoch every epoch allocates nothing once the epochs' messages have had their sizes.
    void clear()
    {
        index = 0;
        t_s = 0.0;
        ephemerides = 0;
        for (BusMessage& m : messages) spare_.push_back(std::move(m));
        messages.clear();
    }

private:
    std::vector<BusMessage> spare_;  // buffers of cleared messages
};

// The engine's account of one trial (see LockstepEngine for the meaning of each counter).
struct LoopAccount;

class EpochSource {
public:
    virtual ~EpochSource() = default;
    virtual int32_t trial() const = 0;
    virtual trial_t start_message() = 0;
    // The next epoch, or false at the end of the trial.
    virtual bool next(SourceEpoch& out) = 0;
    virtual trial_t end_message(const LoopAccount& account) = 0;
};

// Sees each epoch as the engine finishes with it (scoring the replay; per-epoch records and plots).
class LockstepObserver {
public:
    virtual ~LockstepObserver() = default;
    // answer: the fsw's nav_solution_t for the epoch when one arrived within the wait, else null.
    virtual void on_epoch_done(const SourceEpoch& epoch, bool answered, const nav_solution_t* answer) = 0;
};

}  // namespace sepnav
