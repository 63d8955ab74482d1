#pragma once
// The limits that the library cannot enforce from inside: a user check, a batch
// precomputation or the lowering of a large instance cannot be interrupted. A watchdog
// thread watches the clock and SIGINT; when the run overstays --timeout (by a 2 % grace,
// time for the library's own clean stop) or does not stop within half a second of
// SIGINT, it prints the partial statistics and ends the process with std::_Exit. The
// same partial report answers std::bad_alloc under --memory-limit. Exactly one report is
// printed per run: whoever claims it first (the normal output or the watchdog).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <string>
#include <thread>

#include <sys/resource.h>

#include "../peak_rss.hpp"

#include "json_output.hpp"
#include "errors.hpp"
#include <hybrid/detail/gcc_false_positives.hpp>

HYBRID_GCC_FALSE_POSITIVES_OFF
namespace hybrid::cli {

class run_guard {
    using clock = std::chrono::steady_clock;

public:
    static run_guard& instance() {
        static run_guard guard;
        return guard;
    }

    /// Arms SIGINT, the watchdog (with a timeout > 0) and the memory limit (MB > 0).
    void start(double timeout, std::uint64_t memory_limit_mb) {
        std::signal(SIGINT, [](int) { instance().interrupted_.store(true); });
        std::thread([this, timeout] { watch(timeout); }).detach(); // before the limit: a thread needs its stack
        if (memory_limit_mb > 0) {
            const rlim_t bytes = static_cast<rlim_t>(memory_limit_mb) << 20;
            const rlimit limit{bytes, bytes};
            setrlimit(RLIMIT_AS, &limit);
        }
    }

    const std::atomic<bool>* interrupt_flag() const { return &interrupted_; }
    bool interrupted() const { return interrupted_.load(); }

    /// The fields known before the search: instance, strategy, mode.
    void describe_run(const std::string& instance_name, const std::string& strategy, const std::string& mode) {
        const std::lock_guard lock(mutex_);
        head_ = {{"instance", instance_name}, {"strategy", strategy}, {"mode", mode}};
    }
    /// Called on each feasible plan (solve_options::on_plan).
    void plan_found() {
        if (plans_.fetch_add(1) == 0) time_first_.store(elapsed());
    }

    /// True for the first caller only: it prints the run's one report.
    bool claim_report() { return !reported_.exchange(true); }
    /// The normal output lost the claim: the watchdog is ending the process.
    [[noreturn]] void wait_for_exit() {
        for (;;) std::this_thread::sleep_for(std::chrono::hours(1));
    }

    /// Prints the partial statistics with `reason` (timed_out, memory_out or interrupted)
    /// true, then ends the process with `exit_code`.
    [[noreturn]] void report_partial(const char* reason, int exit_code) {
        json_object out;
        {
            const std::lock_guard lock(mutex_);
            out = head_;
        }
        const double first = time_first_.load();
        out["time_first"] = first < 0 ? json_object() : json_object(first);
        out["time_all"] = elapsed();
        out["plans"] = plans_.load();
        out["peak_rss_mb"] = tools::peak_rss_mb();
        out["timed_out"] = std::string(reason) == "timed_out";
        out["memory_out"] = std::string(reason) == "memory_out";
        out["interrupted"] = std::string(reason) == "interrupted";
        out["partial"] = true; // the statistics the search could not hand over are missing
        std::cout << out.dump(2) << '\n' << std::flush;
        std::fflush(nullptr);
        std::_Exit(exit_code);
    }

private:
    double elapsed() const { return std::chrono::duration<double>(clock::now() - start_).count(); }

    void watch(double timeout) {
        const double deadline = timeout > 0 ? timeout + std::clamp(0.02 * timeout, 0.01, 1.0) : 0;
        double interrupted_at = -1;
        for (;;) {
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
            if (interrupted_.load() && interrupted_at < 0) interrupted_at = elapsed();
            const bool overdue =
                (deadline > 0 && elapsed() >= deadline) || (interrupted_at >= 0 && elapsed() >= interrupted_at + 0.5);
            if (!overdue) continue;
            if (!claim_report()) return; // the normal output is being printed
            if (interrupted_at >= 0) report_partial("interrupted", exit_interrupted);
            report_partial("timed_out", exit_timed_out);
        }
    }

    clock::time_point start_ = clock::now();
    std::atomic<bool> interrupted_{false}, reported_{false};
    std::atomic<std::uint64_t> plans_{0};
    std::atomic<double> time_first_{-1};
    std::mutex mutex_;
    json_object head_;
};

} // namespace hybrid::cli
HYBRID_GCC_FALSE_POSITIVES_ON
