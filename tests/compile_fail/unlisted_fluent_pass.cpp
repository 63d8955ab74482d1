// A twin of unlisted_fluent_fail.cpp: the goal names a listed fluent.
#include "mini_domain.hpp"
struct stray : hybrid::boolean_fluent<hybrid::args<mini::lamp>> {};
struct stray_domain : mini::domain {
    static void goal(auto& g) { g.require(g.template is<mini::unlisted>(0)); }
};
int main() { return hybrid::model::lower<stray_domain>(mini::instance{}).num_atoms; }
