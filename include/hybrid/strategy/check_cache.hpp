#pragma once
// One cache of check results per check, shared by every strategy, and the only
// place where user checks are called: it counts distinct computations, times
// them, and turns an exception into a check_error naming the check and input.
// A caller that evaluates many inputs in a row (Pre's tables) times them as one.
// It also keeps the explanations of failures (model/check_explanation.hpp).
#include <cassert>
#include <chrono>
#include <cstdint>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "../error.hpp"
#include "../model/check_explanation.hpp"
#include "../model/evaluate.hpp"
#include "../model/ground.hpp"
#include "../stats.hpp"
#include "result_table.hpp"

namespace hybrid::strategy {

template <class D> class check_cache {
public:
    using instance = typename D::instance;

    check_cache(const instance& in, const model::ground_problem& g, statistics& stats)
        : in_(&in), g_(&g), stats_(&stats), explained_(g.checks.size()) {
        for (std::size_t k = 0; k < g.check_names.size(); ++k)
            explains_.push_back(model::explains_check<D>(static_cast<std::int32_t>(k)));
        std::vector<std::int32_t> slot_of_kind(g.check_names.size(), -1);
        std::vector<bool> independent(g.check_names.size(), false);
        std::size_t k = 0;
        for_each_type<typename D::checks>([&]<class C>(C*) { independent[k++] = object_independent_v<C>; });
        for (const auto& c : g.checks) {
            std::uint64_t space = 1;
            for (const auto& x : c.inputs) {
                if (space > UINT64_MAX / static_cast<std::uint64_t>(x.domain()))
                    throw usage_error("check '" + g.check_names[c.kind] + "': its input space is too large to index");
                space *= static_cast<std::uint64_t>(x.domain());
            }
            if (independent[c.kind] && slot_of_kind[c.kind] >= 0) {
                slot_.push_back(slot_of_kind[c.kind]);
                if (space_[slot_of_kind[c.kind]] != space)
                    throw usage_error("check '" + g.check_names[c.kind] +
                                      "' says it is object_independent but its objects read differently shaped inputs");
            } else {
                slot_.push_back(static_cast<std::int32_t>(tables_.size()));
                if (independent[c.kind]) slot_of_kind[c.kind] = slot_.back();
                tables_.emplace_back(space);
                space_.push_back(space);
            }
        }
    }

    /// Index of a value tuple in the input space of ground check `c` (first input slowest).
    std::uint64_t key(std::int32_t c, std::span<const int> values) const {
        std::uint64_t k = 0;
        const auto& in = g_->checks[c].inputs;
        for (std::size_t i = 0; i < in.size(); ++i) k = k * static_cast<std::uint64_t>(in[i].domain()) + values[i];
        return k;
    }
    std::uint64_t space(std::int32_t c) const { return space_[slot_[c]]; }

    /// The check's answer on `values`, computed once per distinct input
    /// (inputs that do not matter are set to 0 first).
    bool feasible(std::int32_t c, std::span<const int> raw) {
        const std::uint64_t k = canonical_key(c, raw);
        return result(c, k, canonical_, true);
    }
    /// As feasible, for a caller that walks the input space in key order and times its
    /// whole batch (Pre; it records the time with add_time): `values` must be canonical
    /// (ground_check::canonicalize leaves them as they are) and k their key. A
    /// computation is not timed.
    bool feasible_canonical_untimed(std::int32_t c, std::uint64_t k, std::span<const int> values) {
        assert(k == key(c, values));
        return result(c, k, values, false);
    }
    /// Ground check c's results are about to be recorded for (nearly) its whole input space.
    void expect_whole_space(std::int32_t c) { tables_[slot_[c]].make_dense(); }
    void add_time(std::int32_t c, double seconds) {
        stats_->checks[g_->checks[c].kind].seconds += seconds;
        stats_->ll_time += seconds;
    }

    /// Whether ground check c's type has an `explain` hook (model/check.hpp).
    bool explains(std::int32_t c) const { return explains_[g_->checks[c].kind]; }

    /// Requires: ground check c fails on `raw`. The inputs that fail for the
    /// reason `raw` does: raw itself (an input that does not matter allows any
    /// value), widened by the check's `explain` hook; computed once per distinct input.
    const check_explanation& explanation(std::int32_t c, std::span<const int> raw) {
        const auto& gc = g_->checks[c];
        const std::uint64_t k = canonical_key(c, raw);
        std::span<const int> values(canonical_);
        auto& known = explained_[c];
        if (auto it = known.find(k); it != known.end()) return it->second;
        domains_.clear();
        for (const auto& x : gc.inputs) domains_.push_back(x.domain());
        check_explanation e(domains_);
        for (std::size_t i = 0; i < gc.inputs.size(); ++i) {
            if (gc.relevant(i, values))
                e.allow(i, values[i]);
            else
                e.allow_any(i);
        }
        if (explains_[gc.kind]) {
            try {
                model::explain_check<D>(*in_, gc.kind, gc.object, values, e);
            } catch (const std::exception& ex) {
                throw check_error("check '" + g_->check_names[gc.kind] + "' threw explaining " + describe(c, values) +
                                  ": " + ex.what());
            }
#ifndef NDEBUG
            sample_soundness(c, values, e);
#endif
        }
        return known.emplace(k, std::move(e)).first->second;
    }

    /// Records results computed outside (a dedicated batch precomputation).
    void record_batch(std::int32_t c, const std::vector<std::uint8_t>& results, double seconds) {
        auto& table = tables_[slot_[c]];
        table.make_dense();
        auto& st = stats_->checks[g_->checks[c].kind];
        std::uint64_t fresh = 0;
        for (std::uint64_t k = 0; k < results.size(); ++k) fresh += table.insert(k, results[k] != 0);
        st.count += fresh;
        stats_->ll_count += fresh;
        add_time(c, seconds);
    }
    bool cached(std::int32_t c, std::uint64_t k, bool& out) const {
        const int r = tables_[slot_[c]].find(k);
        if (r < 0) return false;
        out = r == 1;
        return true;
    }

    std::string describe(std::int32_t c, std::span<const int> values) const {
        const auto& gc = g_->checks[c];
        std::string s = "object " + std::to_string(gc.object) + ", input (";
        for (std::size_t i = 0; i < values.size(); ++i) {
            const auto& x = gc.inputs[i];
            s += (i ? ", " : "") + (x.size == 0 ? g_->atom_names[x.first] + "=" + std::to_string(values[i])
                                                : g_->atom_names[x.first + values[i]]);
        }
        return s + ")";
    }

private:
    /// The key of raw's canonical form, which it leaves in canonical_.
    std::uint64_t canonical_key(std::int32_t c, std::span<const int> raw) {
        canonical_.assign(raw.begin(), raw.end());
        g_->checks[c].canonicalize(canonical_);
        return key(c, canonical_);
    }

    /// The result for canonical `values` with key k: recorded, or computed (timed when
    /// `timed`), counted and recorded.
    bool result(std::int32_t c, std::uint64_t k, std::span<const int> values, bool timed) {
        auto& table = tables_[slot_[c]];
        auto& st = stats_->checks[g_->checks[c].kind];
        if (const int known = table.find(k); known >= 0) {
            ++st.cache_hits;
#ifndef NDEBUG
            // Debug builds recompute now and then: a check must be a function of its inputs.
            if ((st.cache_hits & 63) == 0 && compute(c, values) != (known == 1))
                throw check_error("check '" + g_->check_names[g_->checks[c].kind] +
                                  "' gave two different answers for " + describe(c, values));
#endif
            return known == 1;
        }
        bool r;
        if (timed) {
            const auto t0 = std::chrono::steady_clock::now();
            r = compute(c, values);
            add_time(c, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        } else {
            r = compute(c, values);
        }
        ++st.count;
        ++stats_->ll_count;
        table.insert(k, r);
        return r;
    }

#ifndef NDEBUG
    /// Debug builds try a few inputs of each new explanation: they must fail too.
    void sample_soundness(std::int32_t c, std::span<const int> values, const check_explanation& e) {
        std::vector<int> y(values.begin(), values.end());
        for (int round = 0; round < 8; ++round) {
            for (std::size_t i = 0; i < y.size(); ++i) {
                const int options = e.count(i);
                int pick = static_cast<int>(next_random() % static_cast<std::uint64_t>(options));
                for (int v = 0; v < e.domain(i); ++v)
                    if (e.allowed(i, v) && pick-- == 0) {
                        y[i] = v;
                        break;
                    }
            }
            if (compute(c, y))
                throw check_error("check '" + g_->check_names[g_->checks[c].kind] + "' explains its failure on " +
                                  describe(c, values) + " with inputs that pass, e.g. " + describe(c, y));
        }
    }
    std::uint64_t next_random() { // splitmix64: reproducible, no <random> state to carry
        std::uint64_t z = (random_ += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    std::uint64_t random_ = 0;
#endif

    bool compute(std::int32_t c, std::span<const int> values) const {
        const auto& gc = g_->checks[c];
        try {
            return model::evaluate_check<D>(*in_, gc.kind, gc.object, values);
        } catch (const std::exception& e) {
            throw check_error("check '" + g_->check_names[gc.kind] + "' threw on " + describe(c, values) + ": " +
                              e.what());
        } catch (...) {
            throw check_error("check '" + g_->check_names[gc.kind] + "' threw on " + describe(c, values));
        }
    }

    const instance* in_;
    const model::ground_problem* g_;
    statistics* stats_;
    std::vector<std::int32_t> slot_; // per ground check: its table
    std::vector<result_table> tables_;
    std::vector<std::uint64_t> space_;
    std::vector<int> canonical_;
    std::vector<char> explains_;                                                  // per check kind
    std::vector<std::unordered_map<std::uint64_t, check_explanation>> explained_; // per ground check
    std::vector<std::int32_t> domains_;
};

} // namespace hybrid::strategy
