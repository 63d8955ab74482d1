// Explanations of check failures (the `explain` hook of model/check.hpp) off
// and on, side by side in one process: each legged instance file under INT,
// PRE+INT, INT-LA (ALL), REPL (FIRST and ALL), once per seed, the two settings one
// after the other (off first, then on). One line per instance, configuration and seed:
//   instance config mode seed plans off_s on_s off_conflicts on_conflicts
// and a last line per configuration and mode with the geometric means of
// off_s/on_s and of the conflict ratio over the runs that both finished in
// over 0.1 s. Plans must agree (an explanation only widens sound nogoods); a
// disagreement prints MISMATCH and makes the exit status 1.
//   explanations_bench SEEDS TIMEOUT FILE...
// EXPLANATIONS_BENCH_ONLY="all=repl first;all=int all" runs only those configurations and modes.
#include <cstdio>
#include <filesystem>
#include <string>

#include <hybrid/plan.hpp>

#include "common/off_on.hpp"
#include "legged/domain.hpp"
#include "legged/load.hpp"

namespace {

int status = 0;
bench::off_on_summary summary;

template <class P>
void compare(const typename P::instance_type& in, const std::string& name, const char* config, hybrid::mode mode,
             const bench::off_on_arguments& args) {
    const auto explanations = [](hybrid::solve_options& opt, bool on) { opt.check_explanations = on; };
    if (!bench::compare_off_on<P>(in, name, config, mode, args, summary, "EXPLANATIONS_BENCH_ONLY", explanations))
        status = 1;
}

} // namespace

int main(int argc, char** argv) {
    const auto args = bench::parse_off_on(argc, argv, "explanations_bench");
    using namespace hybrid;
    using legged::balance;
    using legged::leg_reach;
    bench::print_off_on_header();
    for (const std::filesystem::path file : args.files) {
        const std::string name = file.stem().string();
        const auto in = legged::load_instance(file.string());
        compare<planner<legged::domain, Interleaved<leg_reach>, Interleaved<balance>>>(in, name, "all=int", mode::all,
                                                                                       args);
        compare<planner<legged::domain, Pre<leg_reach>, Interleaved<balance>>>(in, name, "leg=pre,bal=int", mode::all,
                                                                               args);
        compare<planner<legged::domain, Interleaved<leg_reach, lookahead::on>, Interleaved<balance, lookahead::on>>>(
            in, name, "all=int-la", mode::all, args);
        compare<planner<legged::domain, Replan<leg_reach>, Replan<balance>>>(in, name, "all=repl", mode::first, args);
        compare<planner<legged::domain, Replan<leg_reach>, Replan<balance>>>(in, name, "all=repl", mode::all, args);
    }
    summary.print();
    return status;
}
