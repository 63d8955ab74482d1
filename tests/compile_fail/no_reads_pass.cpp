// A twin of no_reads_fail.cpp: the check says what it reads.
#include "mini_domain.hpp"
struct silent_check {
    static constexpr std::string_view name = "silent";
    static void reads(auto& r) { r.template read<mini::on>(1); }
    static bool feasible(const mini::instance&, int, std::span<const int>) { return true; }
};
struct silent_domain : mini::domain {
    using checks = hybrid::list<mini::first_check, silent_check>;
};
int main() { return hybrid::planner<silent_domain>(mini::instance{}).problem().num_atoms; }
