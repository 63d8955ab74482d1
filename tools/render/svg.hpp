#pragma once
// SVG text for a scene: the shared stylesheet, one element per shape, and a
// standalone SVG document per frame (render_svg_frames).
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "scene.hpp"

namespace hybrid::render {

/// The classes shapes use; one table for the HTML page and the SVG files.
inline constexpr std::string_view stylesheet = R"css(
.cell { fill: #fbfaf7; stroke: #d5d2ca; stroke-width: 1; }
.blocked { fill: #8d8a84; stroke: #6b6863; stroke-width: 1; }
.goal { fill: none; stroke: #2e8b57; stroke-width: 3; stroke-dasharray: 6 3; }
.axis { font: 11px sans-serif; fill: #77736b; text-anchor: middle; dominant-baseline: middle; }
.label { font: bold 12px sans-serif; fill: #fff; text-anchor: middle; dominant-baseline: central; pointer-events: none; }
.caption { font: 14px sans-serif; fill: #222; }
.reach { fill: none; stroke: #4a78c2; stroke-width: 1.5; stroke-dasharray: 4 4; }
.support { fill: rgba(46, 139, 87, 0.25); stroke: #2e8b57; stroke-width: 2; }
.support.fail { fill: rgba(200, 40, 40, 0.2); stroke: #c82828; }
.body { stroke: #555; stroke-width: 2.5; fill: none; }
.leg { stroke: #1f3d7a; stroke-width: 2; }
.leg.grounded { fill: #2f5fb3; }
.leg.lifted { fill: #fff; stroke-dasharray: 3 2; }
.leg.lifted + .label { fill: #1f3d7a; }
.cm { fill: #e0a100; stroke: #7a5600; stroke-width: 2; }
.obstacle { stroke: rgba(120, 40, 140, 0.55); fill: rgba(120, 40, 140, 0.55); stroke-linecap: round; }
.rod { stroke: #b5651d; stroke-linecap: round; fill: none; }
.rod.fail { stroke: #c82828; }
.rod-goal { fill: none; stroke: #b5651d; stroke-width: 2; stroke-dasharray: 5 3; }
.arm { fill: none; stroke-linecap: round; stroke-linejoin: round; stroke-opacity: 0.8; }
.arm.r0 { stroke: #2f5fb3; }
.arm.r1 { stroke: #d2691e; }
.arm.fail { stroke: #c82828; stroke-dasharray: 6 4; stroke-width: 3; }
.joint { fill: #fff; stroke: #333; stroke-width: 1.5; }
.ee { stroke: #222; stroke-width: 2; }
.ee.r0 { fill: #2f5fb3; }
.ee.r1 { fill: #d2691e; }
.ee.holding { stroke: #b5651d; stroke-width: 5; }
.shoulder { fill: #333; }
)css";

/// Text safe inside an XML element or attribute.
inline std::string escape_xml(std::string_view s) {
    std::string out;
    for (char c : s) switch (c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        case '\'':
            out += "&#39;";
            break;
        default:
            out += c;
        }
    return out;
}

namespace detail {
inline std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", v);
    return buf;
}
inline std::string pixel_points(const view& v, const std::vector<point>& pts) {
    std::string s;
    for (const point& p : pts) {
        point q = v.to_pixels(p);
        if (!s.empty()) s += ' ';
        s += number(q.x) + ',' + number(q.y);
    }
    return s;
}
} // namespace detail

/// One SVG element for a shape, in the view's pixels.
inline std::string svg_element(const view& v, const shape& s) {
    const std::string cls = " class=\"" + escape_xml(s.style) + "\"";
    const point p = s.points.empty() ? point{} : v.to_pixels(s.points[0]);
    switch (s.kind) {
    case shape_kind::polygon:
        return "<polygon" + cls + " points=\"" + detail::pixel_points(v, s.points) + "\"/>";
    case shape_kind::polyline: {
        std::string width = s.width > 0 ? " style=\"stroke-width:" + detail::number(s.width * v.scale) + "px\"" : "";
        return "<polyline" + cls + width + " points=\"" + detail::pixel_points(v, s.points) + "\"/>";
    }
    case shape_kind::circle:
        return "<circle" + cls + " cx=\"" + detail::number(p.x) + "\" cy=\"" + detail::number(p.y) + "\" r=\"" +
               detail::number(s.radius * v.scale) + "\"/>";
    case shape_kind::text:
        return "<text" + cls + " x=\"" + detail::number(p.x) + "\" y=\"" + detail::number(p.y) + "\">" +
               escape_xml(s.text) + "</text>";
    }
    return {};
}

inline std::string svg_elements(const view& v, const std::vector<shape>& shapes) {
    std::string out;
    for (const shape& s : shapes) out += svg_element(v, s) + '\n';
    return out;
}

/// Height in pixels of the caption band under the drawing of an SVG frame.
inline constexpr double caption_band = 28;

/// A standalone SVG document of frame k: the background, the frame, its caption.
inline std::string svg_frame(const scene& sc, std::size_t k) {
    const view& v = sc.area;
    const std::string w = detail::number(v.pixel_width()), h = detail::number(v.pixel_height() + caption_band);
    std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
                      w + "\" height=\"" + h + "\" viewBox=\"0 0 " + w + " " + h + "\">\n<title>" +
                      escape_xml(sc.title) + " — " + escape_xml(sc.frames[k].caption) + "</title>\n<style>" +
                      std::string(stylesheet) + "</style>\n<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n";
    out += svg_elements(v, sc.background);
    out += svg_elements(v, sc.frames[k].shapes);
    out += "<text class=\"caption\" x=\"8\" y=\"" + detail::number(v.pixel_height() + caption_band * 0.65) + "\">" +
           escape_xml(sc.frames[k].caption) + "</text>\n</svg>\n";
    return out;
}

} // namespace hybrid::render
