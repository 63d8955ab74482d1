#pragma once
// The distinct steps (action sets) a search has used, each stored once, so an
// edge of the layered graph is two integers: its successor and its step.
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace hybrid::search::states {

class step_table {
public:
    std::uint32_t intern(const std::vector<std::int32_t>& step) {
        auto [it, fresh] = ids_.try_emplace(step, static_cast<std::uint32_t>(steps_.size()));
        if (fresh) steps_.push_back(step);
        return it->second;
    }
    const std::vector<std::int32_t>& at(std::uint32_t id) const { return steps_[id]; }

private:
    struct hasher {
        std::size_t operator()(const std::vector<std::int32_t>& s) const {
            std::size_t h = s.size();
            for (auto a : s) h = (h ^ static_cast<std::size_t>(a)) * 0x100000001b3ull;
            return h;
        }
    };
    std::unordered_map<std::vector<std::int32_t>, std::uint32_t, hasher> ids_;
    std::vector<std::vector<std::int32_t>> steps_;
};

} // namespace hybrid::search::states
