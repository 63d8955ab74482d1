#pragma once
// The plan viewer. For a legged or a manipulation instance, its lowered
// problem and one of its plans:
//     render_html(...)        one self-contained HTML page stepping through the plan
//     render_svg_frames(...)  one standalone SVG document per state S_0..S_n
//     write_rendering(path, ...)  FILE.html: the page; FILE.svg: the frames as
//                             FILE-000.svg, FILE-001.svg, … (one per state)
// Files are written atomically (a temporary beside the target, then a rename).
// A tool that plans on one domain includes that domain's scene (legged.hpp,
// manipulation.hpp) and write.hpp instead, and so parses no other domain.
#include <filesystem>
#include <string>
#include <vector>

#include "legged.hpp"
#include "manipulation.hpp"
#include "write.hpp"

namespace hybrid::render {

inline scene scene_of(const legged::instance& in, const model::ground_problem& g, const plan& p) {
    return legged_scene(in, g, p);
}
inline scene scene_of(const manipulation::instance& in, const model::ground_problem& g, const plan& p) {
    return manipulation_scene(in, g, p);
}

template <class Instance> std::string render_html(const Instance& in, const model::ground_problem& g, const plan& p) {
    return html_page(scene_of(in, g, p));
}

template <class Instance>
std::vector<std::string> render_svg_frames(const Instance& in, const model::ground_problem& g, const plan& p) {
    return svg_frames(scene_of(in, g, p));
}

/// Renders plan `p` to `path` (.html: the page; .svg: one file per state) and
/// returns the files written.
template <class Instance>
std::vector<std::filesystem::path> write_rendering(const std::filesystem::path& path, const Instance& in,
                                                   const model::ground_problem& g, const plan& p) {
    return write_scene(path, scene_of(in, g, p));
}

} // namespace hybrid::render
