#pragma once
// The plots, drawn by gnuplot from a generated script: per domain, the time
// to the end of ALL per instance and configuration, a cactus plot (instances
// solved within a time, ALL runs that finished), and the check effort
// (low-level checks per configuration, FIRST and ALL). Each is written as
// PNG and SVG; the data and the script stay beside them, to be re-run.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "group.hpp"

namespace hybrid::bench {

namespace detail {

inline std::string gnuplot_quote(const std::string& s) {
    std::string out = "\"";
    for (char c : s) out += c == '"' ? std::string("\\\"") : std::string(1, c);
    return out + "\"";
}

/// Writes the data files of domain d into dir and returns the gnuplot commands
/// (which name files relative to dir); adds the images they draw to `images`.
inline std::string domain_plots(const domain_runs& d, const std::string& dir, std::vector<std::string>& images) {
    const std::string base = d.domain;
    const std::string path = dir + "/" + base;
    std::string names;  // gnuplot word list of the configuration labels
    for (const auto& c : d.configs) names += (names.empty() ? "" : " ") + c;
    // Time to the end of ALL: one row per instance, one column per configuration.
    {
        std::ofstream f(path + "-time-all.dat");
        f << "instance";
        for (const auto& c : d.configs) f << ' ' << c;
        f << '\n';
        for (const auto& i : d.instances) {
            f << i;
            for (const auto& c : d.configs) {
                const auto* r = d.find(i, c, mode::all);
                if (r && r->status != run_status::error) f << ' ' << std::max(r->stats.time_all, 1e-3);
                else f << " -";
            }
            f << '\n';
        }
    }
    // Cactus: per configuration, the sorted times of the ALL runs that finished.
    {
        std::ofstream f(path + "-cactus.dat");
        for (const auto& c : d.configs) {
            std::vector<double> t;
            for (const auto* r : d.runs)
                if (r->config == c && r->mode == mode::all && r->status == run_status::ok) t.push_back(r->stats.time_all);
            std::sort(t.begin(), t.end());
            f << "# " << c << "\n";  // a block per configuration (index in gnuplot)
            if (t.empty()) f << "0 -\n";  // keeps the block, draws nothing
            for (std::size_t k = 0; k < t.size(); ++k) f << k + 1 << ' ' << std::max(t[k], 1e-3) << '\n';
            f << "\n\n";
        }
    }
    // Check effort: mean low-level checks per configuration, FIRST and ALL.
    {
        std::ofstream f(path + "-check-effort.dat");
        f << "config FIRST ALL\n";
        for (const auto& c : d.configs) {
            f << c;
            for (auto m : {mode::first, mode::all}) {
                double sum = 0;
                int k = 0;
                for (const auto* r : d.runs)
                    if (r->config == c && r->mode == m && r->status != run_status::error) {
                        sum += static_cast<double>(r->stats.ll_count);
                        ++k;
                    }
                f << ' ';
                if (k) f << std::max(sum / k, 1.0);
                else f << '-';
            }
            f << '\n';
        }
    }
    auto both = [&](const std::string& name, const std::string& plot) {  // drawn to .tmp, renamed when complete
        images.push_back(base + "-" + name + ".png");
        images.push_back(base + "-" + name + ".svg");
        return "set terminal pngcairo size 900,560 noenhanced\nset output " + gnuplot_quote(base + "-" + name + ".png.tmp") +
               "\n" + plot + "set terminal svg size 900,560 noenhanced\nset output " +
               gnuplot_quote(base + "-" + name + ".svg.tmp") + "\nreplot\nunset output\nreset\n";
    };
    const std::string names_q = gnuplot_quote(names);
    std::string gp;
    gp += both("time-all", "set datafile missing '-'\nset title " + gnuplot_quote(d.domain + ": time to the end of ALL") +
                               "\nset logscale y\nset ylabel 'seconds (log)'\nset xlabel 'instance'\nset key outside right\n"
                               "set offsets 0.3, 0.3, 0, 0\n"
                               "set grid ytics\nplot for [k=2:" + std::to_string(d.configs.size() + 1) + "] " +
                               gnuplot_quote(base + "-time-all.dat") +
                               " using 0:k:xtic(1) with linespoints title columnheader(k)\n");
    gp += both("cactus", "set title " + gnuplot_quote(d.domain + ": instances whose ALL run finished, by time") +
                             "\nset datafile missing '-'\nset logscale y\nset ylabel 'seconds (log)'\nset xlabel 'instances solved'\n"
                             "set key outside right\nset xtics 1\nset xrange [0:" + std::to_string(d.instances.size()) + "]\n"
                             "set grid\nnames = " + names_q + "\nplot for [k=0:" + std::to_string(d.configs.size() - 1) + "] " +
                             gnuplot_quote(base + "-cactus.dat") + " index k using 1:2 with linespoints title word(names, k+1)\n");
    gp += both("check-effort", "set datafile missing '-'\nset title " +
                                   gnuplot_quote(d.domain + ": low-level checks computed (mean per instance)") +
                                   "\nset style data histograms\nset style histogram clustered gap 1\nset style fill solid 0.8 border -1\n"
                                   "set logscale y\nset ylabel 'checks (log)'\nset xtics rotate by -30\nset key top left\n"
                                   "set grid ytics\nplot " + gnuplot_quote(base + "-check-effort.dat") +
                                   " using 2:xtic(1) title 'FIRST', '' using 3 title 'ALL'\n");
    return gp;
}

} // namespace detail

/// Writes dir/plots.gp and its data, and runs gnuplot on it in dir. Returns
/// false (and leaves the script and plots.log) when gnuplot is missing or fails.
inline bool write_plots(const std::vector<run_record>& records, const std::string& dir) {
    std::string gp;
    std::vector<std::string> images;
    for (const auto& d : group_by_domain(records)) gp += detail::domain_plots(d, dir, images);
    std::ofstream(dir + "/plots.gp") << gp;
    const std::string command = "cd " + detail::gnuplot_quote(dir) + " && gnuplot plots.gp 2>plots.log";
    if (std::system(command.c_str()) != 0) return false;
    for (const auto& image : images)
        if (std::rename((dir + "/" + image + ".tmp").c_str(), (dir + "/" + image).c_str()) != 0) return false;
    return true;
}

} // namespace hybrid::bench
