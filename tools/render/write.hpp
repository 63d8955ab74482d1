#pragma once
// Writing a drawn plan (a scene) to files: FILE.html, one self-contained page
// stepping through the plan; FILE.svg, one standalone SVG document per state
// (FILE-000.svg, FILE-001.svg, ...). Files are written atomically (a temporary
// beside the target, then a rename). Knows no domain: a tool that plans on one
// domain includes only that domain's scene (legged.hpp, manipulation.hpp).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

#include <hybrid/error.hpp>

#include "html.hpp"
#include "scene.hpp"
#include "svg.hpp"

namespace hybrid::render {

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

/// The scene's frames, one standalone SVG document per state.
inline std::vector<std::string> svg_frames(const scene& sc) {
    std::vector<std::string> out;
    for (std::size_t k = 0; k < sc.frames.size(); ++k) out.push_back(svg_frame(sc, k));
    return out;
}

/// Writes the scene to `path` (.html: the page; .svg: one file per state) and
/// returns the files written.
inline std::vector<std::filesystem::path> write_scene(const std::filesystem::path& path, const scene& sc) {
    const auto ext = path.extension();
    if (ext == ".html") {
        write_atomically(path, html_page(sc));
        return {path};
    }
    if (ext == ".svg") {
        std::vector<std::filesystem::path> written;
        const auto frames = svg_frames(sc);
        for (std::size_t k = 0; k < frames.size(); ++k) {
            written.push_back(svg_frame_path(path, k));
            write_atomically(written.back(), frames[k]);
        }
        return written;
    }
    throw input_error("--render: '" + path.string() + "' must end in .html or .svg");
}

} // namespace hybrid::render
