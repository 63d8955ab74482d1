// Timing of the domains' low-level checks: ns per L_bal call (and the heap allocations
// it makes), and the time of the batch precomputation of L_rob and L_pay for Pre.
// Built and run by run.sh; prints one line per measure.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <random>
#include <string>
#include <vector>

#include "legged/checks.hpp"
#include "manipulation/checks.hpp"
#include "manipulation/load.hpp"

namespace {
std::size_t allocations = 0;
}
void* operator new(std::size_t n) {
    ++allocations;
    if (void* p = std::malloc(n ? n : 1)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {
using clock_type = std::chrono::steady_clock;

double seconds_since(clock_type::time_point start) {
    return std::chrono::duration<double>(clock_type::now() - start).count();
}

void bench_balance() {
    // Random states of a 10x10 grid: four (or three) distinct leg cells and a CM cell.
    std::mt19937 rng(12345);
    std::uniform_int_distribution<int> coord(0, 9);
    struct state {
        std::array<legged::cell, 4> legs;
        legged::cell cm;
    };
    std::vector<state> states(4096);
    for (auto& s : states) {
        for (auto& l : s.legs) l = {coord(rng), coord(rng)};
        s.cm = {coord(rng), coord(rng)};
    }
    for (std::size_t grounded : {std::size_t(4), std::size_t(3)}) {
        const int rounds = 200;
        std::size_t passed = 0;
        const std::size_t before = allocations;
        const auto start = clock_type::now();
        for (int r = 0; r < rounds; ++r)
            for (const auto& s : states) passed += legged::balanced(std::span(s.legs.data(), grounded), s.cm);
        const double t = seconds_since(start);
        const double calls = double(rounds) * states.size();
        std::printf("L_bal, %zu grounded legs: %.1f ns per call, %.2f heap allocations per call (%zu of %.0f pass)\n",
                    grounded, t / calls * 1e9, double(allocations - before) / calls, passed, calls);
    }
}

void bench_tables(const std::string& path) {
    const auto in = manipulation::load_instance(path);
    const std::size_t inputs = 2 * std::size_t(in.cells()) * in.cells();
    double best = 1e9;
    std::size_t pass_rob = 0, pass_pay = 0;
    for (int r = 0; r < 20; ++r) {
        const auto start = clock_type::now();
        const auto tables = manipulation::precompute_tables(in);
        best = std::min(best, seconds_since(start));
        pass_rob = pass_pay = 0;
        for (auto v : tables.rob) pass_rob += v;
        for (auto v : tables.pay) pass_pay += v;
    }
    std::printf("precompute_tables(%s): %zu inputs in %.2f ms (best of 20; L_rob passes %zu, L_pay %zu)\n",
                in.name.c_str(), inputs, best * 1e3, pass_rob, pass_pay);

    // The same inputs one call at a time, for comparison.
    const auto start = clock_type::now();
    std::size_t passed = 0;
    for (int i = 0; i < in.cells(); ++i)
        for (int k = 0; k < in.cells(); ++k) {
            passed += manipulation::robots_clear(in, in.cell_at(i), in.cell_at(k));
            passed += manipulation::payload_clear(in, in.cell_at(i), in.cell_at(k));
        }
    std::printf("per-input robots_clear + payload_clear over the same inputs: %.2f ms (%zu pass)\n",
                seconds_since(start) * 1e3, passed);
}
} // namespace

int main(int argc, char** argv) {
    const std::string examples = argc > 1 ? argv[1] : "examples";
    bench_balance();
    bench_tables(examples + "/manipulation/instances/rm-01.json");
}
