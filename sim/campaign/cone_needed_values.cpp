// fill_needed_cone_values (cone_geometry.hpp): the cone values the critical search needs, the rest left blocked.
#include <algorithm>
#include <cmath>

#include "campaign/cone_geometry.hpp"
#include "campaign/four_largest.hpp"

namespace sepnav {

void fill_needed_cone_values(const ConeGeometry& geo, const std::array<int, kModes>& window_epochs,
                             std::vector<float>& out, ConePruneStats* stats)
{
    const int E = geo.epochs(), S = geo.satellites();
    out.assign(static_cast<std::size_t>(S) * E, kConeBlockedCos);
    if (stats) *stats = ConePruneStats{static_cast<std::uint64_t>(S) * E, 0};
    if (E == 0 || S == 0) return;
    // The longest window that fits the trial; none: no problem can be solved, every result stays blocked.
    int window = 0;
    for (int L : window_epochs)
        if (L >= 1 && L <= E) window = std::max(window, L);
    if (window == 0) return;
    std::uint64_t computed = 0;
    const double rate = geo.cosine_rate_bound() * geo.step_s();  // per epoch
    if (!std::isfinite(rate)) {  // no bound: every value
        for (int s = 0; s < S; ++s)
            for (int e = 0; e < E; ++e) out[static_cast<std::size_t>(s) * E + e] = geo.value(s, e);
        if (stats) stats->computed = static_cast<std::uint64_t>(S) * E;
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
            out[static_cast<std::size_t>(s) * E + coarse_epoch(i)] = geo.value(s, coarse_epoch(i), gc[static_cast<std::size_t>(s) * nc + i]);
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
    // tau exactly, over the window at that start (its values are kept: they are the true ones).
    FourLargest f(kConeBlockedCos);
    for (int s = 0; s < S; ++s) {
        float* a = out.data() + static_cast<std::size_t>(s) * E;
        float mn = 1.0f;
        for (int e = t_best; e < t_best + window; ++e) {
            if (e % K != 0) a[e] = geo.value(s, e), ++computed;
            mn = std::min(mn, a[e]);
        }
        f.push(mn);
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
        float* a = out.data() + static_cast<std::size_t>(s) * E;
        const double* g = gc.data() + static_cast<std::size_t>(s) * nc;
        for (int i = 0; i + 1 < nc; ++i) {
            const int e0 = coarse_epoch(i), e1 = coarse_epoch(i + 1);
            // The largest the cosine can reach between the two samples.
            if (0.5 * (g[i] + g[i + 1] + rate * (e1 - e0)) + kRound < needed) continue;
            // The epochs where the bound min(g0 + rate (e - e0), g1 + rate (e1 - e)) reaches the threshold, widened
            // by one epoch each side against the division's rounding (a wider range only computes more).
            const int lo = std::max(e0 + 1, static_cast<int>(std::floor(e0 + (needed - kRound - g[i]) / rate)) - 1);
            const int hi = std::min(e1 - 1, static_cast<int>(std::ceil(e1 - (needed - kRound - g[i + 1]) / rate)) + 1);
            for (int e = lo; e <= hi; ++e) {
                if (e >= t_best && e < t_best + window) continue;  // computed above
                const float v = geo.value(s, e);
                a[e] = v < tau_keep ? kConeBlockedCos : v;
                ++computed;
            }
        }
    }
    for (int s = 0; s < S; ++s) {
        float* a = out.data() + static_cast<std::size_t>(s) * E;
        auto lower = [&](int e) {
            if (a[e] < tau_keep) a[e] = kConeBlockedCos;
        };
        for (int i = 0; i < nc; ++i) lower(coarse_epoch(i));
        for (int e = t_best; e < t_best + window; ++e) lower(e);
    }
    if (stats) stats->computed = computed;
}

}  // namespace sepnav
