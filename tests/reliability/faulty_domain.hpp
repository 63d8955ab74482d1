#pragma once
// The toy domain (tests/support/toy_domain.hpp) with one check, "probe", whose user code
// misbehaves as the instance says: it throws, answers differently for one input, or is
// slow. The faults a planner must survive without a crash or a wrong answer.
#include <chrono>
#include <map>
#include <stdexcept>
#include <thread>
#include <vector>

#include "support/toy_domain.hpp"

namespace faulty {

enum class fault { none, throws, flips, sleeps };

struct instance : toy::instance {
    fault behaviour = fault::none;
    double sleep_seconds = 0;                      ///< fault::sleeps: per call
    mutable std::map<std::vector<int>, int> calls; ///< fault::flips: per input, the answer alternates
};

/// Reads every lamp, like toy's power check; passes unless its fault says otherwise.
struct probe {
    static constexpr std::string_view name = "probe";
    static void reads(auto& r) {
        for (int c = 0; c < r.template count<toy::cell>(); ++c) r.template read<toy::on>(c);
    }
    static bool feasible(const instance& in, int, std::span<const int> v) {
        switch (in.behaviour) {
        case fault::throws:
            if (v[0] == 1) throw std::runtime_error("probe sensor offline");
            return true;
        case fault::flips:
            return in.calls[std::vector<int>(v.begin(), v.end())]++ % 2 == 0;
        case fault::sleeps:
            std::this_thread::sleep_for(std::chrono::duration<double>(in.sleep_seconds));
            return true;
        case fault::none:
            return true;
        }
        return true;
    }
};

struct domain : toy::domain {
    using instance = faulty::instance;
    using checks = hybrid::list<probe>;
};

} // namespace faulty
