// fill_needed_cone_values (cone_geometry.hpp): the cone values the critical search needs, the rest left blocked.
#include <algorithm>
#include <cmath>

#include "campaign/cone_geometry.hpp"
#include "campaign/four_largest.hpp"

namespace sepnav {

void fill_needed_cone_values(const ConeGeometry& geo, const std::array<int, kModes>& window_epochs,
                             ConeNeededValues& nv, ConePruneStats* stats)
{
    const int E = geo.epochs(), S = geo.satellites();
    // Clear what the last trial wrote; then every value is kConeBlockedCos, whatever the new layout. A trial that
    // ended in an exception left its spans unfinished (clean false): everything is cleared.
    if (!nv.clean) {
        std::fill(nv.values.begin(), nv.values.end(), kConeBlockedCos);
    } else {
        for (int s = 0; s < nv.satellites; ++s) {
            const auto [first, last] = nv.span[static_cast<std::size_t>(s)];
            if (first < last)
                std::fill(nv.values.begin() + static_cast<std::ptrdiff_t>(s) * nv.epochs + first,
                          nv.values.begin() + static_cast<std::ptrdiff_t>(s) * nv.epochs + last, kConeBlockedCos);
        }
    }
    nv.values.resize(static_cast<std::size_t>(S) * E, kConeBlockedCos);
    nv.satellites = S;
    nv.epochs = E;
    nv.span.assign(static_cast<std::size_t>(S), {E, 0});
    nv.clean = false;
    std::vector<float>& out = nv.values;
    // The pass's writes go through keep(), which widens the satellite's span for a value above kConeBlockedCos;
    // the samples' and the tau window's are widened for at the end, once lowered.
    auto widen = [&](int s, int e) {
        auto& sp = nv.span[static_cast<std::size_t>(s)];
        sp.first = std::min(sp.first, e);
        sp.second = std::max(sp.second, e + 1);
    };
    auto keep = [&](int s, int e, float v) {
        out[static_cast<std::size_t>(s) * E + e] = v;
        if (v > kConeBlockedCos) widen(s, e);
    };
    if (stats) *stats = ConePruneStats{static_cast<std::uint64_t>(S) * E, 0};
    if (E == 0 || S == 0) {
        nv.clean = true;
        return;
    }
    // The longest window that fits the trial; none: no problem can be solved, every result stays blocked.
    int window = 0;
    for (int L : window_epochs)
        if (L >= 1 && L <= E) window = std::max(window, L);
    if (window == 0) {
        nv.clean = true;
        return;
    }
    std::uint64_t computed = 0;
    const double rate = geo.cosine_rate_bound() * geo.step_s();  // per epoch
    if (!std::isfinite(rate)) {  // no bound: every value
        for (int s = 0; s < S; ++s)
            for (int e = 0; e < E; ++e) keep(s, e, geo.value(s, e));
        if (stats) stats->computed = static_cast<std::uint64_t>(S) * E;
        nv.clean = true;
        return;
    }

    // Exact samples every K epochs and at the last one; their cosines bound the epochs between them.
    const int K = std::max(1, static_cast<int>(kConeCoarseSpacingS / geo.step_s()));
    const int nc = (E - 1) / K + 1 + ((E - 1) % K != 0);
    auto coarse_epoch = [&](int i) { return std::min(i * K, E - 1); };
    thread_local std::vector<double> gc;
    gc.resize(static_cast<std::size_t>(S) * nc);
    for (int s = 0; s < S; ++s)
        for (int i = 0; i < nc; ++i)
            out[static_cast<std::size_t>(s) * E + coarse_epoch(i)] =
                geo.value(s, coarse_epoch(i), gc[static_cast<std::size_t>(s) * nc + i]);
    computed += static_cast<std::uint64_t>(S) * nc;

    // A start for tau: the coarse start whose samples inside the window give the largest 4th satellite minimum
    // (a guess only: any start gives a valid tau, a good one a high one).
    const int per_window = (window - 1) / K + 1;  // coarse samples inside [i K, i K + window)
    int t_best = 0;
    float best = kConeBlockedCos - 1.0f;
    for (int i = 0; i * K + window <= E; ++i) {
        FourLargest f(kConeBlockedCos);
        for (int s = 0; s < S; ++s) {
            const float* a = out.data() + static_cast<std::size_t>(s) * E;
            float mn = a[i * K];
            for (int q = 1; q < per_window && mn > kConeBlockedCos; ++q) mn = std::min(mn, a[(i + q) * K]);
            f.push(mn);
        }
        if (f.v[3] > best) {
            best = f.v[3];
            t_best = i * K;
        }
    }
    // tau exactly, over the window at that start (its values are kept: they are the true ones). A satellite's
    // window minimum is at most its samples' minimum there, so, visited from the largest samples' minimum down,
    // one whose samples' minimum is not above the 4th largest found so far cannot change it: its window is left
    // to the pass below (window_done false).
    thread_local std::vector<std::pair<float, int>> order;
    thread_local std::vector<char> window_done;
    order.clear();
    window_done.assign(static_cast<std::size_t>(S), 0);
    for (int s = 0; s < S; ++s) {
        const float* a = out.data() + static_cast<std::size_t>(s) * E;
        float mn = 1.0f;
        for (int e = (t_best + K - 1) / K * K; e < t_best + window; e += K) mn = std::min(mn, a[e]);
        order.emplace_back(mn, s);
    }
    std::sort(order.begin(), order.end(), [](const auto& x, const auto& y) { return x.first > y.first || (x.first == y.first && x.second < y.second); });
    FourLargest f(kConeBlockedCos);
    for (const auto& [sample_min, s] : order) {
        if (!(sample_min > f.v[3])) break;  // nor can any after it
        float* a = out.data() + static_cast<std::size_t>(s) * E;
        float mn = 1.0f;
        for (int e = t_best; e < t_best + window; ++e) {
            if (e % K != 0) a[e] = geo.value(s, e), ++computed;
            mn = std::min(mn, a[e]);
        }
        f.push(mn);
        window_done[static_cast<std::size_t>(s)] = 1;
    }
    const double tau = f.v[3];
    // Below this a value is not needed: surely under tau (by more than a float's rounding near 1) or surely at or
    // below the antenna limit's cosine (blocked in any case).
    const double needed = std::max(geo.cos_limit(), tau - 1e-6);
    // A computed value below tau is not needed either: it is lowered to blocked, which shortens the runs the
    // search visits (the samples' and the tau window's too, below).
    const float tau_keep = static_cast<float>(tau);
    constexpr double kRound = 1e-9;  // the cosines' own rounding, far above double precision
    for (int s = 0; s < S; ++s) {
        const double* g = gc.data() + static_cast<std::size_t>(s) * nc;
        for (int i = 0; i + 1 < nc; ++i) {
            const int e0 = coarse_epoch(i), e1 = coarse_epoch(i + 1);
            // The largest the cosine can reach between the two samples.
            if (0.5 * (g[i] + g[i + 1] + rate * (e1 - e0)) + kRound < needed) continue;
            // The epochs where the bound min(g0 + rate (e - e0), g1 + rate (e1 - e)) reaches the threshold, widened
            // by one epoch each side against the division's rounding (a wider range only computes more).
            const int lo = std::max(e0 + 1, static_cast<int>(std::floor(e0 + (needed - kRound - g[i]) / rate)) - 1);
            const int hi = std::min(e1 - 1, static_cast<int>(std::ceil(e1 - (needed - kRound - g[i + 1]) / rate)) + 1);
            const bool done = window_done[static_cast<std::size_t>(s)] != 0;
            for (int e = lo; e <= hi; ++e) {
                if (done && e >= t_best && e < t_best + window) continue;  // computed above
                const float v = geo.value(s, e);
                keep(s, e, v < tau_keep ? kConeBlockedCos : v);
                ++computed;
            }
        }
    }
    for (int s = 0; s < S; ++s) {
        float* a = out.data() + static_cast<std::size_t>(s) * E;
        auto lower = [&](int e) {
            if (a[e] < tau_keep) a[e] = kConeBlockedCos;
            if (a[e] > kConeBlockedCos) widen(s, e);
        };
        for (int i = 0; i < nc; ++i) lower(coarse_epoch(i));
        if (window_done[static_cast<std::size_t>(s)])
            for (int e = t_best; e < t_best + window; ++e) lower(e);
    }
    if (stats) stats->computed = computed;
    nv.clean = true;
}

}  // namespace sepnav
