// The plan viewer (tools/render/): what it draws for each state of a plan, and
// the files it writes. The browser test (browser.sh) checks the page's script.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "legged/load.hpp"
#include "legged/planners.hpp"
#include "manipulation/load.hpp"
#include "manipulation/planners.hpp"
#include "render/render.hpp"
#include "support/data.hpp"

namespace fs = std::filesystem;
using namespace hybrid::render;

namespace {
using test_support::instance_file;
using test_support::reference_file;

std::size_t count_of(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (auto pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1)) ++n;
    return n;
}

std::vector<const shape*> with_style(const frame& f, const std::string& style) {
    std::vector<const shape*> out;
    for (const auto& s : f.shapes)
        if (s.style == style) out.push_back(&s);
    return out;
}

bool shows_a_failure(const scene& sc) {
    for (const auto& f : sc.frames)
        for (const auto& s : f.shapes)
            if (s.style.find("fail") != std::string::npos) return true;
    return false;
}

bool same_point(point a, point b) { return std::abs(a.x - b.x) < 1e-9 && std::abs(a.y - b.y) < 1e-9; }

std::string read_text(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}
} // namespace

TEST_CASE("legged: one frame per state, legs and CM where the history puts them") {
    const auto in = legged::load_instance(instance_file("legged/ll-01.json"));
    hybrid::planner<legged::domain, hybrid::Interleaved<legged::leg_reach>, hybrid::Interleaved<legged::balance>>
        planner(in);
    const auto result = planner.solve({.mode = hybrid::mode::first});
    REQUIRE(result.plans.size() == 1);
    const auto& p = result.plans.front();
    const scene sc = legged_scene(in, planner.problem(), p);

    REQUIRE(sc.frames.size() == p.steps.size() + 1);
    CHECK(sc.frames[0].caption == "state 0 of " + std::to_string(p.steps.size()) + " \u2014 initial state");
    CHECK(sc.frames[1].caption.find(hybrid::canonical(planner.problem(), hybrid::plan{{p.steps[0]}})) !=
          std::string::npos);

    // S0: the four legs grounded at their initial cells, the CM on its cell.
    const auto legs = with_style(sc.frames[0], "leg grounded");
    REQUIRE(legs.size() == 4);
    for (int l = 0; l < 4; ++l) CHECK(same_point(legs[l]->points[0], {double(in.legs[l].x), double(in.legs[l].y)}));
    const auto cm = with_style(sc.frames[0], "cm");
    REQUIRE(cm.size() == 1);
    CHECK(same_point(cm[0]->points[0], {double(in.cm.x), double(in.cm.y)}));
    // S_n: the CM on the goal.
    CHECK(same_point(with_style(sc.frames.back(), "cm")[0]->points[0], {double(in.goal.x), double(in.goal.y)}));
    // A lifted leg is drawn as such: the plan lifts a leg somewhere.
    CHECK(std::any_of(sc.frames.begin(), sc.frames.end(),
                      [](const frame& f) { return !with_style(f, "leg lifted").empty(); }));
    // A feasible plan is balanced in every state: a green support polygon each time.
    CHECK_FALSE(shows_a_failure(sc));
    for (const auto& f : sc.frames) CHECK(with_style(f, "support").size() == 1);
    // Blocked cells are in the background.
    CHECK(std::count_if(sc.background.begin(), sc.background.end(),
                        [](const shape& s) { return s.style == "blocked"; }) == static_cast<long>(in.blocked.size()));
}

TEST_CASE("legged: the candidates that fail a check show the failure, the feasible ones never do") {
    const auto in = legged::load_instance(reference_file("tiny/tl-02.json"));
    hybrid::planner<legged::domain> unchecked(in);
    const auto candidates = unchecked.solve({.mode = hybrid::mode::all});
    REQUIRE(candidates.plans.size() > 2);
    int failing = 0;
    for (const auto& p : candidates.plans) {
        const scene sc = legged_scene(in, unchecked.problem(), p);
        if (!unchecked.validate(p)) CHECK_FALSE(shows_a_failure(sc));
        failing += shows_a_failure(sc);
    }
    CHECK(failing > 0);
}

TEST_CASE("manipulation: arms from shoulder through the elbow-up elbow to the end effector") {
    const auto in = manipulation::load_instance(reference_file("tiny/tm-01.json"));
    hybrid::planner<manipulation::domain> unchecked(in);
    const auto candidates = unchecked.solve({.mode = hybrid::mode::all});
    REQUIRE(!candidates.plans.empty());
    int failing = 0;
    for (const auto& p : candidates.plans) {
        const scene sc = manipulation_scene(in, unchecked.problem(), p);
        REQUIRE(sc.frames.size() == p.steps.size() + 1);
        const bool feasible = !unchecked.validate(p);
        if (feasible) CHECK_FALSE(shows_a_failure(sc));
        failing += shows_a_failure(sc);
        if (!feasible) continue;
        for (const auto& f : sc.frames)
            for (int r = 0; r < 2; ++r) {
                const auto arm = with_style(f, "arm r" + std::to_string(r));
                REQUIRE(arm.size() == 1);
                REQUIRE(arm[0]->points.size() == 3);
                const auto& shoulder = in.robots[r].shoulder;
                CHECK(same_point(arm[0]->points[0], {shoulder.x(), shoulder.y()}));
                // The elbow lies in the vertical plane through shoulder and hand: on their line, seen from above.
                const point s = arm[0]->points[0], e = arm[0]->points[1], h = arm[0]->points[2];
                CHECK(std::abs((e.x - s.x) * (h.y - s.y) - (e.y - s.y) * (h.x - s.x)) < 1e-9);
            }
    }
    CHECK(failing == static_cast<int>(candidates.plans.size()) - 94); // tiny/expected.json: 94 of them are feasible
}

TEST_CASE("the page is self-contained, with one frame per state") {
    const auto in = manipulation::load_instance(reference_file("tiny/tm-02.json"));
    hybrid::planner<manipulation::domain, hybrid::Pre<manipulation::robots_check>,
                    hybrid::Pre<manipulation::payload_check>>
        planner(in);
    const auto p = planner.solve({.mode = hybrid::mode::first}).plans.at(0);
    const std::string page = render_html(in, planner.problem(), p);
    CHECK(count_of(page, "<g class=\"frame\"") == p.steps.size() + 1);
    CHECK(count_of(page, "visibility=\"visible\"") == 1);
    CHECK(count_of(page, "http") == count_of(page, "http://www.w3.org/2000/svg")); // no link but the SVG namespace
    CHECK(count_of(page, " src=") == 0);
    CHECK(count_of(page, "<script>") == 1);
    const auto frames = render_svg_frames(in, planner.problem(), p);
    REQUIRE(frames.size() == p.steps.size() + 1);
    for (const auto& f : frames) {
        CHECK(f.rfind("<?xml", 0) == 0);
        CHECK(count_of(f, "<svg ") == 1);
        CHECK(count_of(f, "</svg>") == 1);
    }
}

TEST_CASE("write_rendering: the page, or one SVG file per state, written whole") {
    const auto in = legged::load_instance(reference_file("tiny/tl-01.json"));
    hybrid::planner<legged::domain, hybrid::Pre<legged::leg_reach>, hybrid::Interleaved<legged::balance>> planner(in);
    const auto p = planner.solve({.mode = hybrid::mode::first}).plans.at(0);
    const fs::path dir = fs::path(HYBRID_BINARY_DIR) / "tests" / "render" / "write_rendering";
    fs::remove_all(dir);
    fs::create_directories(dir);

    CHECK(svg_frame_path("out/plan.svg", 7) == fs::path("out/plan-007.svg"));
    const auto svgs = write_rendering(dir / "plan.svg", in, planner.problem(), p);
    REQUIRE(svgs.size() == p.steps.size() + 1);
    for (std::size_t k = 0; k < svgs.size(); ++k) {
        CHECK(svgs[k] == svg_frame_path(dir / "plan.svg", k));
        CHECK(read_text(svgs[k]) == render_svg_frames(in, planner.problem(), p)[k]);
    }
    const auto html = write_rendering(dir / "plan.html", in, planner.problem(), p);
    REQUIRE(html.size() == 1);
    CHECK(read_text(html[0]) == render_html(in, planner.problem(), p));
    for (const auto& e : fs::directory_iterator(dir)) CHECK(e.path().extension() != ".tmp");

    CHECK_THROWS_WITH(write_rendering(dir / "plan.png", in, planner.problem(), p),
                      Catch::Contains("must end in .html or .svg"));
    CHECK_THROWS_AS(write_rendering(dir / "no-such-dir" / "plan.html", in, planner.problem(), p), hybrid::input_error);
}

TEST_CASE("a plan the simulator refuses is an error naming why") {
    const auto in = legged::load_instance(reference_file("tiny/tl-01.json"));
    hybrid::planner<legged::domain> planner(in);
    hybrid::plan empty_step{{{}, {}}};
    CHECK_THROWS_WITH(render_html(in, planner.problem(), empty_step),
                      Catch::Contains("step 0: the step has no action"));
}
