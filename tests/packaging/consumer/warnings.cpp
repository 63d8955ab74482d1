// A user's domain built with -Wall -Wextra -Werror: the library's headers must
// not stop it with warnings about their own code (GCC 12's false positives in
// libstdc++ code inlined from require_when and the string-building helpers).
#include <hybrid/model/explain.hpp>
#include <hybrid/plan.hpp>

#include <cstdio>
#include <sstream>

namespace shelf {
struct instance {
    int slots = 3;
};
struct slot {
    static int count(const instance& in) { return in.slots; }
};
struct box : hybrid::fixed_objects<2> {};
struct box_at : hybrid::functional_fluent<hybrid::args<box>, slot> {
    static constexpr std::string_view name = "box_at";
};
struct lifted : hybrid::boolean_fluent<hybrid::args<box>> {
    static constexpr std::string_view name = "lifted";
};

struct lift : hybrid::action<hybrid::args<box>> {
    static constexpr std::string_view name = "lift";
    static void define(auto& a, int b) {
        a.require(!a.template is<lifted>(1 - b)); // one box in the air at a time
        for (int s = 0; s < slot::count(a.instance()); ++s)
            a.require_when({a.template is<box_at>(1 - b, s)}, !a.template is<box_at>(b, s));
        a.set(a.template is<lifted>(b));
    }
};
struct put : hybrid::action<hybrid::args<box, slot>> {
    static constexpr std::string_view name = "put";
    static void define(auto& a, int b, int s) {
        a.require(a.template is<lifted>(b));
        a.require_when({a.template is<lifted>(b), a.template is<box_at>(1 - b, s)}, !a.template is<lifted>(b));
        a.set(!a.template is<lifted>(b));
        a.set(a.template is<box_at>(b, s));
    }
};
struct apart {
    static constexpr std::string_view name = "apart";
    static void reads(auto& r) {
        r.template read<box_at>(0);
        r.template read<box_at>(1);
    }
    static bool feasible(const instance&, int, std::span<const int> v) { return v[0] != v[1]; }
};
struct domain {
    using instance = shelf::instance;
    using fluents = hybrid::list<box_at, lifted>;
    using actions = hybrid::list<lift, put>;
    using checks = hybrid::list<apart>;
    static void initial(auto& s) {
        s.set(s.template is<box_at>(0, 0));
        s.set(s.template is<box_at>(1, 1));
    }
    static void goal(auto& g) { g.require(g.template is<box_at>(0, 2)); }
    static void step_rules(auto& s) { s.at_most_one(s.all_actions()); }
};
} // namespace shelf

int main() {
    const shelf::instance in;
    const auto g = hybrid::model::lower<shelf::domain>(in);
    const hybrid::plan p = hybrid::parse_plan(g, "lift(0);;put(0,2)");
    std::ostringstream history;
    const auto why = hybrid::model::explain_plan<shelf::domain>(history, in, g, p);
    std::printf("%s%s\n", history.str().c_str(), hybrid::canonical(g, p).c_str());
    return why ? 1 : 0;
}
