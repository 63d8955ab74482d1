// model/reachability: the forward levels of analyse_reachability, which looks again only
// at the actions that read a variable that gained a value, equal those of the plain
// relaxed planning graph, which looks at every action in every level (written here
// as the reference), on the benchmark instances and on random ground problems.
#include <catch2/catch.hpp>

#include <filesystem>
#include <vector>

#include <hybrid/model/lower.hpp>
#include <hybrid/model/reachability.hpp>

#include "legged/domain.hpp"
#include "legged/load.hpp"
#include "manipulation/domain.hpp"
#include "manipulation/load.hpp"
#include "support/random_domain.hpp"

namespace reachability_test {
using namespace hybrid;

namespace {

/// The earliest level of every fact, every action examined in every level.
std::vector<int> plain_levels(const model::ground_problem& g) {
    const model::state_variables vars(g);
    const auto pre = model::detail::own_preconditions(g, vars);
    std::vector<int> earliest(vars.num_facts(), model::unreachable);
    const auto init = vars.values(g.initial);
    for (std::int32_t x = 0; x < vars.size(); ++x) earliest[vars.fact(x, init[x])] = 0;
    auto possible = [&](const model::var_test& t, int level) {
        for (std::int32_t v = 0; v < vars.domain(t.var); ++v)
            if ((v == t.value) == t.eq && earliest[vars.fact(t.var, v)] <= level) return true;
        return false;
    };
    for (int level = 0;; ++level) {
        std::vector<std::int32_t> fresh;
        for (const auto& eff : g.effects) {
            const std::int32_t a = eff.action;
            bool ok = g.enabled[a];
            for (const auto& c : pre[a]) {
                bool any = false;
                for (const auto& t : c) any = any || possible(t, level);
                ok = ok && any;
            }
            for (model::literal l : eff.conditions) ok = ok && possible(vars.test(l), level);
            const auto t = vars.test(eff.target);
            if (ok && t.eq && earliest[vars.fact(t.var, t.value)] == model::unreachable)
                fresh.push_back(vars.fact(t.var, t.value));
        }
        if (fresh.empty()) return earliest;
        for (auto f : fresh) earliest[f] = level + 1;
    }
}

std::vector<std::filesystem::path> instances(const char* domain, const char* prefix) {
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(HYBRID_SOURCE_DIR) / "examples" /
                                                             domain / "instances"))
        if (e.path().extension() == ".json" && e.path().filename().string().starts_with(prefix))
            files.push_back(e.path());
    return files;
}

} // namespace

TEST_CASE("model/reachability: the forward levels are the relaxed planning graph's") {
    SECTION("legged") {
        const auto files = instances("legged", "ll-");
        REQUIRE(!files.empty());
        for (const auto& f : files) {
            CAPTURE(f);
            const auto g = model::lower<legged::domain>(legged::load_instance(f.string()));
            CHECK(model::analyse_reachability(g).earliest == plain_levels(g));
        }
    }
    SECTION("manipulation") {
        const auto files = instances("manipulation", "rm-");
        REQUIRE(!files.empty());
        for (const auto& f : files) {
            CAPTURE(f);
            const auto g = model::lower<manipulation::domain>(manipulation::load_instance(f.string()));
            CHECK(model::analyse_reachability(g).earliest == plain_levels(g));
        }
    }
    SECTION("random ground problems") {
        int deep = 0; // problems whose graph has more than two levels: not all reached at once
        for (std::uint32_t seed = 1; seed <= 1000; ++seed) {
            CAPTURE(seed);
            const auto g = model::lower<random_domain::domain>(random_domain::random_instance(seed));
            const auto levels = plain_levels(g);
            CHECK(model::analyse_reachability(g).earliest == levels);
            int top = 0;
            for (int l : levels)
                if (l != model::unreachable) top = std::max(top, l);
            deep += top > 2;
        }
        CHECK(deep >= 10);
    }
}

} // namespace reachability_test
