// hybrid-plan --dump-check: the check tables equal the reference tables of
// tests/data/reference/tables, line for line.
#include <catch2/catch.hpp>

#include <sstream>

#include "run_tool.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace hybrid_plan_dump_check_test {
using namespace tool_test;

namespace {
/// The first line where the two texts differ ("" when they are equal), so that
/// a failure shows one line, not two tables of 10^4 lines.
std::string first_difference(const std::string& got, const std::string& expected) {
    std::istringstream a(got), b(expected);
    std::string la, lb;
    for (int line = 1;; ++line) {
        const bool more_a = static_cast<bool>(std::getline(a, la)), more_b = static_cast<bool>(std::getline(b, lb));
        if (!more_a && !more_b) return "";
        if (more_a != more_b || la != lb)
            return "line " + std::to_string(line) + ": got '" + (more_a ? la : "<end>") + "', expected '" +
                   (more_b ? lb : "<end>") + "'";
    }
}
} // namespace

TEST_CASE("hybrid-plan --dump-check prints the reference tables", "[tools][hybrid-plan]") {
    struct table {
        const char *instance, *check, *reference;
    };
    for (auto [instance, check, reference] :
         {table{"legged/ll-01.json", "leg", "leg_10x10.txt"}, table{"manipulation/rm-01.json", "rob", "rob_rm-01.txt"},
          table{"manipulation/rm-01.json", "pay", "pay_rm-01.txt"}}) {
        INFO(instance << " --dump-check " << check);
        const run_result r = run("--instance " + instance_file(instance) + " --dump-check " + check);
        CHECK(r.exit_code == 0);
        CHECK(r.err.empty());
        const std::string expected = slurp(reference_file(std::string("tables/") + reference));
        REQUIRE(!expected.empty());
        CHECK(first_difference(r.out, expected) == "");
        CHECK(r.out.size() == expected.size());
    }
}

} // namespace hybrid_plan_dump_check_test
