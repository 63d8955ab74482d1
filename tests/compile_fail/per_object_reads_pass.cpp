// A twin of per_object_reads_fail.cpp: the per-object check reads its object's fluent.
#include "mini_domain.hpp"
struct per_lamp {
    static constexpr std::string_view name = "per_lamp";
    using per = mini::lamp;
    static void reads(auto& r, int l) { r.template read<mini::on>(l); }
    static bool feasible(const mini::instance&, int, std::span<const int>) { return true; }
};
struct per_lamp_domain : mini::domain {
    using checks = hybrid::list<per_lamp>;
};
int main() { return hybrid::planner<per_lamp_domain>(mini::instance{}).problem().num_atoms; }
