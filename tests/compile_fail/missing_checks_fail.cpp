// expect: a domain must list its checks: using checks = hybrid::list<...>; (empty if none)
#include "mini_domain.hpp"
struct no_checks {
    using instance = mini::instance;
    using fluents = hybrid::list<mini::on>;
    using actions = hybrid::list<mini::switch_on>;
    static void initial(auto&) {}
    static void goal(auto& g) { g.require(g.template is<mini::on>(0)); }
};
int main() { return hybrid::planner<no_checks>(mini::instance{}).problem().num_atoms; }
