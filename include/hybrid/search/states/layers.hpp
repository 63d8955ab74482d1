#pragma once
// The layered forward search at a fixed makespan n: layer t holds the states
// reachable in t steps that the caller keeps (bounds, checks); every valid
// step is an edge. A backward pass counts the paths from each state to a goal
// state of layer n (exactly, in saturating 128 bits); the plans are then
// enumerated by walking from S0 along edges into states with paths left, so
// that every branch of the walk ends in a plan.
#include <cstdint>
#include <vector>

#include "count.hpp"
#include "limits.hpp"
#include "packed_state.hpp"
#include "state_table.hpp"
#include "step_table.hpp"
#include "successors.hpp"

#include "../../model/plan.hpp"

namespace hybrid::search::states {

class layered_graph {
public:
    layered_graph(const packed_layout& layout, successor_generator& gen, search_limits limits)
        : layout_(&layout), gen_(&gen), limits_(limits) {}

    /// Builds layers 0..n from `init`. prune(t, values) is a cheap test that
    /// drops a state of depth t at once (a bound); keep(t, values, parent) the costly
    /// one (parent: the values of the state it was generated from, or null); tick() is called now and then.
    /// Contract: prune(t, values) holds for every state with a fact farther than
    /// n - t from the goal by the generator's fact distances (expand's budget),
    /// and keep's answer depends on the values only.
    template <class Prune, class Keep, class Tick>
    void build(const std::int32_t* init, int n, Prune&& prune, Keep&& keep, Tick&& tick) {
        n_ = n;
        layers_.clear();
        for (int t = 0; t <= n; ++t) layers_.emplace_back(layout_->words());
        std::vector<word> packed(layout_->words());
        std::vector<std::int32_t> values(gen_->num_vars());
        bool inserted = false;
        if (!gen_->state_ok(init) || prune(0, init) || !keep(0, init, nullptr)) return;
        layout_->pack(init, packed.data());
        layers_[0].states.insert(packed.data(), inserted);
        std::uint64_t ticks = 0;
        for (int t = 0; t < n; ++t) {
            layer& from = layers_[t];
            layer& to = layers_[t + 1];
            from.edge_begin.assign(1, 0);
            for (std::uint32_t i = 0; i < from.states.size(); ++i) {
                if ((++ticks & 255) == 0) tick();
                layout_->unpack(from.states.at(i), values.data());
                gen_->expand(
                    values.data(),
                    [&](const std::vector<std::int32_t>& step, const std::int32_t* next) {
                        if (prune(t + 1, next)) return;
                        layout_->pack(next, packed.data());
                        std::uint32_t j = to.states.find(packed.data());
                        if (j == state_table::none) {
                            if (to.rejected.find(packed.data()) != state_table::none) return;
                            if (!keep(t + 1, next, values.data())) {
                                to.rejected.insert(packed.data(), inserted); // reached again from other parents
                                return;
                            }
                            j = to.states.insert(packed.data(), inserted);
                            if (limits_.max_layer_states && to.states.size() > limits_.max_layer_states)
                                throw search_stopped{"layer " + std::to_string(t + 1) + " has more than " +
                                                     std::to_string(limits_.max_layer_states) + " states"};
                        }
                        from.edges.push_back({j, steps_.intern(step)});
                    },
                    n - (t + 1));
                from.edge_begin.push_back(static_cast<std::uint32_t>(from.edges.size()));
                if (limits_.memory_mb && (i & 1023) == 0 && bytes() > (limits_.memory_mb << 20))
                    throw search_stopped{"the search's tables exceed " + std::to_string(limits_.memory_mb) + " MiB"};
            }
            to.rejected.clear(); // only layer t + 1's own generation asks it
        }
        // Paths to the goal, backwards.
        layer& last = layers_[n];
        last.ways.assign(last.states.size(), 0);
        for (std::uint32_t i = 0; i < last.states.size(); ++i) {
            layout_->unpack(last.states.at(i), values.data());
            last.ways[i] = gen_->goal_holds(values.data()) ? 1 : 0;
        }
        for (int t = n; t-- > 0;) {
            layer& l = layers_[t];
            const auto& next = layers_[t + 1].ways;
            l.ways.assign(l.states.size(), 0);
            for (std::uint32_t i = 0; i < l.states.size(); ++i) {
                path_count w = 0;
                for (std::uint32_t e = l.edge_begin[i]; e < l.edge_begin[i + 1]; ++e)
                    w = add_saturating(w, next[l.edges[e].to]);
                l.ways[i] = w;
            }
        }
    }

    /// Paths from S0 to a goal state at depth n: the plans of the search.
    path_count count() const { return layers_.empty() || layers_[0].ways.empty() ? 0 : layers_[0].ways[0]; }

    /// Calls visit(plan, history) on each plan (history: the values of S_0..S_n)
    /// until it returns false; returns false if it was stopped so.
    template <class Visit> bool walk(Visit&& visit) {
        if (count() == 0) return true;
        plan p;
        p.steps.resize(n_);
        std::vector<std::vector<std::int32_t>> history(n_ + 1, std::vector<std::int32_t>(gen_->num_vars()));
        layout_->unpack(layers_[0].states.at(0), history[0].data());
        return walk_from(0, 0, p, history, visit);
    }

    std::uint64_t states() const {
        std::uint64_t s = 0;
        for (const auto& l : layers_) s += l.states.size();
        return s;
    }
    std::uint64_t edges() const {
        std::uint64_t s = 0;
        for (const auto& l : layers_) s += l.edges.size();
        return s;
    }
    std::uint64_t largest_layer() const {
        std::uint64_t s = 0;
        for (const auto& l : layers_) s = std::max<std::uint64_t>(s, l.states.size());
        return s;
    }
    std::size_t bytes() const {
        std::size_t b = 0;
        for (const auto& l : layers_)
            b += l.states.bytes() + l.rejected.bytes() + l.edges.capacity() * sizeof(edge) +
                 l.edge_begin.capacity() * sizeof(std::uint32_t) + l.ways.capacity() * sizeof(path_count);
        return b;
    }
    void release() { layers_.clear(); }

private:
    struct edge {
        std::uint32_t to, step;
    };
    struct layer {
        explicit layer(int words) : states(words), rejected(words) {}
        state_table states;
        state_table rejected; ///< states that failed keep, while the layer is generated
        std::vector<std::uint32_t> edge_begin;
        std::vector<edge> edges;
        std::vector<path_count> ways;
    };

    template <class Visit>
    bool walk_from(int t, std::uint32_t i, plan& p, std::vector<std::vector<std::int32_t>>& history, Visit& visit) {
        if (t == n_)
            return visit(static_cast<const plan&>(p),
                         static_cast<const std::vector<std::vector<std::int32_t>>&>(history));
        const layer& l = layers_[t];
        const auto& next = layers_[t + 1];
        for (std::uint32_t e = l.edge_begin[i]; e < l.edge_begin[i + 1]; ++e) {
            const edge& x = l.edges[e];
            if (next.ways[x.to] == 0) continue;
            const auto step = steps_.at(x.step);
            p.steps[t].assign(step.begin(), step.end());
            layout_->unpack(next.states.at(x.to), history[t + 1].data());
            if (!walk_from(t + 1, x.to, p, history, visit)) return false;
        }
        return true;
    }

    const packed_layout* layout_;
    successor_generator* gen_;
    search_limits limits_;
    int n_ = 0;
    std::vector<layer> layers_;
    step_table steps_;
};

} // namespace hybrid::search::states
