// expect: hybrid: each term of a goal bound hybrid::sum_of<...> needs static int steps(const instance&, int object
#include "mini_domain.hpp"
struct lamp_left {
    static void reads(auto& r) { r.template read<mini::on>(0); }
    static int steps(const mini::instance&, std::span<const int> v) { return v[0] ? 0 : 1; }
};
struct bounded_domain : mini::domain {
    using goal_bound = hybrid::sum_of<lamp_left>;
};
int main() { return hybrid::planner<bounded_domain>(mini::instance{}).problem().num_atoms; }
