#pragma once
// Each benchmark run in a child process of its own, so that its peak memory
// is its own (wait4's rusage: ru_maxrss of that child), a memory limit
// (RLIMIT_AS) stops only that run, and a run that ignores its time limit can
// be killed (SIGKILL) without losing the others. The child sends its answer
// as text through a pipe and leaves with _exit (no stdio flush, no atexit).
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <system_error>
#include <functional>
#include <new>
#include <string>
#include <vector>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <hybrid/detail/gcc_false_positives.hpp>

HYBRID_GCC_FALSE_POSITIVES_OFF
namespace hybrid::bench {

struct child_limits {
    double wall_seconds = 0;   ///< kill the child (SIGKILL) after this long; 0 = never
    std::size_t memory_mb = 0; ///< address-space limit of the child (RLIMIT_AS); 0 = none
};

enum class child_end {
    finished,        ///< exited normally; `output` is what the body returned
    killed_for_time, ///< ran past child_limits::wall_seconds
    out_of_memory,   ///< an allocation failed under the memory limit
    failed,          ///< the body threw, or the child died of a signal; `output` says why
};

struct child_outcome {
    std::size_t id = 0; ///< the value start() returned
    child_end end = child_end::finished;
    std::string output;
    double wall_seconds = 0; ///< measured by the parent
    double peak_rss_mb = 0;  ///< ru_maxrss of the child
};

/// Children running at once; wait_any() returns them as they end.
class child_pool {
    using clock = std::chrono::steady_clock;
    static constexpr int exit_failed = 2, exit_out_of_memory = 3;

public:
    child_pool() = default;
    child_pool(const child_pool&) = delete;
    child_pool& operator=(const child_pool&) = delete;
    ~child_pool() {
        for (auto& c : running_) {
            ::kill(c.pid, SIGKILL);
            ::waitpid(c.pid, nullptr, 0);
            ::close(c.fd);
        }
    }

    /// Runs body() in a new child process; returns the id of the run.
    std::size_t start(const std::function<std::string()>& body, const child_limits& limits) {
        int fds[2];
        if (::pipe2(fds, O_CLOEXEC) != 0) throw std::system_error(errno, std::generic_category(), "child_pool: pipe");
        pid_t pid = ::fork();
        if (pid < 0) {
            ::close(fds[0]);
            ::close(fds[1]);
            throw std::system_error(errno, std::generic_category(), "child_pool: fork");
        }
        if (pid == 0) {
            ::close(fds[0]);
            run_child(fds[1], body, limits);
        }
        ::close(fds[1]);
        const auto now = clock::now();
        running_.push_back({next_id_,
                            pid,
                            fds[0],
                            now,
                            limits.wall_seconds > 0 ? now + std::chrono::duration_cast<clock::duration>(
                                                                std::chrono::duration<double>(limits.wall_seconds))
                                                    : clock::time_point::max(),
                            {},
                            false});
        return next_id_++;
    }

    std::size_t running() const { return running_.size(); }

    /// Blocks until some child ends (or is killed at its deadline) and returns it.
    child_outcome wait_any() {
        if (running_.empty()) throw std::logic_error("child_pool::wait_any: no child is running");
        for (;;) {
            const auto now = clock::now();
            for (std::size_t i = 0; i < running_.size(); ++i)
                if (running_[i].eof || now >= running_[i].deadline) return reap(i, !running_[i].eof);
            std::vector<pollfd> polls;
            auto soonest = clock::time_point::max();
            for (const auto& c : running_) {
                polls.push_back({c.fd, POLLIN, 0});
                soonest = std::min(soonest, c.deadline);
            }
            int wait_ms = -1;
            if (soonest != clock::time_point::max())
                wait_ms = static_cast<int>(std::chrono::ceil<std::chrono::milliseconds>(soonest - now).count());
            if (::poll(polls.data(), polls.size(), wait_ms) < 0 && errno != EINTR)
                throw std::system_error(errno, std::generic_category(), "child_pool: poll");
            for (std::size_t i = 0; i < polls.size(); ++i)
                if (polls[i].revents != 0) drain(running_[i]);
        }
    }

private:
    struct child {
        std::size_t id;
        pid_t pid;
        int fd;
        clock::time_point started, deadline;
        std::string output;
        bool eof;
    };

    [[noreturn]] static void run_child(int fd, const std::function<std::string()>& body, const child_limits& limits) {
        if (limits.memory_mb > 0) {
            rlimit r{};
            r.rlim_cur = r.rlim_max = static_cast<rlim_t>(limits.memory_mb) << 20;
            ::setrlimit(RLIMIT_AS, &r);
        }
        int code = 0;
        std::string text;
        try {
            text = body();
        } catch (const std::bad_alloc&) {
            ::_exit(exit_out_of_memory);
        } catch (const std::exception& e) {
            text = e.what();
            code = exit_failed;
        }
        for (std::size_t done = 0; done < text.size();) {
            ssize_t n = ::write(fd, text.data() + done, text.size() - done);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) ::_exit(exit_failed);
            done += static_cast<std::size_t>(n);
        }
        ::_exit(code);
    }

    static void drain(child& c) {
        char buf[4096];
        ssize_t n = ::read(c.fd, buf, sizeof buf);
        if (n > 0)
            c.output.append(buf, static_cast<std::size_t>(n));
        else if (n == 0 || errno != EINTR)
            c.eof = true;
    }

    child_outcome reap(std::size_t i, bool kill_it) {
        child c = std::move(running_[i]);
        running_.erase(running_.begin() + static_cast<std::ptrdiff_t>(i));
        if (kill_it) ::kill(c.pid, SIGKILL);
        int status = 0;
        rusage usage{};
        while (::wait4(c.pid, &status, 0, &usage) < 0 && errno == EINTR) {
        }
        ::close(c.fd);
        child_outcome out;
        out.id = c.id;
        out.output = std::move(c.output);
        out.wall_seconds = std::chrono::duration<double>(clock::now() - c.started).count();
        out.peak_rss_mb = static_cast<double>(usage.ru_maxrss) / 1024.0; // KiB on Linux
        if (kill_it)
            out.end = child_end::killed_for_time;
        else if (WIFEXITED(status) && WEXITSTATUS(status) == 0)
            out.end = child_end::finished;
        else if (WIFEXITED(status) && WEXITSTATUS(status) == exit_out_of_memory)
            out.end = child_end::out_of_memory;
        else {
            out.end = child_end::failed;
            if (WIFSIGNALED(status))
                out.output = std::string("killed by signal ") + ::strsignal(WTERMSIG(status));
            else if (out.output.empty())
                out.output = "exit code " + std::to_string(WEXITSTATUS(status));
        }
        return out;
    }

    std::vector<child> running_;
    std::size_t next_id_ = 0;
};

} // namespace hybrid::bench
HYBRID_GCC_FALSE_POSITIVES_ON
