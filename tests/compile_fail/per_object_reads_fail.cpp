// expect: hybrid: a per-object check (using per = ...) reads its object's fluents: static void reads(auto& r, int
// object)
#include "mini_domain.hpp"
struct per_lamp {
    static constexpr std::string_view name = "per_lamp";
    using per = mini::lamp;
    static void reads(auto& r) { r.template read<mini::on>(0); }
    static bool feasible(const mini::instance&, int, std::span<const int>) { return true; }
};
struct per_lamp_domain : mini::domain {
    using checks = hybrid::list<per_lamp>;
};
int main() { return hybrid::planner<per_lamp_domain>(mini::instance{}).problem().num_atoms; }
