#pragma once
// Helpers for the loader tests: the shipped instance files, and the message a loader
// throws for a JSON value.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <hybrid/error.hpp>

#include "support/data.hpp"

/// Every shipped instance file of `domain`: examples/<domain>/instances/ with its
/// subfolders, and the tiny instances of the reference data.
inline std::vector<std::string> shipped_instance_files(const std::string& domain) {
    std::vector<std::string> files;
    for (const std::string& dir : {test_support::instance_file(domain + "/"), test_support::reference_file("tiny")})
        for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
            if (entry.path().extension() != ".json" || entry.path().filename() == "expected.json") continue;
            std::ifstream in(entry.path());
            if (nlohmann::json::parse(in).value("domain", "") == domain) files.push_back(entry.path().string());
        }
    return files;
}

inline nlohmann::json read_json(const std::string& path) {
    std::ifstream in(path);
    return nlohmann::json::parse(in);
}

/// The input_error message of `parse(j)`, or "" when it loads.
template <typename Parse> std::string error_of(Parse parse, const nlohmann::json& j) {
    try {
        parse(j);
    } catch (const hybrid::input_error& e) {
        return e.what();
    }
    return "";
}

/// A temporary file holding `text`, removed on destruction.
struct temp_file {
    std::string path;
    temp_file(const std::string& name, const std::string& text)
        : path((std::filesystem::temp_directory_path() / name).string()) {
        std::ofstream(path) << text;
    }
    ~temp_file() { std::filesystem::remove(path); }
};
