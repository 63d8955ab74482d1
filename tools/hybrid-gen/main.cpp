// hybrid-gen --domain legged|manipulation [options]
//
// Random instances of the two benchmark domains, deterministic for a seed, with the
// horizon set to the smallest makespan that has a feasible plan (plus --slack).
// Exit codes: 0 written, 1 bad usage, 2 refused (no feasible plan within
// --max-horizon in the draws, or a makespan search not finished within --timeout).
#include <charconv>
#include <cmath>
#include <optional>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <string>
#include <string_view>

#include <hybrid/version.hpp>

#include "hybrid-gen/generate.hpp"

namespace {

using namespace hybrid_gen;

constexpr const char* usage_text = R"(usage: hybrid-gen --domain legged|manipulation [options]

Writes random instances in the format of docs/domains/*.md. A seed always gives
the same instance. The horizon is the smallest makespan with a feasible plan
(found by the state-space search, L_leg=pre,L_bal=int or all=int), plus --slack; a draw with
no feasible plan within --max-horizon is drawn again, up to --attempts times.

  --domain D          legged or manipulation
  --seed S            the seed (default 1); with --count N, seeds S..S+N-1
  --count N           N instances (default 1); more than one needs --out
  --out DIR           write DIR/NAME.json for each (DIR is created); default: the
                      instance on stdout
  --prefix P          the names are P-SEED, SEED with two digits at least
                      (default gl for legged, gm for manipulation)
  --width W           grid width (default 10 legged, 11 manipulation)
  --height H          grid height (default 10 legged, 11 manipulation)
  --density P         probability that a cell is blocked, in [0, 0.9]
                      (default 0.2 legged, 0.03 manipulation)
  --distance D|LO-HI  legged: the CM's Chebyshev distance to the goal (default 2-4)
  --rods N            manipulation: rods to move (default 1)
  --obstacles N       manipulation: capsule obstacles, posts and bars (default 3)
  --carry D|LO-HI     manipulation: each rod's translation in 4-neighbour steps
                      (default 2-4)
  --slack K           horizon = smallest feasible makespan + K (default 0)
  --max-horizon M     the largest makespan searched (default 13 legged, 20 manipulation)
  --attempts N        draws per seed before refusing (default 20)
  --timeout S         wall seconds for each makespan search (default 60)
  --allow-infeasible  write the first valid draw even with no feasible plan
                      (its horizon is then M + K)
  --version           the version
  --help              this text

Exit code: 0 written, 1 bad usage, 2 refused (no feasible plan, or a search that
did not finish within --timeout). One line per instance on stderr says its seed,
horizon and draws.
)";

[[noreturn]] void fail(const std::string& what) {
    std::cerr << "hybrid-gen: " << what << "\n(hybrid-gen --help lists the options)\n";
    std::exit(1);
}

template <class T> T number(std::string_view flag, std::string_view text, T lo, T hi) {
    T x{};
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
    if (ec != std::errc{} || end != text.data() + text.size() || text.empty())
        fail(std::string(flag) + " expects a number, not '" + std::string(text) + "'");
    if (x < lo || x > hi)
        fail(std::string(flag) + " " + std::string(text) + " is not in [" + nlohmann::json(lo).dump() + ", " +
             nlohmann::json(hi).dump() + "]");
    return x;
}

range range_of(std::string_view flag, std::string_view text, int lo, int hi) {
    const auto r = parse_range(text);
    if (!r) fail(std::string(flag) + " expects N or LO-HI with LO <= HI, not '" + std::string(text) + "'");
    if (r->lo < lo || r->hi > hi)
        fail(std::string(flag) + " " + std::string(text) + " is not within [" + std::to_string(lo) + ", " +
             std::to_string(hi) + "]");
    return *r;
}

struct request {
    std::string domain, out, prefix;
    std::uint64_t seed = 1;
    int count = 1;
    options opt;
    legged_params legged;
    manipulation_params manipulation;
};

request parse_command_line(int argc, char** argv) {
    request r;
    std::set<std::string_view> seen;
    bool max_horizon_given = false;
    std::set<std::string_view> legged_only, manipulation_only;
    std::optional<int> width, height;
    std::optional<double> density;
    for (int i = 1; i < argc; ++i) {
        const std::string_view flag = argv[i];
        if (flag == "--help") {
            std::cout << usage_text;
            std::exit(0);
        }
        if (flag == "--version") {
            std::cout << "hybrid-gen " << hybrid::version << "\n";
            std::exit(0);
        }
        if (!seen.insert(flag).second) fail(std::string(flag) + " is given twice");
        if (flag == "--allow-infeasible") {
            r.opt.allow_infeasible = true;
            continue;
        }
        static const std::set<std::string_view> with_value{
            "--domain",   "--seed", "--count",     "--out",   "--prefix", "--width",       "--height",   "--density",
            "--distance", "--rods", "--obstacles", "--carry", "--slack",  "--max-horizon", "--attempts", "--timeout"};
        if (!with_value.contains(flag)) fail("unknown option '" + std::string(flag) + "'");
        if (i + 1 == argc) fail(std::string(flag) + " needs a value");
        const std::string_view v = argv[++i];
        if (flag == "--domain") {
            if (v != "legged" && v != "manipulation")
                fail("--domain expects legged or manipulation, not '" + std::string(v) + "'");
            r.domain = v;
        } else if (flag == "--seed")
            r.seed = number<std::uint64_t>(flag, v, 0, 1'000'000'000);
        else if (flag == "--count")
            r.count = number(flag, v, 1, 10'000);
        else if (flag == "--out")
            r.out = v;
        else if (flag == "--prefix") {
            if (v.empty() || v.find_first_of("/\\") != std::string_view::npos)
                fail("--prefix must be a non-empty name without '/'");
            r.prefix = v;
        } else if (flag == "--width")
            width = number(flag, v, 2, 100);
        else if (flag == "--height")
            height = number(flag, v, 2, 100);
        else if (flag == "--density")
            density = number(flag, v, 0.0, 0.9);
        else if (flag == "--distance")
            r.legged.distance = range_of(flag, v, 1, 100), legged_only.insert(flag);
        else if (flag == "--rods")
            r.manipulation.rods = number(flag, v, 1, 20), manipulation_only.insert(flag);
        else if (flag == "--obstacles")
            r.manipulation.obstacles = number(flag, v, 0, 50), manipulation_only.insert(flag);
        else if (flag == "--carry")
            r.manipulation.carry = range_of(flag, v, 1, 100), manipulation_only.insert(flag);
        else if (flag == "--slack")
            r.opt.slack = number(flag, v, 0, 100);
        else if (flag == "--max-horizon")
            r.opt.max_horizon = number(flag, v, 0, 200), max_horizon_given = true;
        else if (flag == "--attempts")
            r.opt.attempts = number(flag, v, 1, 10'000);
        else if (flag == "--timeout")
            r.opt.timeout = number(flag, v, 0.001, 1e6);
    }
    if (r.domain.empty()) fail("--domain is required (legged or manipulation)");
    const bool legged = r.domain == "legged";
    for (auto f : legged ? manipulation_only : legged_only)
        fail(std::string(f) + " is a " + (legged ? "manipulation" : "legged") + " option, not for --domain " +
             r.domain);
    if (r.count > 1 && r.out.empty()) fail("--count " + std::to_string(r.count) + " needs --out DIR");
    if (r.prefix.empty()) r.prefix = legged ? "gl" : "gm";
    if (!max_horizon_given) r.opt.max_horizon = legged ? 13 : 20;
    if (width) (legged ? r.legged.width : r.manipulation.width) = *width;
    if (height) (legged ? r.legged.height : r.manipulation.height) = *height;
    if (density) (legged ? r.legged.density : r.manipulation.density) = *density;
    return r;
}

std::string name_of(const std::string& prefix, std::uint64_t seed) {
    std::string s = std::to_string(seed);
    return prefix + "-" + (s.size() < 2 ? "0" + s : s);
}

/// Writes `text` to `path` through a temporary, so that no half file is left.
void write_file(const std::filesystem::path& path, const std::string& text) {
    const auto tmp = path.string() + ".tmp";
    {
        std::ofstream f(tmp);
        f << text << '\n';
        if (!f.flush()) throw std::runtime_error("cannot write " + tmp);
    }
    std::filesystem::rename(tmp, path);
}

} // namespace

int main(int argc, char** argv) {
    const request r = parse_command_line(argc, argv);
    try {
        if (!r.out.empty()) std::filesystem::create_directories(r.out);
        for (int k = 0; k < r.count; ++k) {
            options o = r.opt;
            o.seed = r.seed + std::uint64_t(k);
            o.name = name_of(r.prefix, o.seed);
            const generated g =
                r.domain == "legged" ? generate_legged(o, r.legged) : generate_manipulation(o, r.manipulation);
            std::cerr << o.name << ": seed " << o.seed << ", horizon " << g.horizon << ", smallest feasible makespan "
                      << (g.min_makespan >= 0 ? std::to_string(g.min_makespan)
                                              : "none within " + std::to_string(o.max_horizon))
                      << ", draw " << g.draws << ", " << nlohmann::json(std::round(g.seconds * 100) / 100).dump()
                      << " s\n";
            if (r.out.empty())
                std::cout << g.text << '\n';
            else
                write_file(std::filesystem::path(r.out) / (o.name + ".json"), g.text);
        }
    } catch (const refusal& e) {
        std::cerr << "hybrid-gen: refused: " << e.what() << '\n';
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "hybrid-gen: " << e.what() << '\n';
        return 1;
    }
    return 0;
}
