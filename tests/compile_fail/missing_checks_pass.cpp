// A twin of missing_checks_fail.cpp: the domain lists its (no) checks.
#include "mini_domain.hpp"
struct no_checks {
    using instance = mini::instance;
    using fluents = hybrid::list<mini::on>;
    using actions = hybrid::list<mini::switch_on>;
    using checks = hybrid::list<>;
    static void initial(auto&) {}
    static void goal(auto& g) { g.require(g.template is<mini::on>(0)); }
};
int main() { return hybrid::planner<no_checks>(mini::instance{}).problem().num_atoms; }
