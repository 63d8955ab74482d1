// A twin of no_initial_fail.cpp: the domain states its (empty) initial state.
#include "mini_domain.hpp"
struct no_initial {
    using instance = mini::instance;
    using fluents = hybrid::list<mini::on>;
    using actions = hybrid::list<mini::switch_on>;
    using checks = hybrid::list<>;
    static void initial(auto&) {}
    static void goal(auto& g) { g.require(g.template is<mini::on>(0)); }
};
int main() { return hybrid::planner<no_initial>(mini::instance{}).problem().num_atoms; }
