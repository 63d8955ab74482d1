// hybrid-gen: a seed gives the same instance; what it writes loads with the
// domain's loader; the horizon is the smallest makespan with a feasible plan,
// checked by breadth-first search (model/explore.hpp) on small grids; it refuses
// an instance without a feasible plan unless asked; its command line.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include <hybrid/model/explore.hpp>
#include <hybrid/version.hpp>

#include "hybrid-gen/generate.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace hybrid_gen_test {
using namespace hybrid_gen;

namespace {

/// Feasible plans of makespan n by breadth-first search: every state passes every check.
template <class D> std::uint64_t bfs_feasible(const typename D::instance& in, int n) {
    const auto g = hybrid::model::lower<D>(in);
    std::vector<int> values;
    return hybrid::model::count_plans(g, n, [&](const hybrid::model::state& s) {
        for (const auto& c : g.checks) {
            if (!hybrid::model::applies(c, s)) continue;
            hybrid::model::read_inputs(c, s, values);
            if (!hybrid::model::evaluate_check<D>(in, c.kind, c.object, values)) return false;
        }
        return true;
    });
}

/// No feasible plan below the horizon, and one at least at it.
template <class D> void check_smallest_by_bfs(const typename D::instance& in, int slack) {
    CAPTURE(in.name, in.horizon);
    for (int n = 0; n < in.horizon - slack; ++n) CHECK(bfs_feasible<D>(in, n) == 0);
    CHECK(bfs_feasible<D>(in, in.horizon - slack) > 0);
    CHECK(bfs_feasible<D>(in, in.horizon) > 0);
}

options named(std::uint64_t seed, int slack = 0) {
    options o;
    o.seed = seed;
    o.name = "t-" + std::to_string(seed);
    o.slack = slack;
    o.max_horizon = 8;
    return o;
}

// Grids small enough for breadth-first search at the makespans they need.
legged_params small_legged() { return {.width = 4, .height = 4, .density = 0.1, .distance = {1, 1}}; }
manipulation_params small_manipulation() {
    return {.width = 5, .height = 4, .density = 0.05, .rods = 1, .obstacles = 1, .carry = {1, 2}};
}

struct run_result {
    int exit_code;
    std::string out, err;
};

std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::filesystem::path temp_path(const std::string& name) {
    return std::filesystem::temp_directory_path() / ("hybrid-gen-test-" + std::to_string(::getpid()) + "-" + name);
}

run_result run(const std::string& arguments) {
    const auto out = temp_path("stdout"), err = temp_path("stderr");
    const std::string command =
        std::string(HYBRID_GEN_TOOL) + " " + arguments + " >" + out.string() + " 2>" + err.string();
    const int status = std::system(command.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

void check_usage_error(const std::string& arguments, const std::string& what) {
    INFO("hybrid-gen " << arguments);
    const auto r = run(arguments);
    CHECK(r.exit_code == 1);
    CHECK(r.out.empty());
    INFO("stderr: " << r.err);
    CHECK(r.err.starts_with("hybrid-gen: "));
    CHECK(r.err.find(what) != std::string::npos);
}

} // namespace

TEST_CASE("hybrid-gen: a seed gives the same instance, other seeds other ones", "[tools][hybrid-gen]") {
    std::set<std::string> legged_texts, manipulation_texts;
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
        const auto a = generate_legged(named(seed), small_legged()), b = generate_legged(named(seed), small_legged());
        CHECK(a.text == b.text);
        legged_texts.insert(a.text.substr(a.text.find("\"width\""))); // without the name
        const auto c = generate_manipulation(named(seed), small_manipulation());
        CHECK(c.text == generate_manipulation(named(seed), small_manipulation()).text);
        manipulation_texts.insert(c.text.substr(c.text.find("\"width\"")));
    }
    CHECK(legged_texts.size() >= 3);
    CHECK(manipulation_texts.size() >= 3);
}

TEST_CASE("hybrid-gen: what it writes loads, in the shipped instances' style", "[tools][hybrid-gen]") {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        const auto l = generate_legged(named(seed), {.distance = {2, 2}}); // the benchmark's size, 10x10
        const auto in = legged::parse_instance(nlohmann::json::parse(l.text), "generated");
        CHECK(in.width == 10);
        CHECK(in.horizon == l.horizon);
        CHECK(l.horizon == l.min_makespan);
        CHECK(l.text.starts_with("{\"domain\": \"legged\", \"name\": \"t-" + std::to_string(seed) +
                                 "\", \"width\": 10, "));
        options wide = named(seed);
        wide.max_horizon = 20;
        const auto m = generate_manipulation(wide, {}); // 11x11
        const auto mi = manipulation::parse_instance(nlohmann::json::parse(m.text), "generated");
        CHECK(mi.width == 11);
        CHECK(mi.rods.size() == 1);
        CHECK(mi.obstacles.size() == 3);
        CHECK(mi.horizon == m.min_makespan);
        // The benchmark's shoulders, as in every reference instance.
        CHECK(m.text.find("\"robots\": [{\"shoulder\": [-0.3, 0.5, 0.35], \"ee\": [") != std::string::npos);
        CHECK(m.text.find("{\"shoulder\": [1.3, 0.5, 0.35], \"ee\": [") != std::string::npos);
    }
}

TEST_CASE("hybrid-gen: the horizon is the smallest feasible makespan, by breadth-first search", "[tools][hybrid-gen]") {
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
        const auto l = generate_legged(named(seed), small_legged());
        check_smallest_by_bfs<legged::domain>(legged::parse_instance(nlohmann::json::parse(l.text), "l"), 0);
        const auto m = generate_manipulation(named(seed), small_manipulation());
        check_smallest_by_bfs<manipulation::domain>(manipulation::parse_instance(nlohmann::json::parse(m.text), "m"),
                                                    0);
    }
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
        const auto l = generate_legged(named(seed, 1), small_legged());
        CHECK(l.horizon == l.min_makespan + 1);
        check_smallest_by_bfs<legged::domain>(legged::parse_instance(nlohmann::json::parse(l.text), "l"), 1);
        const auto m = generate_manipulation(named(seed, 1), small_manipulation());
        CHECK(m.horizon == m.min_makespan + 1);
        check_smallest_by_bfs<manipulation::domain>(manipulation::parse_instance(nlohmann::json::parse(m.text), "m"),
                                                    1);
    }
}

TEST_CASE("hybrid-gen: no feasible plan within the bound is refused unless asked", "[tools][hybrid-gen]") {
    // The CM two cells from the goal needs more than two steps.
    options o = named(1);
    o.max_horizon = 2;
    o.attempts = 10;
    const legged_params far{.width = 5, .height = 5, .density = 0, .distance = {2, 2}};
    CHECK_THROWS_AS(generate_legged(o, far), refusal);
    CHECK_THROWS_WITH(generate_legged(o, far),
                      Catch::Contains("no draw of seed 1 has a feasible plan within makespan 2"));
    o.allow_infeasible = true;
    const auto g = generate_legged(o, far);
    CHECK(g.min_makespan == -1);
    CHECK(g.horizon == 2);
    const auto in = legged::parse_instance(nlohmann::json::parse(g.text), "g");
    for (int n = 0; n <= 2; ++n) CHECK(bfs_feasible<legged::domain>(in, n) == 0);
}

TEST_CASE("hybrid-gen: the command line", "[tools][hybrid-gen]") {
    const auto v = run("--version");
    CHECK(v.exit_code == 0);
    CHECK(v.out == std::string("hybrid-gen ") + HYBRID_VERSION_STRING + "\n");

    // stdout is the instance the library gives for the seed.
    const auto one = run("--domain legged --seed 3 --width 4 --height 4 --density 0.1 --distance 1 --max-horizon 8");
    REQUIRE(one.exit_code == 0);
    options o = named(3);
    o.name = "gl-03";
    CHECK(one.out == generate_legged(o, small_legged()).text + "\n");
    CHECK(one.err.starts_with("gl-03: seed 3, horizon "));

    // --count writes one file per seed, each as the single run of its seed writes it.
    const auto dir = temp_path("out");
    std::filesystem::remove_all(dir);
    const auto many = run("--domain legged --seed 2 --count 2 --width 4 --height 4 --density 0.1 --distance 1 "
                          "--max-horizon 8 --out " +
                          dir.string());
    REQUIRE(many.exit_code == 0);
    CHECK(many.out.empty());
    CHECK(slurp(dir / "gl-03.json") == one.out);
    CHECK(std::filesystem::exists(dir / "gl-02.json"));
    CHECK(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()) == 2);
    std::filesystem::remove_all(dir);

    const auto refused =
        run("--domain legged --width 5 --height 5 --density 0 --distance 2 --max-horizon 2 --attempts 10");
    CHECK(refused.exit_code == 2);
    CHECK(refused.out.empty());
    CHECK(refused.err.find("hybrid-gen: refused: gl-01: no draw of seed 1 has a feasible plan within makespan 2") !=
          std::string::npos);

    check_usage_error("", "--domain is required");
    check_usage_error("--domain walking", "--domain expects legged or manipulation, not 'walking'");
    check_usage_error("--domain legged --rods 2", "--rods is a manipulation option, not for --domain legged");
    check_usage_error("--domain manipulation --distance 3", "--distance is a legged option");
    check_usage_error("--domain legged --count 2", "--count 2 needs --out DIR");
    check_usage_error("--domain legged --density 2", "--density 2 is not in [0.0, 0.9]");
    check_usage_error("--domain legged --distance 4-2", "--distance expects N or LO-HI with LO <= HI, not '4-2'");
    check_usage_error("--domain legged --seed x", "--seed expects a number, not 'x'");
    check_usage_error("--domain legged --seed 1 --seed 2", "--seed is given twice");
    check_usage_error("--domain legged --size 3", "unknown option '--size'");
    check_usage_error("--domain legged --width", "--width needs a value");
}

} // namespace hybrid_gen_test
