#pragma once
// The plan viewer. For a legged or a manipulation instance, its lowered
// problem and one of its plans:
//     render_html(...)        one self-contained HTML page stepping through the plan
//     render_svg_frames(...)  one standalone SVG document per state S_0..S_n
//     write_rendering(path, ...)  FILE.html: the page; FILE.svg: the frames as
//                             FILE-000.svg, FILE-001.svg, … (one per state)
// Files are written atomically (a temporary beside the target, then a rename).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <hybrid/error.hpp>

#include "html.hpp"
#include "legged.hpp"
#include "manipulation.hpp"
#include "svg.hpp"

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
    const scene sc = scene_of(in, g, p);
    std::vector<std::string> out;
    for (std::size_t k = 0; k < sc.frames.size(); ++k) out.push_back(svg_frame(sc, k));
    return out;
}

/// plan.svg, state k → plan-00k.svg (three digits at least, so the names sort).
inline std::filesystem::path svg_frame_path(const std::filesystem::path& svg, std::size_t k) {
    char num[24];
    std::snprintf(num, sizeof num, "-%03zu", k);
    auto out = svg;
    out.replace_filename(svg.stem().string() + num + svg.extension().string());
    return out;
}

/// Writes `text` to `path` through a temporary file and a rename, so a reader
/// never sees half a file.
inline void write_atomically(const std::filesystem::path& path, const std::string& text) {
    auto tmp = path;
    tmp += ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        out << text;
        out.close();
        if (!out) throw input_error("cannot write " + tmp.string());
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::filesystem::remove(tmp, ec);
        throw input_error("cannot write " + path.string() + ": " + ec.message());
    }
}

/// Renders plan `p` to `path` (.html: the page; .svg: one file per state) and
/// returns the files written.
template <class Instance>
std::vector<std::filesystem::path> write_rendering(const std::filesystem::path& path, const Instance& in,
                                                   const model::ground_problem& g, const plan& p) {
    const auto ext = path.extension();
    if (ext == ".html") {
        write_atomically(path, render_html(in, g, p));
        return {path};
    }
    if (ext == ".svg") {
        std::vector<std::filesystem::path> written;
        const auto frames = render_svg_frames(in, g, p);
        for (std::size_t k = 0; k < frames.size(); ++k) {
            written.push_back(svg_frame_path(path, k));
            write_atomically(written.back(), frames[k]);
        }
        return written;
    }
    throw input_error("--render: '" + path.string() + "' must end in .html or .svg");
}

} // namespace hybrid::render
