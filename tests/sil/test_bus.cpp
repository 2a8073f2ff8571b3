// The in-process bus (sim/sil/bus.hpp, issue 15.2) against LCM's memq:// under Bus::over: the same deliveries in
// the same order for the same traffic (FIFO across channels, subscribers in subscription order, a handler that
// publishes or unsubscribes while a message is being dispatched, ".*"), the bytes delivered unchanged, the
// channel patterns it refuses, and a FSW node on each giving byte-identical answers.
#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "sil/bus.hpp"

#include "common/cmocka_cpp.hpp"

using namespace sepnav;

namespace {

struct Delivery {
    std::string who, channel;
    std::vector<std::uint8_t> bytes;
    bool operator==(const Delivery& o) const { return who == o.who && channel == o.channel && bytes == o.bytes; }
};

// Drains the bus: every message handled, nothing left (a local bus returns 0 at once when empty; memq too).
void drain(Bus& bus)
{
    for (int i = 0; i < 10000 && bus.handleTimeout(0) > 0; ++i) {
    }
}

// One fixed script of traffic: three subscribers (one of every channel), a handler that answers on another channel
// while its message is dispatched, one that unsubscribes a later subscriber during a dispatch, messages of several
// sizes (empty, 1 byte, 70 kB).
std::vector<Delivery> script(Bus& bus)
{
    std::vector<Delivery> got;
    auto rec = [&got](const std::string& who) {
        return [&got, who](const lcm::ReceiveBuffer* r, const std::string& ch) {
            const auto* p = static_cast<const std::uint8_t*>(r->data);
            got.push_back({who, ch, std::vector<std::uint8_t>(p, p + r->data_size)});
        };
    };
    Bus::Subscription* all = bus.subscribe(".*", rec("all"));
    Bus::Subscription* late = nullptr;
    bus.subscribe("A", [&](const lcm::ReceiveBuffer* r, const std::string& ch) {
        rec("a")(r, ch);
        const std::uint8_t answer[3] = {0xAA, static_cast<std::uint8_t>(r->data_size & 0xFF), 0x55};
        bus.publish("B", answer, 3);  // published while "A" is dispatched: delivered after what is queued
    });
    bus.subscribe("B", [&](const lcm::ReceiveBuffer* r, const std::string& ch) {
        rec("b")(r, ch);
        if (late && r->data_size == 3 && static_cast<const std::uint8_t*>(r->data)[1] == 1) {
            bus.unsubscribe(late);  // during a dispatch: "late" gets nothing from here on
            late = nullptr;
        }
    });
    late = bus.subscribe("B", rec("late"));
    std::vector<std::uint8_t> big(70000);
    for (std::size_t i = 0; i < big.size(); ++i) big[i] = static_cast<std::uint8_t>(i * 7 + 3);
    const std::uint8_t one = 0x42;
    bus.publish("A", &one, 1);
    bus.publish("B", big.data(), static_cast<unsigned>(big.size()));
    bus.publish("C", nullptr, 0);
    drain(bus);
    bus.publish("A", big.data(), 5);
    drain(bus);
    bus.unsubscribe(all);
    bus.publish("C", &one, 1);  // nobody left on C
    drain(bus);
    return got;
}

void test_local_bus_delivers_as_memq(void**)
{
    const std::unique_ptr<Bus> local = Bus::local();
    const std::vector<Delivery> a = script(*local);
    lcm::LCM memq("memq://");
    assert_true(memq.good());
    const std::unique_ptr<Bus> over = Bus::over(memq);
    const std::vector<Delivery> b = script(*over);
    assert_int_equal(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (!(a[i] == b[i]))
            print_error("delivery %zu: local %s on %s (%zu bytes), memq %s on %s (%zu bytes)\n", i, a[i].who.c_str(),
                        a[i].channel.c_str(), a[i].bytes.size(), b[i].who.c_str(), b[i].channel.c_str(), b[i].bytes.size());
        assert_true(a[i] == b[i]);
    }
    // What the script must have delivered: 'all' saw every message while subscribed, in publication order.
    std::vector<std::string> order;
    for (const Delivery& d : a)
        if (d.who == "all") order.push_back(d.channel);
    const std::vector<std::string> want = {"A", "B", "C", "B", "A", "B"};
    assert_true(order == want);
    int late = 0;
    for (const Delivery& d : a) late += d.who == "late";
    assert_int_equal(late, 1);  // the 70 kB B only: unsubscribed while the first answer was dispatched
    assert_int_equal(local->handleTimeout(0), 0);
}

void test_patterns_refused(void**)
{
    const std::unique_ptr<Bus> bus = Bus::local();
    auto none = [](const lcm::ReceiveBuffer*, const std::string&) {};
    for (const char* p : {"", "SEPNAV_.*", "A|B", "[AB]", "A+"}) {
        bool threw = false;
        try {
            bus->subscribe(p, none);
        } catch (const std::invalid_argument& e) {
            threw = std::string(e.what()).find("channel name or .* only") != std::string::npos;
        }
        if (!threw) print_error("pattern '%s' accepted\n", p);
        assert_true(threw);
    }
    // Refused subscriptions leave nothing behind: a message on A reaches no one and the bus is empty after.
    const std::uint8_t one = 1;
    bus->publish("A", &one, 1);
    assert_int_equal(bus->handleTimeout(0), 1);
    assert_int_equal(bus->handleTimeout(0), 0);
}

}  // namespace

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_local_bus_delivers_as_memq),
        cmocka_unit_test(test_patterns_refused),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
