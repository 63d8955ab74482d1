#pragma once
// A goal bound written as a sum of terms (hybrid::sum_of; tabulated by
// model/goal_terms.hpp) as clauses over the states of the SAT encoding. In each
// state, ground term k gets order variables y(k, j) <-> "term k >= j", j = 1..max_k,
// from its table: a canonical input tuple u of value v gives u -> y(k, v) and
// u -> not y(k, v + 1), and y(k, j + 1) -> y(k, j). A totalizer (Bailleux &
// Boufkhad, CP 2003) adds them into o_j <-> "the sum >= j", with the clauses of both
// directions, so every new variable is a function of the state and models stay plans
// one to one. The goal at makespan n then asks for "not o_(n - t + 1)" on S_t: a
// state from which the bound says the goal is too far is ruled out before search,
// with the reason the bound gives (two lifted legs and the CM three cells away, say)
// instead of one learnt clause per state and combination.
#include <cstdint>
#include <span>
#include <vector>

#include "../model/goal_terms.hpp"
#include "../model/ground.hpp"
#include "cardinality.hpp"
#include "sink.hpp"

namespace hybrid::encode {

class goal_term_clauses {
public:
    /// Requires: tables[k] is the table of g.goal_terms[k]; g outlives this.
    goal_term_clauses(const model::ground_problem& g, std::vector<model::goal_term_table> tables)
        : g_(&g), tables_(std::move(tables)) {
        for (const auto& t : tables_) max_sum_ += t.max;
    }

    /// The largest value of the sum: a state with slack at least this is never bound.
    int max_sum() const { return max_sum_; }

    /// Defines the sum on one state. `state_lit` maps a model literal (an atom of the
    /// state) to the sink's literal. Returns o_1..o_max_sum, o_j <-> "the sum >= j".
    template <clause_sink S, class StateLit> std::vector<sat::lit> define(S& s, StateLit&& state_lit) const {
        std::vector<std::vector<sat::lit>> parts;
        for (std::size_t k = 0; k < tables_.size(); ++k)
            if (tables_[k].max > 0) parts.push_back(order(s, g_->goal_terms[k], tables_[k], state_lit));
        if (parts.empty()) return {};
        while (parts.size() > 1) { // pairwise, so that the tree is balanced
            std::vector<std::vector<sat::lit>> next;
            for (std::size_t i = 0; i + 1 < parts.size(); i += 2) next.push_back(merge(s, parts[i], parts[i + 1]));
            if (parts.size() % 2) next.push_back(std::move(parts.back()));
            parts = std::move(next);
        }
        return std::move(parts.front());
    }

private:
    /// y_1..y_max of one ground term, defined from its table.
    template <clause_sink S, class StateLit>
    static std::vector<sat::lit> order(S& s, const model::ground_check& gt, const model::goal_term_table& table,
                                       StateLit& state_lit) {
        std::vector<sat::lit> y;
        for (int j = 0; j < table.max; ++j) y.push_back(sat::lit::positive(s.new_var()));
        for (int j = 0; j + 1 < table.max; ++j) clause(s, {~y[j + 1], y[j]});
        std::vector<int> values(gt.inputs.size(), 0);
        std::vector<sat::lit> c;
        for (std::uint64_t k = 0; k < table.values.size(); ++k) {
            if (gt.canonical_key(values) == k) { // each situation once
                c.clear();
                for (std::size_t i = 0; i < gt.inputs.size(); ++i)
                    if (gt.relevant(i, values)) c.push_back(state_lit(not_value(gt.inputs[i], values[i])));
                const int v = table.values[k];
                if (v > 0) {
                    c.push_back(y[v - 1]);
                    s.add_clause(c);
                    c.pop_back();
                }
                if (v < table.max) {
                    c.push_back(~y[v]);
                    s.add_clause(c);
                }
            }
            gt.advance(values, values.size());
        }
        return y;
    }

    /// The literal "input x does not have value v".
    static model::literal not_value(const model::check_input& x, int v) {
        return x.size == 0 ? model::literal{x.first, v == 1} : model::literal{x.first + v, true};
    }

    /// The unary sum of two unary numbers (a_i: "a >= i"), defined both ways.
    template <clause_sink S>
    static std::vector<sat::lit> merge(S& s, const std::vector<sat::lit>& a, const std::vector<sat::lit>& b) {
        const std::size_t p = a.size(), q = b.size();
        std::vector<sat::lit> r;
        for (std::size_t k = 0; k < p + q; ++k) r.push_back(sat::lit::positive(s.new_var()));
        std::vector<sat::lit> c;
        for (std::size_t i = 0; i <= p; ++i)
            for (std::size_t j = 0; j <= q; ++j) {
                if (i + j > 0) { // a >= i and b >= j: r >= i + j
                    c.clear();
                    if (i) c.push_back(~a[i - 1]);
                    if (j) c.push_back(~b[j - 1]);
                    c.push_back(r[i + j - 1]);
                    s.add_clause(c);
                }
                if (i + j < p + q) { // a <= i and b <= j: r <= i + j
                    c.clear();
                    if (i < p) c.push_back(a[i]);
                    if (j < q) c.push_back(b[j]);
                    c.push_back(~r[i + j]);
                    s.add_clause(c);
                }
            }
        return r;
    }

    const model::ground_problem* g_;
    std::vector<model::goal_term_table> tables_;
    int max_sum_ = 0;
};

} // namespace hybrid::encode
