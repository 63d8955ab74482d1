#pragma once
// The plan viewer's drawing model: a background and one frame per state of a
// plan, each a list of flat shapes in world coordinates. The domain drawers
// (legged.hpp, manipulation.hpp) build it; the writers (svg.hpp, html.hpp) turn
// it into text, so both outputs draw exactly the same picture.
#include <string>
#include <vector>

namespace hybrid::render {

struct point {
    double x = 0, y = 0;
};

enum class shape_kind { polygon, polyline, circle, text };

/// One drawing element. `style` names CSS classes of svg.hpp's stylesheet.
struct shape {
    shape_kind kind = shape_kind::polygon;
    std::vector<point> points; ///< the vertices; a circle's or a text's anchor is points[0]
    double radius = 0;         ///< circle radius, world units
    double width = 0;          ///< stroke width of a polyline in world units (0: the style's own)
    std::string style;
    std::string text; ///< text shapes only
};

inline shape polygon(std::vector<point> pts, std::string style) {
    return {shape_kind::polygon, std::move(pts), 0, 0, std::move(style), {}};
}
inline shape polyline(std::vector<point> pts, std::string style, double width = 0) {
    return {shape_kind::polyline, std::move(pts), 0, width, std::move(style), {}};
}
inline shape circle(point c, double r, std::string style) {
    return {shape_kind::circle, {c}, r, 0, std::move(style), {}};
}
inline shape text(point at, std::string s, std::string style) {
    return {shape_kind::text, {at}, 0, 0, std::move(style), std::move(s)};
}
/// The axis-aligned square of side `side` centred on c.
inline shape square(point c, double side, std::string style) {
    const double h = side / 2;
    return polygon({{c.x - h, c.y - h}, {c.x + h, c.y - h}, {c.x + h, c.y + h}, {c.x - h, c.y + h}}, std::move(style));
}

/// The world rectangle shown, and how many pixels one world unit spans.
struct view {
    double min_x = 0, min_y = 0, max_x = 1, max_y = 1;
    double scale = 1;
    double pixel_width() const { return (max_x - min_x) * scale; }
    double pixel_height() const { return (max_y - min_y) * scale; }
    /// World to pixels, y pointing up in the world and down on screen.
    point to_pixels(point p) const { return {(p.x - min_x) * scale, (max_y - p.y) * scale}; }
};

/// One state of the plan's history.
struct frame {
    std::string caption; ///< which step led here and its actions
    std::vector<shape> shapes;
};

struct scene {
    std::string title;
    view area;
    std::vector<shape> background;   ///< drawn under every frame
    std::vector<frame> frames;       ///< S_0 .. S_n
    std::vector<std::string> legend; ///< one line per drawn element kind
};

} // namespace hybrid::render
