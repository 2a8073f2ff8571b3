// The lockstep engine: the one loop that publishes a trial's epochs and waits for their answers, shared by
// `sepnav sil` (both modes), the campaign's SIL estimator and `sepnav replay` (issue 13.1).
//
// For each epoch of an EpochSource it publishes the epoch's messages, then waits until the epoch is answered:
// AnswerSignal::Ack waits for the assessor's epoch_ack_t (which proves the fsw answered and the assessor scored
// it: the SIL), AnswerSignal::Solution for the fsw's nav_solution_t (the replay, which has no assessor). An
// epoch not answered within the wait is missed; max_consecutive_missed in a row stop the trial. Then it
// publishes the trial's end and, with await_result, waits for the assessor's trial_result_t.
//
// Accounting: every published epoch is exactly one of
//   answered   its answer arrived within the wait and no message of its exchange was lost or damaged;
//   missed     no answer within the wait (an answer after it is a late answer), or a message of the epoch was
//              dropped on the way (fault injection);
//   corrupted  a message of the epoch was corrupted (fault injection).
// Answers are matched to epochs exactly (trial and epoch): a duplicate, late, unexpected (an epoch never
// published) or undecodable answer is counted and changes nothing else, so one bad answer cannot make later
// epochs look answered. A trial is valid only when no epoch was missed or corrupted, no start-of-trial or
// broadcast message was faulted, it was not stopped early and its result arrived (LoopAccount::valid); the
// campaign and `sepnav sil` never score an invalid trial into P (issue 17.6).
//
// In-process (LoopBus::in_process) every peer runs on this thread, so an empty bus means nothing more can
// arrive: a missing answer is missed at once instead of after the timeout, and a run of missed epochs ends only
// the trial (a peer cannot have died; the loss is the link's). Across processes a stopped trial means a peer is
// gone: the engine throws PeerLost.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "lcmtypes/sepnav/trial_result_t.hpp"
#include "sil/bus.hpp"
#include "sil/epoch_source.hpp"
#include "sil/fault_injection.hpp"

namespace sepnav {

class PeerLost : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// A bus subscription that unsubscribes when it goes out of scope (also when an exception unwinds).
class ScopedSubscription {
public:
    ScopedSubscription() = default;
    ScopedSubscription(Bus& bus, Bus::Subscription* s) : lc_(&bus), s_(s) {}
    ~ScopedSubscription() { reset(); }
    ScopedSubscription(ScopedSubscription&& o) noexcept : lc_(o.lc_), s_(o.s_) { o.s_ = nullptr; }
    ScopedSubscription& operator=(ScopedSubscription&& o) noexcept;
    ScopedSubscription(const ScopedSubscription&) = delete;
    ScopedSubscription& operator=(const ScopedSubscription&) = delete;
    Bus::Subscription* get() const { return s_; }
    void reset();

private:
    Bus* lc_ = nullptr;
    Bus::Subscription* s_ = nullptr;
};

// Where the engine runs: the bus it publishes and listens on, and the in-process peers' own buses to pump.
struct LoopBus {
    Bus* bus = nullptr;
    std::vector<Bus*> peers;  // e.g. the fsw's private bus when its outputs are faulted
    bool in_process = false;  // every peer runs on this thread (a local bus)
};

enum class AnswerSignal { Ack, Solution };

struct LockstepOptions {
    AnswerSignal answer = AnswerSignal::Ack;
    double timeout_s = 2.0;          // lockstep wait per epoch
    int max_consecutive_missed = 5;  // stop the trial after this many missed epochs in a row
    bool realtime = false;           // pace epochs to the wall clock at rate_hz instead of waiting
    double rate_hz = 1.0;
    bool await_result = true;        // wait for trial_result_t after the end (the SIL's assessor)
    double result_timeout_s = 5.0;
    bool verbose = false;
    std::string name = "sil";        // prefix of the engine's messages
};

struct LoopAccount {
    int32_t trial = -1;
    int64_t epochs_published = 0;
    int64_t answered = 0, missed = 0, corrupted = 0;  // answered + missed + corrupted = epochs_published
    int64_t first_missed = -1;       // the first missed epoch (-1: none)
    int64_t first_corrupted = -1;
    int64_t late_answers = 0;        // answers after their epoch's wait (the epoch counts as missed)
    int64_t duplicate_answers = 0;   // another answer for an epoch already answered
    int64_t unexpected_answers = 0;  // answers for an epoch never published, or of another trial
    int64_t undecodable = 0;         // answers or results that did not decode
    int64_t ephemerides_published = 0;
    bool stopped_early = false;      // max_consecutive_missed in a row
    std::string stop_reason;
    bool have_result = false;        // the trial_result_t arrived undamaged (always true without await_result)
    FaultCounts faults;              // injected this trial
    int64_t control_faults = 0;      // of them on trial_t or ephemeris channels

    bool valid() const { return invalid_reason().empty(); }
    // Empty when valid; else every reason, separated by "; " (no commas: it goes into a CSV cell).
    std::string invalid_reason() const;
};

struct LockstepRun {
    LoopAccount account;
    trial_result_t result{};  // when account.have_result
};

class LockstepEngine {
public:
    // faults (optional, not owned): applied to what the engine publishes (Gate::Publish) and to the answers and
    // results it receives (Gate::Receive).
    LockstepEngine(const LoopBus& bus, const LockstepOptions& opt, FaultInjector* faults = nullptr);

    // Runs one trial of source. Throws PeerLost when a peer across processes stops answering.
    LockstepRun run(EpochSource& source, LockstepObserver* observer = nullptr);

private:
    enum class EpochState : std::uint8_t { Pending, Answered, Missed, Late };
    struct TrialState;
    template <class Pred>
    bool pump_until(Pred pred, double timeout_s);
    void publish(const BusMessage& m);
    void on_message(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
    void handle(const std::string& channel, const std::vector<std::uint8_t>& bytes);
    void answer(int32_t trial, int64_t epoch, const nav_solution_t* sol);

    LoopBus bus_;
    LockstepOptions opt_;
    FaultInjector* faults_;
    TrialState* ts_ = nullptr;  // the trial being run
};

}  // namespace sepnav
