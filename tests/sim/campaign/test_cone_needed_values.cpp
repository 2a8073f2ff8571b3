// The cone estimator's search computes only the values it needs (sim/campaign/cone_geometry.hpp): its critical
// half-angles must equal, bit for bit, those of the full satellites x epochs array on every configuration that
// changes the geometry or the threshold (both axes, co-rotating air or not, patch antenna, no Earth blockage, all
// four systems, other steps and windows); the rate bound it rests on must hold on every satellite and epoch; the
// run-wise search (critical_cosines) must equal a brute-force one on random arrays.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "campaign/campaign_config.hpp"
#include "campaign/cone_estimator.hpp"
#include "campaign/cone_geometry.hpp"
#include "io/physics_keys.hpp"
#include "io/scenario.hpp"
#include "sil/sil_config.hpp"

#include "common/cmocka_cpp.hpp"

using namespace sepnav;

namespace {

struct Setup {
    TrialConfig physics;
    SilConfig sil;
    CampaignConfig campaign;
};

// A shipped campaign scenario with overrides, one "section.key = value" per line: each replaces the key in its
// section or is added to it (the section too, when the file has none).
Setup load(const std::string& scenario, const std::string& extra)
{
    const io::ScenarioSchema schema = campaign_schema();
    std::string text;
    FILE* f = std::fopen((std::string(SEPNAV_SCENARIO_DIR) + "/campaign/" + scenario + ".toml").c_str(), "rb");
    assert_non_null(f);
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
    std::fclose(f);
    std::size_t pos = 0;
    while (pos < extra.size()) {
        std::size_t end = extra.find('\n', pos);
        if (end == std::string::npos) end = extra.size();
        const std::string line = extra.substr(pos, end - pos);
        pos = end + 1;
        if (line.empty()) continue;
        const std::size_t dot = line.find('.'), eq = line.find('=');
        const std::string section = line.substr(0, dot), key = line.substr(dot + 1, line.find(' ', dot) - dot - 1);
        const std::string value = line.substr(eq + 1);
        const std::string header = "[" + section + "]\n";
        std::size_t h = text.find(header);
        if (h == std::string::npos) {
            text += "\n" + header + key + " =" + value + "\n";
            continue;
        }
        const std::size_t body = h + header.size();
        std::size_t next = text.find("\n[", body);
        if (next == std::string::npos) next = text.size();
        const std::size_t k = text.find("\n" + key + " ", body - 1);
        if (k != std::string::npos && k < next) {
            const std::size_t le = text.find('\n', k + 1);
            text.replace(k + 1, le - k - 1, key + " =" + value);
        } else {
            text.insert(body, key + " =" + value + "\n");
        }
    }
    const io::Scenario sc = io::parse_scenario(text, scenario + ".toml", schema);
    return {io::trial_config_from(sc), sil_config_from(sc), campaign_config_from(sc)};
}

// critical_for (only the needed values) against critical_cosines on the whole array, for n trials.
std::uint64_t compare_pruned_with_full(const std::string& scenario, const std::string& extra, int n,
                                       double* computed_fraction = nullptr)
{
    const Setup s = load(scenario, extra);
    const ConeEstimator cone(s.physics, s.sil, s.campaign);
    const auto atm = make_atmosphere(s.physics.atmosphere);
    std::uint64_t values = 0, computed = 0;
    ConeNeededValues reused;  // across the trials, as the estimator's own
    for (int trial = 0; trial < n; ++trial) {
        const TrialDraw d = draw_trial_context(s.physics, s.sil, *atm, 7, static_cast<std::uint64_t>(trial));
        const auto pruned = cone.critical_for(d, cone.axis());
        const std::vector<float> all = cone.cone_cosines(d, cone.axis());
        const auto c = critical_cosines(all, cone.satellites(), cone.epochs(d), cone.window_epochs());
        for (int k = 0; k < kOutcomes; ++k) {
            const double full = c[k] < -1.0f ? std::numeric_limits<double>::infinity() : std::acos(static_cast<double>(c[k]));
            if (std::memcmp(&full, &pruned[k], sizeof full) != 0)
                fail_msg("%s [%s] trial %d outcome %d: needed values %.17g, whole array %.17g", scenario.c_str(),
                         extra.c_str(), trial, k, pruned[k], full);
        }
        ConeGeometry geo;
        std::vector<const SatelliteRecord*> sats;
        for (int j = 0; j < cone.satellites(); ++j) sats.push_back(&cone.satellite(j));
        geo.build(d, cone.axis(), sats, s.physics, s.sil, s.campaign, cone.antenna_limit_rad());
        ConeNeededValues& needed = reused;
        ConePruneStats st;
        fill_needed_cone_values(geo, cone.window_epochs(), needed, &st);
        // The reused buffer gives the estimator's results too (what the last trial wrote is cleared), and every
        // value above kConeBlockedCos lies inside its satellite's span.
        const auto r = critical_cosines(needed, cone.window_epochs());
        for (int k = 0; k < kOutcomes; ++k)
            if (r[k] != c[k]) fail_msg("%s trial %d outcome %d: reused buffer %.9g, whole array %.9g", scenario.c_str(), trial, k, r[k], c[k]);
        for (int sv = 0; sv < needed.satellites; ++sv)
            for (int e = 0; e < needed.epochs; ++e)
                if (needed.values[static_cast<std::size_t>(sv) * needed.epochs + e] > kConeBlockedCos &&
                    !(e >= needed.span[sv].first && e < needed.span[sv].second))
                    fail_msg("%s trial %d: satellite %d epoch %d outside its span", scenario.c_str(), trial, sv, e);
        values += st.values;
        computed += st.computed;
    }
    if (computed_fraction) *computed_fraction = static_cast<double>(computed) / static_cast<double>(values);
    std::string label = extra;
    std::replace(label.begin(), label.end(), '\n', ';');
    print_message("%s [%s]: %d trials identical, %.1f %% of the values computed\n", scenario.c_str(), label.c_str(), n,
                  100.0 * static_cast<double>(computed) / static_cast<double>(values));
    return computed;
}

}  // namespace

static void test_spin_needed_values_give_the_whole_arrays_results(void**)
{
    double f = 1.0;
    compare_pruned_with_full("spin_sep3", "", 60, &f);
    // The search must actually skip most values (else the pruning silently stopped working).
    if (f > 0.4) fail_msg("%.1f %% of the values computed", 100.0 * f);
    compare_pruned_with_full("spin_sep3", "gnss.systems = \"all\"\n", 25);
    compare_pruned_with_full("spin_sep3", "antenna.pattern = \"patch\"\n", 25);
    compare_pruned_with_full("spin_sep3", "gnss.earth_blockage = false\n", 25);
    compare_pruned_with_full("spin_sep3", "gnss.grazing_margin_km = 0.0\n", 25);
    compare_pruned_with_full("spin_sep3", "campaign.cone_step_s = 1.0\n", 15);
    compare_pruned_with_full("spin_sep3", "campaign.cone_step_s = 7.0\ncampaign.cone_sat_node_step_s = 1800.0\n", 25);
    compare_pruned_with_full("spin_sep3", "sil.duration_s = 10619.0\n", 10);
    compare_pruned_with_full("spin_sep3", "separation.sep_omega_n_3sigma_deg_s = 0.0\n", 25);
}

static void test_aero_needed_values_give_the_whole_arrays_results(void**)
{
    compare_pruned_with_full("aero_dx010_sep3", "", 40);
    compare_pruned_with_full("aero_dx015_sep3", "", 40);
    compare_pruned_with_full("aero_dx010_sep3", "campaign.cone_axis = \"momentum\"\n", 20);
    compare_pruned_with_full("aero_dx010_sep3", "atmosphere.corotating = false\n", 20);
    compare_pruned_with_full("aero_dx015_sep3", "gnss.systems = \"all\"\nantenna.pattern = \"patch\"\n", 20);
    compare_pruned_with_full("aero_dx010_sep3", "sil.duration_s = 2655.0\n", 20);
}

// Every satellite's cosine changes between neighbouring epochs by at most the bound times the step.
static void test_cosine_rate_bound_holds(void**)
{
    for (const char* sc : {"spin_sep3", "aero_dx010_sep3"}) {
        for (const char* extra : {"", "gnss.systems = \"all\"\n", "atmosphere.corotating = false\n"}) {
            if (std::string(sc) == "spin_sep3" && std::string(extra).find("corotating") != std::string::npos) continue;
            const Setup s = load(sc, extra);
            const ConeEstimator cone(s.physics, s.sil, s.campaign);
            const auto atm = make_atmosphere(s.physics.atmosphere);
            std::vector<const SatelliteRecord*> sats;
            for (int j = 0; j < cone.satellites(); ++j) sats.push_back(&cone.satellite(j));
            double worst = 0.0;
            for (std::uint64_t trial = 0; trial < 6; ++trial) {
                const TrialDraw d = draw_trial_context(s.physics, s.sil, *atm, 11, trial);
                ConeGeometry geo;
                geo.build(d, cone.axis(), sats, s.physics, s.sil, s.campaign, cone.antenna_limit_rad());
                const double bound = geo.cosine_rate_bound();
                assert_true(std::isfinite(bound) && bound > 0.0);
                for (int sv = 0; sv < geo.satellites(); ++sv) {
                    double prev = 0.0;
                    for (int e = 0; e < geo.epochs(); ++e) {
                        double c;
                        (void)geo.value(sv, e, c);
                        if (e > 0) worst = std::max(worst, std::fabs(c - prev) / geo.step_s() / bound);
                        prev = c;
                    }
                }
            }
            std::string label = extra;
            std::replace(label.begin(), label.end(), '\n', ';');
            print_message("%s [%s]: largest |d cos / dt| %.3f of the bound\n", sc, label.c_str(), worst);
            if (!(worst < 1.0)) fail_msg("%s [%s]: the cosine changed at %.3f times the bound", sc, extra, worst);
            // ... and the bound is not so loose that the pruning could not work.
            if (worst < 0.05) fail_msg("%s [%s]: the bound is %.0f times the largest rate", sc, extra, 1.0 / worst);
        }
    }
}

// The run-wise search against the definition: for each window start, the k-th largest over the satellites of the
// window's smallest cosine; its maximum over the starts (kBlockedCos when a window holds a blocked value).
static void test_critical_cosines_match_brute_force(void**)
{
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (int rep = 0; rep < 300; ++rep) {
        const int ns = 3 + static_cast<int>(rng() % 12), ne = 1 + static_cast<int>(rng() % 200);
        const std::array<int, kModes> w = {1 + static_cast<int>(rng() % 20), 1 + static_cast<int>(rng() % 60),
                                           1 + static_cast<int>(rng() % 120)};
        const double p_blocked = (rng() % 4) * 0.25;
        std::vector<float> a(static_cast<std::size_t>(ns) * ne);
        for (float& v : a) v = (static_cast<double>(rng() % 1000) / 1000.0 < p_blocked) ? kConeBlockedCos : u(rng);
        const auto got = critical_cosines(a, ns, ne, w);
        for (int m = 0; m < kModes; ++m) {
            float want[2] = {kConeBlockedCos, kConeBlockedCos};
            for (int t = 0; t + w[m] <= ne; ++t) {
                std::vector<float> mins;
                for (int s = 0; s < ns; ++s) {
                    float mn = 1.0f;
                    for (int e = t; e < t + w[m]; ++e) mn = std::min(mn, a[static_cast<std::size_t>(s) * ne + e]);
                    mins.push_back(mn);
                }
                std::sort(mins.begin(), mins.end(), [](float x, float y) { return x > y; });
                want[0] = std::max(want[0], mins[2]);
                if (ns >= 4) want[1] = std::max(want[1], mins[3]);
            }
            for (int k = 0; k < 2; ++k)
                if (got[k * kModes + m] != want[k])
                    fail_msg("rep %d (%d x %d, window %d): k=%d got %.9g want %.9g", rep, ns, ne, w[m], k + 3,
                             got[k * kModes + m], want[k]);
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_critical_cosines_match_brute_force),
        cmocka_unit_test(test_cosine_rate_bound_holds),
        cmocka_unit_test(test_spin_needed_values_give_the_whole_arrays_results),
        cmocka_unit_test(test_aero_needed_values_give_the_whole_arrays_results),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
