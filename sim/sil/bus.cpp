#include "sil/bus.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <utility>

namespace sepnav {

namespace {

// A subscription's channel: a plain name, or ".*" for every channel (the two forms of LCM's anchored regular
// expressions the SIL uses; anything else is refused rather than matched differently from LCM).
class ChannelPattern {
public:
    explicit ChannelPattern(const std::string& p) : text_(p), any_(p == ".*")
    {
        if (!any_ && (p.empty() || p.find_first_of(".*+?[](){}|^$\\") != std::string::npos))
            throw std::invalid_argument("bus: channel pattern '" + p + "': a channel name or .* only");
    }
    bool matches(const std::string& channel) const { return any_ || channel == text_; }

private:
    std::string text_;
    bool any_;
};

}  // namespace

struct Bus::Subscription {
    ChannelPattern pattern;
    Handler handler;
    bool active = true;
    lcm::Subscription* lcm_sub = nullptr;  // Bus::over
    Subscription(const std::string& channel, Handler h) : pattern(channel), handler(std::move(h)) {}
    // lcm::LCM::subscribe's member-function form (Bus::over).
    void on_lcm(const lcm::ReceiveBuffer* rbuf, const std::string& channel) { handler(rbuf, channel); }
};

namespace {

class LocalBus final : public Bus {
public:
    void publish(const std::string& channel, const void* data, unsigned int size) override
    {
        if (count_ == ring_.size()) grow();
        Slot& s = ring_[(head_ + count_) % ring_.size()];
        s.channel.assign(channel);
        const auto* p = static_cast<const std::uint8_t*>(data);
        s.bytes.assign(p, p + size);
        ++count_;
    }

    Subscription* subscribe(const std::string& channel, Handler handler, int /*queue_capacity*/) override
    {
        subs_.push_back(std::make_unique<Subscription>(channel, std::move(handler)));
        return subs_.back().get();
    }

    void unsubscribe(Subscription* s) override
    {
        for (auto& u : subs_)
            if (u.get() == s) u->active = false;
        if (dispatching_ == 0) compact();
    }

    int handleTimeout(int timeout_ms) override
    {
        if (count_ == 0) {
            if (timeout_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms));
            return 0;
        }
        // The message leaves the ring before its handlers run: they may publish (the ring may grow) or handle.
        Slot msg = take_spare();
        std::swap(msg, ring_[head_]);
        head_ = (head_ + 1) % ring_.size();
        --count_;
        lcm::ReceiveBuffer rbuf{};
        rbuf.data = msg.bytes.data();
        rbuf.data_size = static_cast<uint32_t>(msg.bytes.size());
        ++dispatching_;
        const std::size_t n = subs_.size();  // subscribers added by a handler see the next message
        for (std::size_t i = 0; i < n; ++i) {
            Subscription& s = *subs_[i];
            if (s.active && s.pattern.matches(msg.channel)) s.handler(&rbuf, msg.channel);
        }
        --dispatching_;
        if (dispatching_ == 0) compact();
        spare_.push_back(std::move(msg));
        return 1;
    }

private:
    struct Slot {
        std::string channel;
        std::vector<std::uint8_t> bytes;
    };

    void grow()
    {
        std::vector<Slot> bigger(std::max<std::size_t>(16, 2 * ring_.size()));
        for (std::size_t i = 0; i < count_; ++i) bigger[i] = std::move(ring_[(head_ + i) % ring_.size()]);
        ring_ = std::move(bigger);
        head_ = 0;
    }
    Slot take_spare()
    {
        if (spare_.empty()) return Slot{};
        Slot s = std::move(spare_.back());
        spare_.pop_back();
        return s;
    }
    void compact()
    {
        subs_.erase(std::remove_if(subs_.begin(), subs_.end(), [](const auto& s) { return !s->active; }), subs_.end());
    }

    std::vector<Slot> ring_;
    std::size_t head_ = 0, count_ = 0;
    std::vector<Slot> spare_;  // buffers of dispatched messages, reused by the next dispatch
    std::vector<std::unique_ptr<Subscription>> subs_;
    int dispatching_ = 0;
};

class LcmBus final : public Bus {
public:
    explicit LcmBus(lcm::LCM& lc) : lc_(lc) {}
    ~LcmBus() override
    {
        for (auto& s : subs_)
            if (s->lcm_sub) lc_.unsubscribe(s->lcm_sub);
    }

    void publish(const std::string& channel, const void* data, unsigned int size) override
    {
        lc_.publish(channel, data, size);
    }

    Subscription* subscribe(const std::string& channel, Handler handler, int queue_capacity) override
    {
        subs_.push_back(std::make_unique<Subscription>(channel, std::move(handler)));
        Subscription* s = subs_.back().get();
        s->lcm_sub = lc_.subscribe(channel, &Subscription::on_lcm, s);
        if (!s->lcm_sub) throw std::runtime_error("bus: LCM refused a subscription to " + channel);
        s->lcm_sub->setQueueCapacity(queue_capacity);
        return s;
    }

    void unsubscribe(Subscription* s) override
    {
        auto it = std::find_if(subs_.begin(), subs_.end(), [s](const auto& u) { return u.get() == s; });
        if (it == subs_.end()) return;
        if ((*it)->lcm_sub) lc_.unsubscribe((*it)->lcm_sub);
        subs_.erase(it);
    }

    int handleTimeout(int timeout_ms) override { return lc_.handleTimeout(timeout_ms); }
    lcm::LCM* lcm() override { return &lc_; }

private:
    lcm::LCM& lc_;
    std::vector<std::unique_ptr<Subscription>> subs_;
};

}  // namespace

std::unique_ptr<Bus> Bus::local() { return std::make_unique<LocalBus>(); }
std::unique_ptr<Bus> Bus::over(lcm::LCM& lc) { return std::make_unique<LcmBus>(lc); }

}  // namespace sepnav
