// KeyedSeries (sim/sil/keyed_series.hpp), the assessor's message store, against std::map on the same operations:
// in-order, reordered and duplicate inserts, operator[] overwrites, lookups, ordered iteration; and a cleared
// series reused for a second "trial" holds exactly the second one's entries.
#include <map>
#include <random>
#include <string>
#include <vector>

#include "sil/keyed_series.hpp"

#include <cstdarg>
#include <cstddef>
#include <csetjmp>
extern "C" {
#include <cmocka.h>
}

using namespace sepnav;

namespace {

// A value with a heap part, as nav_solution_t has (its satellite lists).
struct Message {
    int64_t tag = 0;
    std::vector<int> list;
};

void assert_same(const KeyedSeries<Message>& s, const std::map<int64_t, Message>& m)
{
    assert_int_equal(s.size(), m.size());
    auto it = m.begin();
    for (const auto& [key, value] : s) {
        assert_int_equal(key, it->first);
        assert_int_equal(value.tag, it->second.tag);
        assert_true(value.list == it->second.list);
        ++it;
    }
    for (int64_t key = -3; key < 80; ++key) {
        const auto f = s.find(key);
        const auto g = m.find(key);
        assert_true((f == s.end()) == (g == m.end()));
        if (f != s.end()) assert_int_equal(f->second.tag, g->second.tag);
    }
}

void run_trial(KeyedSeries<Message>& s, std::map<int64_t, Message>& m, std::mt19937& rng, int64_t tag0)
{
    // Mostly increasing keys, some repeated, some late by a few (a reordering fault), some overwritten.
    std::uniform_int_distribution<int> step(0, 9);
    int64_t key = 0;
    for (int n = 0; n < 60; ++n) {
        const int r = step(rng);
        const int64_t k = r == 0 ? key : r == 1 ? std::max<int64_t>(0, key - 3) : ++key;
        Message v{tag0 + n, std::vector<int>(static_cast<size_t>(r + 1), n)};
        if (r == 2) {
            s[k] = v;
            m[k] = v;
        } else {
            assert_int_equal(s.emplace(k, v), m.emplace(k, v).second);
        }
    }
    assert_same(s, m);
}

void test_keyed_series_is_a_map_on_the_assessors_operations(void**)
{
    std::mt19937 rng(7);
    KeyedSeries<Message> s;
    std::map<int64_t, Message> m;
    run_trial(s, m, rng, 0);
    // The next trial in the same (cleared) series.
    s.clear();
    m.clear();
    assert_true(s.empty());
    assert_true(s.find(5) == s.end());
    run_trial(s, m, rng, 1000);
    // operator[] of an absent key inserts a default value in its place.
    assert_int_equal(s[-1].tag, 0);
    m[-1];
    assert_same(s, m);
}

}  // namespace

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_keyed_series_is_a_map_on_the_assessors_operations),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
