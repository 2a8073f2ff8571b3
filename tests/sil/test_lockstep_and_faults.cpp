// The lockstep engine (sim/sil/lockstep.hpp) and its fault injection (sim/sil/fault_injection.hpp):
//  - the --inject spec: every key, and an error naming the item for each kind of bad input;
//  - fault decisions: deterministic per (seed, trial, channel, message), fractions as asked, one byte corrupted;
//  - answers are matched to epochs exactly: one bogus far-future acknowledgement cannot make a later unanswered
//    epoch count as answered (the engine's own INT64_MAX-epoch poisoning);
//  - every epoch of a faulted trial is answered, missed or corrupted, the trial is invalid, nothing hangs;
//  - a run of missed epochs ends only the trial in-process, and throws PeerLost across processes;
//  - duplicates and late copies change nothing in the result.
#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/physics_keys.hpp"
#include "lcmtypes/sepnav/epoch_ack_t.hpp"
#include "lcmtypes/sepnav/gnss_measurements_t.hpp"
#include "lcmtypes/sepnav_channels.h"
#include "sil/fault_injection.hpp"
#include "sil/in_process.hpp"
#include "sil/lockstep.hpp"
#include "sil/trial_runner.hpp"
#include "sil/trial_world.hpp"

#include "common/cmocka_cpp.hpp"

using namespace sepnav;

namespace {

TrialConfig default_physics()
{
    const io::ScenarioSchema schema = sil_schema();
    return io::trial_config_from(io::default_scenario(schema));
}

SilConfig short_sil(double duration_s)
{
    SilConfig s;
    s.duration_s = duration_s;
    return s;
}

TrialRunResult run_one(const std::string& inject, double duration_s, int32_t trial = 0, std::uint64_t seed = 3)
{
    const FaultSpec spec = inject.empty() ? FaultSpec{} : parse_fault_spec(inject);
    std::unique_ptr<FaultInjector> faults;
    if (spec.active()) faults = std::make_unique<FaultInjector>(spec, seed);
    InProcessLoop loop(InProcessOptions{nullptr, "", true, faults.get(), true});
    TrialWorld world(default_physics(), short_sil(duration_s), seed, static_cast<std::uint64_t>(trial));
    TrialRunOptions ro;
    ro.seed = seed;
    ro.reference_every = 0;
    return run_trial(loop.bus(), world, trial, ro, faults.get());
}

void expect_invalid_arg(const std::string& spec, const std::string& part)
{
    try {
        parse_fault_spec(spec);
    } catch (const std::invalid_argument& e) {
        if (std::string(e.what()).find(part) != std::string::npos) return;
        fail_msg("'%s': message '%s' lacks '%s'", spec.c_str(), e.what(), part.c_str());
    }
    fail_msg("'%s' was accepted", spec.c_str());
}

bool same_result(const trial_result_t& a, const trial_result_t& b)
{
    std::vector<std::uint8_t> x(static_cast<std::size_t>(a.getEncodedSize())), y(static_cast<std::size_t>(b.getEncodedSize()));
    a.encode(x.data(), 0, static_cast<int>(x.size()));
    b.encode(y.data(), 0, static_cast<int>(y.size()));
    return x == y;
}

}  // namespace

static void test_fault_spec(void**)
{
    const FaultSpec s = parse_fault_spec("drop=0.05,corrupt=0.01,reorder=0.05,delay=0.02,channels=SEPNAV_GNSS_MEAS+SEPNAV_ACK,"
                                         "epochs=-1-30,seed=9,duplicate_every=7");
    SEPNAV_ASSERT_NEAR(s.drop, 0.05, 0.0);
    SEPNAV_ASSERT_NEAR(s.corrupt, 0.01, 0.0);
    SEPNAV_ASSERT_NEAR(s.reorder, 0.05, 0.0);
    SEPNAV_ASSERT_NEAR(s.delay, 0.02, 0.0);
    assert_int_equal(s.channels.size(), 2);
    assert_true(s.covers(SEPNAV_CH_ACK) && !s.covers(SEPNAV_CH_TRIAL));
    assert_int_equal(s.first_epoch, -1);
    assert_int_equal(s.last_epoch, 30);
    assert_true(s.seed_given && s.seed == 9);
    assert_int_equal(s.duplicate_every, 7);
    assert_true(s.active() && s.any_random());
    assert_true(parse_fault_spec("epochs=12").first_epoch == 12 && parse_fault_spec("epochs=12").last_epoch == 12);
    assert_false(parse_fault_spec("").active());
    expect_invalid_arg("drop=2", "'drop=2': expected a fraction from 0 to 1");
    expect_invalid_arg("drop=nan", "expected a fraction");
    expect_invalid_arg("drop=", "expected a fraction");
    expect_invalid_arg("drop", "expected key=value");
    expect_invalid_arg("lose=0.1", "unknown key 'lose'");
    expect_invalid_arg("drop=0.6,corrupt=0.6", "must not exceed 1");
    expect_invalid_arg("epochs=5-3", "A <= B");
    expect_invalid_arg("channels=A++B", "empty channel name");
    expect_invalid_arg("duplicate_every=0", "integer >= 1");
    expect_invalid_arg("drop=0.1,,corrupt=0.1", "empty item");
}

static void test_fault_decisions(void**)
{
    FaultSpec spec = parse_fault_spec("drop=0.05,corrupt=0.01,delay=0.02,reorder=0.03");
    const int n = 20000;
    auto run = [&](std::uint64_t seed, int32_t trial, std::vector<int>* outcome) {
        FaultInjector f(spec, seed);
        f.begin_trial(trial);
        std::vector<std::vector<std::uint8_t>> got;
        for (int i = 0; i < n; ++i) {
            f.set_epoch(i);
            std::vector<std::uint8_t> msg(64, static_cast<std::uint8_t>(i & 0xff));
            const FaultCounts before = f.counts();
            got.clear();
            f.pass(Gate::Publish, SEPNAV_CH_ATTITUDE, msg, [&](const std::vector<std::uint8_t>& b) { got.push_back(b); });
            f.end_of_wait();
            const FaultCounts& c = f.counts();
            int o = 0;
            if (c.dropped > before.dropped) o = 1;
            if (c.corrupted > before.corrupted) {
                o = 2;
                assert_true(!got.empty());  // a message held for reordering may follow it
                int differing = 0;
                for (std::size_t k = 0; k < 64; ++k) differing += got[0][k] != msg[k];
                assert_int_equal(differing, 1);  // one byte changed
            }
            if (c.delayed > before.delayed) o = 3;
            if (c.reordered > before.reordered) o = 4;
            outcome->push_back(o);
        }
        f.flush();
        return f.counts();
    };
    std::vector<int> a, b, c;
    const FaultCounts ca = run(1, 0, &a);
    run(1, 0, &b);
    run(1, 1, &c);
    assert_true(a == b);   // deterministic for (seed, trial)
    assert_false(a == c);  // another trial draws otherwise
    // Fractions within 5 sigma of the binomial expectation.
    auto near = [&](int64_t k, double p) {
        const double mu = n * p, sd = std::sqrt(n * p * (1 - p));
        if (std::fabs(static_cast<double>(k) - mu) > 5 * sd) fail_msg("count %lld, expected %.0f +- %.0f", static_cast<long long>(k), mu, 5 * sd);
    };
    near(ca.dropped, 0.05);
    near(ca.corrupted, 0.01);
    near(ca.delayed, 0.02);
    near(ca.reordered, 0.03);
    // A channel not in the spec is never touched.
    spec.channels = {SEPNAV_CH_GNSS_MEAS};
    FaultInjector f(spec, 1);
    f.begin_trial(0);
    int delivered = 0;
    for (int i = 0; i < 1000; ++i) f.pass(Gate::Publish, SEPNAV_CH_ATTITUDE, {1, 2, 3}, [&](const std::vector<std::uint8_t>&) { ++delivered; });
    assert_int_equal(delivered, 1000);
    assert_int_equal(f.counts().total(), 0);
}

// A source of n epochs with one empty measurement each, for engine-only tests.
class CountingSource : public EpochSource {
public:
    explicit CountingSource(int64_t n) : n_(n) {}
    int32_t trial() const override { return 4; }
    trial_t start_message() override
    {
        trial_t t{};
        t.trial = 4;
        t.event = trial_t::EVENT_START;
        return t;
    }
    bool next(SourceEpoch& out) override
    {
        if (k_ >= n_) return false;
        out = SourceEpoch{};
        out.index = k_;
        gnss_measurements_t m{};
        m.trial = 4;
        m.epoch = k_++;
        out.add(SEPNAV_CH_GNSS_MEAS, m);
        return true;
    }
    trial_t end_message(const LoopAccount&) override
    {
        trial_t t = start_message();
        t.event = trial_t::EVENT_END;
        return t;
    }

private:
    int64_t n_, k_ = 0;
};

// Acknowledges every measurement except skip; before epoch bogus_at's answer it sends an acknowledgement of a far
// future epoch (what a corrupted or hostile answer looks like).
struct Peer {
    Bus& lc;
    int64_t skip = -1, bogus_at = -1;
    void on(const lcm::ReceiveBuffer* rbuf, const std::string&)
    {
        gnss_measurements_t m;
        if (m.decode(rbuf->data, 0, static_cast<int>(rbuf->data_size)) < 0) return;
        epoch_ack_t a{};
        a.trial = m.trial;
        if (m.epoch == bogus_at) {
            a.epoch = INT64_MAX;
            lc.publish(SEPNAV_CH_ACK, &a);
        }
        if (m.epoch == skip) return;
        a.epoch = m.epoch;
        lc.publish(SEPNAV_CH_ACK, &a);
    }
};

// The same on both kinds of bus: the in-process loop's local bus and an LCM instance (memq://) under Bus::over.
static void answers_matched_exactly_on(Bus& lc)
{
    Peer peer{lc, 5, 2};
    Bus::Subscription* s = lc.subscribe(SEPNAV_CH_GNSS_MEAS, &Peer::on, &peer);
    LoopBus bus{&lc, {}, true};
    LockstepOptions lo;
    lo.await_result = false;
    LockstepEngine engine(bus, lo);
    CountingSource src(10);
    const LockstepRun r = engine.run(src);
    lc.unsubscribe(s);
    const LoopAccount& a = r.account;
    assert_int_equal(a.epochs_published, 10);
    assert_int_equal(a.missed, 1);  // epoch 5: the bogus INT64_MAX answer must not cover it
    assert_int_equal(a.first_missed, 5);
    assert_int_equal(a.answered, 9);
    assert_int_equal(a.unexpected_answers, 1);
    assert_false(a.valid());
    assert_true(a.invalid_reason().find("1 epochs missed (first 5)") != std::string::npos);
}

static void test_answers_matched_exactly(void**)
{
    const std::unique_ptr<Bus> local = Bus::local();
    answers_matched_exactly_on(*local);
    lcm::LCM memq("memq://");
    const std::unique_ptr<Bus> over = Bus::over(memq);
    answers_matched_exactly_on(*over);
}

static void test_peer_lost_across_processes(void**)
{
    // A bus where nobody answers, treated as across processes: after max_consecutive_missed timeouts, PeerLost
    // naming the epochs; the subscriptions are gone afterwards (a second run on the same bus works).
    lcm::LCM memq("memq://");
    const std::unique_ptr<Bus> lc = Bus::over(memq);
    LoopBus bus{lc.get(), {}, false};
    LockstepOptions lo;
    lo.timeout_s = 0.02;
    lo.max_consecutive_missed = 3;
    lo.await_result = false;
    LockstepEngine engine(bus, lo);
    for (int round = 0; round < 2; ++round) {
        CountingSource src(10);
        bool threw = false;
        try {
            engine.run(src);
        } catch (const PeerLost& e) {
            threw = std::string(e.what()).find("no acknowledged solution for epochs 0..2 of trial 4") != std::string::npos;
            if (!threw) print_error("%s\n", e.what());
        }
        assert_true(threw);
    }
    // In-process the same run of misses ends only the trial.
    bus.in_process = true;
    LockstepEngine local(bus, lo);
    CountingSource src(10);
    const LockstepRun r = local.run(src);
    assert_true(r.account.stopped_early);
    assert_int_equal(r.account.epochs_published, 3);
    assert_false(r.account.valid());
}

static void test_clean_and_duplicated_trials(void**)
{
    const TrialRunResult clean = run_one("", 60.0);
    assert_true(clean.loop.valid());
    assert_int_equal(clean.loop.answered, 61);
    assert_int_equal(clean.loop.epochs_published, 61);
    const TrialRunResult dup = run_one("duplicate_every=7", 60.0);
    assert_true(dup.loop.valid());
    assert_true(dup.loop.faults.duplicated > 0);
    assert_true(same_result(clean.result, dup.result));
}

static void test_dropped_measurement_is_a_missed_epoch(void**)
{
    const TrialRunResult r = run_one("drop=1,channels=SEPNAV_GNSS_MEAS,epochs=10-10", 60.0);
    assert_int_equal(r.loop.epochs_published, 61);
    assert_int_equal(r.loop.missed, 1);
    assert_int_equal(r.loop.first_missed, 10);
    assert_int_equal(r.loop.answered, 60);
    assert_int_equal(r.result.missed_epochs, 1);  // the assessor was told
    assert_false(r.loop.valid());
    // A dropped truth message: answered in time, but the assessor lost the epoch's truth.
    const TrialRunResult t = run_one("drop=1,channels=SEPNAV_ATTITUDE,epochs=20-20", 60.0);
    assert_int_equal(t.loop.missed, 1);
    assert_int_equal(t.loop.first_missed, 20);
    // A corrupted answer of the fsw (its private bus, relayed).
    const TrialRunResult c = run_one("corrupt=1,channels=SEPNAV_NAV_SOLUTION,epochs=30-30", 60.0);
    assert_int_equal(c.loop.corrupted, 1);
    assert_int_equal(c.loop.first_corrupted, 30);
    assert_int_equal(c.loop.answered + c.loop.missed + c.loop.corrupted, 61);
    assert_false(c.loop.valid());
    // A lost trial start: start-of-trial data, whatever the epochs say.
    const TrialRunResult s = run_one("drop=1,channels=SEPNAV_TRIAL,epochs=-1--1", 60.0);
    assert_false(s.loop.valid());
    assert_true(s.loop.invalid_reason().find("start-of-trial") != std::string::npos);
    // A delayed measurement is answered late: missed in lockstep.
    const TrialRunResult d = run_one("delay=1,channels=SEPNAV_GNSS_MEAS,epochs=15-15", 60.0);
    assert_int_equal(d.loop.missed, 1);
    assert_int_equal(d.loop.late_answers, 1);
    // A lost result.
    const TrialRunResult res = run_one("drop=1,channels=SEPNAV_TRIAL_RESULT", 60.0);
    assert_false(res.loop.have_result);
    assert_true(res.loop.invalid_reason().find("no trial result") != std::string::npos);
}

static void test_negative_array_count_is_one_undecodable_message(void**)
{
    // A nav_solution_t whose num_used reads -1 (one corrupted byte pair): the generated C++ decoder throws on it
    // (std::vector::resize of the count). The assessor and the engine must count it and go on, not terminate.
    nav_solution_t sol{};
    sol.trial = 0;
    sol.epoch = 3;
    sol.num_used = 0;
    std::vector<std::uint8_t> b(static_cast<std::size_t>(sol.getEncodedSize()));
    sol.encode(b.data(), 0, static_cast<int>(b.size()));
    // fingerprint 8, utime 8, trial 4, epoch 8, status 2, problem 1, limited_feasible 3, full_feasible 3: num_used.
    b[37] = 0xff;
    b[38] = 0xff;
    nav_solution_t probe;
    bool threw = false;
    try {
        probe.decode(b.data(), 0, static_cast<int>(b.size()));
    } catch (const std::exception&) {
        threw = true;
    }
    assert_true(threw);  // what the guard is for
    InProcessLoop loop(InProcessOptions{nullptr, "", true, nullptr, true});
    loop.shared_bus().publish(SEPNAV_CH_NAV_SOLUTION, b.data(), static_cast<unsigned>(b.size()));
    TrialWorld world(default_physics(), short_sil(10.0), 3, 0);
    TrialRunOptions ro;
    ro.seed = 3;
    ro.reference_every = 0;
    const TrialRunResult r = run_trial(loop.bus(), world, 0, ro);
    assert_true(r.loop.valid());
    assert_int_equal(loop.assessor().decode_errors(), 1);
}

static void test_every_fault_kind_is_accounted(void**)
{
    // Every channel, every kind: the trial ends (no hang), every epoch is in exactly one class, the trial is
    // invalid. Repeated: the same account (deterministic).
    const std::string spec = "drop=0.05,corrupt=0.01,delay=0.02,reorder=0.02";
    const TrialRunResult a = run_one(spec, 300.0, 2);
    const TrialRunResult b = run_one(spec, 300.0, 2);
    const LoopAccount& l = a.loop;
    assert_int_equal(l.answered + l.missed + l.corrupted, l.epochs_published);
    assert_true(l.faults.dropped > 0 && l.faults.corrupted > 0 && l.faults.delayed > 0 && l.faults.reordered > 0);
    assert_false(l.valid());
    assert_true(l.answered > 0);
    assert_int_equal(l.answered, b.loop.answered);
    assert_int_equal(l.missed, b.loop.missed);
    assert_int_equal(l.corrupted, b.loop.corrupted);
    assert_int_equal(l.faults.total(), b.loop.faults.total());
    // Everything lost in a row stops the trial, in-process without an exception.
    const TrialRunResult gone = run_one("drop=1,channels=SEPNAV_GNSS_MEAS,epochs=5-60", 60.0);
    assert_true(gone.loop.stopped_early);
    assert_true(gone.loop.invalid_reason().find("epochs 5..9 of trial 0") != std::string::npos);
}

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fault_spec),
        cmocka_unit_test(test_fault_decisions),
        cmocka_unit_test(test_answers_matched_exactly),
        cmocka_unit_test(test_peer_lost_across_processes),
        cmocka_unit_test(test_clean_and_duplicated_trials),
        cmocka_unit_test(test_dropped_measurement_is_a_missed_epoch),
        cmocka_unit_test(test_negative_array_count_is_one_undecodable_message),
        cmocka_unit_test(test_every_fault_kind_is_accounted),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
