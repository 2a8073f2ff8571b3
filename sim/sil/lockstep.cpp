#include "sil/lockstep.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <utility>

#include "lcmtypes/sepnav/epoch_ack_t.hpp"
#include "lcmtypes/sepnav_channels.h"
#include "sil/lcm_decode.hpp"

namespace sepnav {

namespace {
using Clock = std::chrono::steady_clock;
}  // namespace

ScopedSubscription& ScopedSubscription::operator=(ScopedSubscription&& o) noexcept
{
    if (this != &o) {
        reset();
        lc_ = o.lc_;
        s_ = o.s_;
        o.s_ = nullptr;
    }
    return *this;
}

void ScopedSubscription::reset()
{
    if (lc_ && s_) lc_->unsubscribe(s_);
    s_ = nullptr;
}

std::string LoopAccount::invalid_reason() const
{
    std::string r;
    auto add = [&r](const std::string& s) { r += (r.empty() ? "" : "; ") + s; };
    if (stopped_early) add("stopped early: " + stop_reason);
    if (missed > 0) add(std::to_string(missed) + " epochs missed (first " + std::to_string(first_missed) + ")");
    if (corrupted > 0)
        add(std::to_string(corrupted) + " epochs corrupted (first " + std::to_string(first_corrupted) + ")");
    if (control_faults > 0) add(std::to_string(control_faults) + " start-of-trial or ephemeris messages faulted");
    if (!have_result) add("no trial result");
    for (char& c : r)
        if (c == ',') c = ';';
    return r;
}

struct LockstepEngine::TrialState {
    int32_t trial = -1;
    std::vector<EpochState> state;  // per published epoch
    LoopAccount acc;
    bool capture_solution = false;  // keep the waited epoch's nav_solution_t (observer, or the answer itself)
    int64_t waiting = -1;
    bool have_solution = false;
    nav_solution_t solution{};
    bool have_result = false;
    trial_result_t result{};
};

LockstepEngine::LockstepEngine(const LoopBus& bus, const LockstepOptions& opt, FaultInjector* faults)
    : bus_(bus), opt_(opt), faults_(faults)
{
    if (!bus_.bus) throw std::invalid_argument("lockstep: no bus");
}

template <class Pred>
bool LockstepEngine::pump_until(Pred pred, double timeout_s)
{
    const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
    while (!pred()) {
        if (bus_.in_process) {
            // One message at a time from each bus, until the condition holds or every bus is empty.
            int handled = bus_.bus->handleTimeout(0) > 0;
            for (Bus* p : bus_.peers) handled += p->handleTimeout(0) > 0;
            if (pred()) return true;
            if (handled == 0 || Clock::now() >= deadline) return false;
            continue;
        }
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
        if (left <= 0) return pred();
        if (bus_.bus->handleTimeout(static_cast<int>(std::min<long long>(left, 100))) < 0) return pred();
    }
    return true;
}

void LockstepEngine::publish(const BusMessage& m)
{
    Bus* lc = bus_.bus;
    if (!faults_) {
        lc->publish(m.channel, m.bytes.data(), static_cast<unsigned>(m.bytes.size()));
        return;
    }
    const std::string ch = m.channel;
    faults_->pass(Gate::Publish, ch, m.bytes, [lc, ch](const std::vector<std::uint8_t>& b) {
        lc->publish(ch, b.data(), static_cast<unsigned>(b.size()));
    });
}

void LockstepEngine::on_message(const lcm::ReceiveBuffer* rbuf, const std::string& channel)
{
    const auto* p = static_cast<const std::uint8_t*>(rbuf->data);
    std::vector<std::uint8_t> bytes(p, p + rbuf->data_size);
    const bool gated = channel != SEPNAV_CH_NAV_SOLUTION || opt_.answer == AnswerSignal::Solution;
    if (faults_ && gated) {
        faults_->pass(Gate::Receive, channel, std::move(bytes),
                      [this, channel](const std::vector<std::uint8_t>& b) { handle(channel, b); });
        return;
    }
    handle(channel, bytes);
}

void LockstepEngine::handle(const std::string& channel, const std::vector<std::uint8_t>& bytes)
{
    TrialState* ts = ts_;
    if (!ts) return;
    if (channel == SEPNAV_CH_ACK) {
        epoch_ack_t a;
        if (!decode_message(a, bytes.data(), bytes.size())) {
            ++ts->acc.undecodable;
            return;
        }
        answer(a.trial, a.epoch, nullptr);
    } else if (channel == SEPNAV_CH_NAV_SOLUTION) {
        nav_solution_t s;
        if (!decode_message(s, bytes.data(), bytes.size())) {
            if (opt_.answer == AnswerSignal::Solution) ++ts->acc.undecodable;
            return;
        }
        if (opt_.answer == AnswerSignal::Solution) {
            answer(s.trial, s.epoch, &s);
        } else if (ts->capture_solution && s.trial == ts->trial && s.epoch == ts->waiting && !ts->have_solution) {
            ts->solution = s;
            ts->have_solution = true;
        }
    } else if (channel == SEPNAV_CH_TRIAL_RESULT) {
        trial_result_t r;
        if (!decode_message(r, bytes.data(), bytes.size())) {
            ++ts->acc.undecodable;
            return;
        }
        if (r.trial == ts->trial && !ts->have_result) {
            ts->result = r;
            ts->have_result = true;
        }
    }
}

void LockstepEngine::answer(int32_t trial, int64_t epoch, const nav_solution_t* sol)
{
    TrialState& ts = *ts_;
    if (trial != ts.trial || epoch < 0 || epoch >= static_cast<int64_t>(ts.state.size())) {
        ++ts.acc.unexpected_answers;
        return;
    }
    EpochState& e = ts.state[static_cast<std::size_t>(epoch)];
    switch (e) {
    case EpochState::Pending:
        e = EpochState::Answered;
        if (sol && ts.capture_solution && epoch == ts.waiting) {
            ts.solution = *sol;
            ts.have_solution = true;
        }
        break;
    case EpochState::Missed:
        e = EpochState::Late;
        ++ts.acc.late_answers;
        break;
    case EpochState::Answered:
    case EpochState::Late: ++ts.acc.duplicate_answers; break;
    }
}

LockstepRun LockstepEngine::run(EpochSource& source, LockstepObserver* observer)
{
    TrialState st;
    st.trial = source.trial();
    st.acc.trial = st.trial;
    st.capture_solution = observer != nullptr || opt_.answer == AnswerSignal::Solution;
    struct Current {
        TrialState*& slot;
        ~Current() { slot = nullptr; }
    } current{ts_};
    ts_ = &st;

    Bus& lc = *bus_.bus;
    std::vector<ScopedSubscription> subs;
    auto listen = [&](const char* channel) { subs.emplace_back(lc, lc.subscribe(channel, &LockstepEngine::on_message, this)); };
    if (opt_.answer == AnswerSignal::Ack) listen(SEPNAV_CH_ACK);
    if (st.capture_solution) listen(SEPNAV_CH_NAV_SOLUTION);
    if (opt_.await_result) listen(SEPNAV_CH_TRIAL_RESULT);

    if (faults_) {
        faults_->begin_trial(st.trial);
        faults_->set_epoch(-1);
    }
    publish(encode_message(SEPNAV_CH_TRIAL, source.start_message()));
    if (faults_) faults_->end_of_wait();

    // A loss is the link's own (and ends only the trial) in-process, or when faults were injected.
    auto peer_lost = [&](const std::string& why) {
        if (!bus_.in_process && !(faults_ && faults_->counts().total() > 0)) throw PeerLost(why);
    };
    const char* what = opt_.answer == AnswerSignal::Ack ? "acknowledged solution" : "nav_solution_t";
    const char* who = opt_.answer == AnswerSignal::Ack ? "the fsw node or the assessor" : "the fsw";
    const auto wall0 = Clock::now();
    std::vector<SourceEpoch> paced;  // realtime with an observer: the epochs, told at the end
    int consecutive_missed = 0;
    SourceEpoch ep;
    while (source.next(ep)) {
        const int64_t k = ep.index;
        if (k != static_cast<int64_t>(st.state.size()))
            throw std::logic_error("lockstep: the source gave epoch " + std::to_string(k) + ", expected " +
                                   std::to_string(st.state.size()));
        if (faults_) faults_->set_epoch(k);
        st.state.push_back(EpochState::Pending);
        st.waiting = k;
        st.have_solution = false;
        for (const BusMessage& m : ep.messages) publish(m);
        st.acc.ephemerides_published += ep.ephemerides;
        ++st.acc.epochs_published;

        if (opt_.realtime) {
            const auto due = wall0 + std::chrono::duration<double>(ep.t_s + 1.0 / opt_.rate_hz);
            while (Clock::now() < due) {
                lc.handleTimeout(10);
                for (Bus* p : bus_.peers) p->handleTimeout(0);
            }
            if (faults_) faults_->end_of_wait();
            if (observer) {
                ep.messages.clear();
                paced.push_back(ep);
            }
            continue;
        }
        const bool answered = pump_until([&] { return st.state[static_cast<std::size_t>(k)] != EpochState::Pending; },
                                         opt_.timeout_s);
        if (answered) {
            consecutive_missed = 0;
        } else {
            st.state[static_cast<std::size_t>(k)] = EpochState::Missed;
            ++consecutive_missed;
            if (opt_.verbose) std::fprintf(stderr, "%s: epoch %lld missed\n", opt_.name.c_str(), static_cast<long long>(k));
        }
        if (faults_) faults_->end_of_wait();
        if (observer) observer->on_epoch_done(ep, answered, st.have_solution ? &st.solution : nullptr);
        if (consecutive_missed >= opt_.max_consecutive_missed) {
            st.acc.stopped_early = true;
            st.acc.stop_reason = std::string("no ") + what + " for epochs " + std::to_string(k - consecutive_missed + 1) +
                                 ".." + std::to_string(k) + " of trial " + std::to_string(st.trial) + ": " + who +
                                 " is not answering";
            peer_lost(st.acc.stop_reason);
            break;
        }
    }
    const int64_t n = static_cast<int64_t>(st.state.size());
    if (opt_.realtime) {
        // What the fsw and the assessor still have in flight.
        pump_until([&] { return std::none_of(st.state.begin(), st.state.end(), [](EpochState s) { return s == EpochState::Pending; }); },
                   opt_.timeout_s);
        for (const SourceEpoch& e : paced) {
            const bool ok = st.state[static_cast<std::size_t>(e.index)] == EpochState::Answered;
            observer->on_epoch_done(e, ok, nullptr);
        }
    }
    if (faults_) {
        faults_->set_epoch(n);
        faults_->flush();
    }
    for (int64_t k = 0; k < n; ++k) {
        EpochState& s = st.state[static_cast<std::size_t>(k)];
        if (s == EpochState::Pending) s = EpochState::Missed;
        if (faults_ && faults_->epoch_corrupted(k)) {
            if (st.acc.corrupted++ == 0) st.acc.first_corrupted = k;
        } else if (s != EpochState::Answered || (faults_ && faults_->epoch_dropped(k))) {
            if (st.acc.missed++ == 0) st.acc.first_missed = k;
        } else {
            ++st.acc.answered;
        }
    }

    publish(encode_message(SEPNAV_CH_TRIAL, source.end_message(st.acc)));
    if (opt_.await_result) {
        const bool got = pump_until([&] { return st.have_result; }, std::max(opt_.timeout_s, opt_.result_timeout_s));
        if (faults_) faults_->flush();
        if (!got) peer_lost("no trial_result_t for trial " + std::to_string(st.trial) + ": the assessor is not answering");
        st.acc.have_result = st.have_result && !(faults_ && faults_->result_harmed());
    } else {
        st.acc.have_result = true;  // nothing to wait for
        if (bus_.in_process) pump_until([] { return false; }, opt_.timeout_s);  // let the peers finish the trial
    }
    if (faults_) {
        st.acc.faults = faults_->counts();
        st.acc.control_faults = faults_->trial_or_ephemeris_faults();
    }
    LockstepRun out;
    out.account = st.acc;
    if (st.acc.have_result) out.result = st.result;
    return out;
}

}  // namespace sepnav
