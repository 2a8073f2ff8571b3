// The bus the SIL's peers share (issue 15.2): the simulator's lockstep engine, the fsw adapter, the assessor and
// the log tap publish and subscribe through it, always as encoded LCM messages (the contract's bytes, fingerprint
// first), so the in-process loop exercises every encode and decode the processes do.
//
// Two kinds, one interface:
//   Bus::local()   the in-process loop's: a FIFO in user space. publish() copies the bytes into a ring slot (slots
//                  and their buffers are reused, so a running campaign allocates nothing per message);
//                  handle() dispatches the oldest message to every subscriber of its channel, in subscription
//                  order. No system call: LCM's memq:// provider costs a write, a select and a read per message
//                  (21 % of a campaign's samples before this bus).
//   Bus::over(lc)  an lcm::LCM (udpm:// across processes, memq://): publish and subscribe are LCM's own.
// A subscription's channel is a channel name or ".*" (every channel): the two forms of LCM's anchored regular
// expressions the SIL uses; other patterns are refused (std::invalid_argument).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

namespace sepnav {

class Bus {
public:
    using Handler = std::function<void(const lcm::ReceiveBuffer*, const std::string&)>;
    struct Subscription;  // opaque; owned by the bus until unsubscribe()

    static std::unique_ptr<Bus> local();
    // lc must outlive the bus.
    static std::unique_ptr<Bus> over(lcm::LCM& lc);

    virtual ~Bus() = default;
    virtual void publish(const std::string& channel, const void* data, unsigned int size) = 0;
    // queue_capacity: LCM's per-subscription queue (Bus::over; a local bus holds every message it is given).
    virtual Subscription* subscribe(const std::string& channel, Handler handler, int queue_capacity = 1000) = 0;
    virtual void unsubscribe(Subscription* s) = 0;
    // lcm::LCM::handleTimeout's contract: > 0 a message was handled, 0 none within timeout_ms, < 0 an error. A local
    // bus with nothing queued waits timeout_ms (nothing can arrive from outside) and returns 0.
    virtual int handleTimeout(int timeout_ms) = 0;
    // The LCM instance under the bus (null for a local bus).
    virtual lcm::LCM* lcm() { return nullptr; }

    // An lcmgen C++ message, encoded as lcm::LCM::publish encodes it.
    template <class Message>
    void publish(const std::string& channel, const Message* m)
    {
        const int n = m->getEncodedSize();
        std::vector<std::uint8_t>& buf = encode_buffer_;
        buf.resize(static_cast<std::size_t>(n));
        if (m->encode(buf.data(), 0, n) != n) throw std::runtime_error("bus: cannot encode a message for " + channel);
        publish(channel, buf.data(), static_cast<unsigned int>(n));
    }

    template <class Class>
    Subscription* subscribe(const std::string& channel,
                            void (Class::*method)(const lcm::ReceiveBuffer*, const std::string&), Class* object,
                            int queue_capacity = 1000)
    {
        return subscribe(
            channel,
            [object, method](const lcm::ReceiveBuffer* rbuf, const std::string& ch) { (object->*method)(rbuf, ch); },
            queue_capacity);
    }

private:
    std::vector<std::uint8_t> encode_buffer_;
};

}  // namespace sepnav
