#pragma once
// The command-line syntax the tools share, on CLI11: `--flag VALUE` (or
// `--flag=VALUE`), each flag at most once, --help and --version, and messages
// that name the flag ("--timeout needs a value", "--mode is given twice",
// "unknown option '--x'"). Values are taken as text and converted by the
// tool (number<T>), so that each message says what the flag expects.
#include <charconv>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "errors.hpp"
#include "version.hpp"
#include <hybrid/detail/gcc_false_positives.hpp>

HYBRID_GCC_FALSE_POSITIVES_OFF
namespace hybrid::cli {

class command_line {
    /// CLI11's help with the tool's own usage line first, then what it does.
    class help_formatter : public CLI::Formatter {
    public:
        explicit help_formatter(std::string head) : head_(std::move(head)) {}
        std::string make_description(const CLI::App*) const override { return ""; }
        std::string make_usage(const CLI::App*, std::string) const override { return head_; }

    private:
        std::string head_;
    };

public:
    /// `usage` is the first line of --help after "usage: ", `about` the text below it.
    command_line(std::string tool, std::string usage, std::string about) : tool_(std::move(tool)), app_(about, tool_) {
        app_.allow_extras(); // reported by parse(), in the tools' words
        app_.set_version_flag("--version", tool_ + " " + version_string(), "print the version and exit");
        auto formatter = std::make_shared<help_formatter>("usage: " + usage + "\n\n" + about + "\n");
        formatter->column_width(22);
        app_.formatter(formatter);
    }

    /// An option with a value, kept as text (empty: not given).
    CLI::Option* value(const std::string& name, std::string& target, const std::string& type, const std::string& help) {
        auto* o =
            app_.add_option(name, target, help)->type_name(type)->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
        options_.push_back(o);
        return o;
    }
    /// An option with a value that may be given several times (--instances).
    CLI::Option* values(const std::string& name, std::vector<std::string>& target, const std::string& type,
                        const std::string& help) {
        return app_.add_option(name, target, help)
            ->type_name(type)
            ->expected(1)
            ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    }
    /// An option without a value.
    CLI::Option* flag(const std::string& name, bool& target, const std::string& help) {
        auto* o = app_.add_flag(name, target, help);
        options_.push_back(o);
        return o;
    }
    /// Positional arguments (operands), in order.
    CLI::Option* operands(const std::string& name, std::vector<std::string>& target, const std::string& help) {
        return app_.add_option(name, target, help)->type_name("");
    }
    /// Text after the options in --help.
    void footer(const std::string& text) { app_.footer(text); }

    /// Parses argv; prints --help or --version and throws finished{0}; throws
    /// command_line_error naming the flag for a missing value, a repeated flag,
    /// an unknown option or an unexpected argument.
    void parse(int argc, const char* const* argv) {
        try {
            app_.parse(argc, argv);
        } catch (const CLI::CallForHelp&) {
            std::cout << app_.help();
            throw finished{exit_completed};
        } catch (const CLI::CallForVersion& v) {
            std::cout << v.what() << '\n';
            throw finished{exit_completed};
        } catch (const CLI::ArgumentMismatch& e) { // "--x: 1 required TYPE missing"
            const std::string what = e.what();
            throw command_line_error(what.substr(0, what.find(':')) + " needs a value");
        } catch (const CLI::ParseError& e) {
            throw command_line_error(e.what());
        }
        for (const auto* o : options_)
            if (o->count() > 1) throw command_line_error(o->get_name() + " is given twice");
        for (const auto& extra : app_.remaining()) {
            if (extra.size() > 1 && extra[0] == '-') throw command_line_error("unknown option '" + extra + "'");
            throw command_line_error("unexpected argument '" + extra + "'");
        }
    }

    /// The text of --help.
    std::string help() const { return app_.help(); }

private:
    std::string tool_;
    CLI::App app_;
    std::vector<CLI::Option*> options_;
};

/// argv[0] without its folder ("build/warehouse-plan" is "warehouse-plan").
inline std::string program_name(int argc, const char* const* argv, std::string fallback = "tool") {
    if (argc < 1 || !argv[0] || !*argv[0]) return fallback;
    const std::string path = argv[0];
    return path.substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
}

/// `text` as a T (all of it), or a command_line_error "FLAG expects EXPECTED, not 'TEXT'".
template <class T> T number(std::string_view flag, std::string_view text, std::string_view expected) {
    T x{};
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
    bool ok = ec == std::errc{} && end == text.data() + text.size();
    if constexpr (std::is_floating_point_v<T>) ok = ok && std::isfinite(x);
    if (!ok)
        throw command_line_error(std::string(flag) + " expects " + std::string(expected) + ", not '" +
                                 std::string(text) + "'");
    return x;
}

/// "a,b,,c" as {"a", "b", "c"}.
inline std::vector<std::string> split_list(std::string_view text) {
    std::vector<std::string> out;
    std::size_t pos = 0;
    while (pos <= text.size()) {
        const auto end = std::min(text.find(',', pos), text.size());
        if (end > pos) out.emplace_back(text.substr(pos, end - pos));
        pos = end + 1;
    }
    return out;
}

} // namespace hybrid::cli
HYBRID_GCC_FALSE_POSITIVES_ON
