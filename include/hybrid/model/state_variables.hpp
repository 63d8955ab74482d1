#pragma once
// The ground problem's atoms seen as state variables: one variable per
// functional fluent grounding (its value group; value = index in the group)
// and one two-valued variable per boolean atom (value 1 = true). A literal on
// an atom becomes a test on one variable: "x == v" or "x != v". The
// state-space search packs states by these variables; the reachability bounds
// are computed over their values.
#include <cstdint>
#include <vector>

#include "../error.hpp"
#include "ground.hpp"

namespace hybrid::model {

/// A literal as a test on one variable: true iff (value of var == value) == eq.
struct var_test {
    std::int32_t var = 0;
    std::int32_t value = 0;
    bool eq = true;
    template <class Values> bool holds(const Values& v) const { return (v[var] == value) == eq; }
};

class state_variables {
public:
    explicit state_variables(const ground_problem& g) : atom_var_(g.num_atoms, -1), atom_value_(g.num_atoms, 1) {
        for (const auto& grp : g.groups) {
            for (int v = 0; v < grp.size; ++v) {
                atom_var_[grp.first + v] = size();
                atom_value_[grp.first + v] = v;
            }
            domain_.push_back(grp.size);
            first_atom_.push_back(grp.first);
            boolean_.push_back(0);
        }
        for (std::int32_t a = 0; a < g.num_atoms; ++a)
            if (atom_var_[a] < 0) {
                atom_var_[a] = size();
                domain_.push_back(2);
                first_atom_.push_back(a);
                boolean_.push_back(1);
            }
        for (std::int32_t x = 0; x < size(); ++x) {
            first_fact_.push_back(num_facts_);
            num_facts_ += domain_[x];
        }
    }

    std::int32_t size() const { return static_cast<std::int32_t>(domain_.size()); }
    std::int32_t domain(std::int32_t x) const { return domain_[x]; }
    bool is_boolean(std::int32_t x) const { return boolean_[x] != 0; }
    std::int32_t var_of(std::int32_t atom) const { return atom_var_[atom]; }
    /// The atom that "x == v" means (a boolean variable: its atom, for either value).
    std::int32_t atom_of(std::int32_t x, std::int32_t v) const {
        return boolean_[x] ? first_atom_[x] : first_atom_[x] + v;
    }

    /// A fact is one value of one variable; facts are numbered densely.
    std::int32_t fact(std::int32_t x, std::int32_t v) const { return first_fact_[x] + v; }
    std::int32_t num_facts() const { return num_facts_; }

    var_test test(literal l) const {
        const std::int32_t x = atom_var_[l.index];
        if (boolean_[x]) return {x, l.negated ? 0 : 1, true};
        return {x, atom_value_[l.index], !l.negated};
    }

    /// The value of every variable in a state given by atoms.
    std::vector<std::int32_t> values(const std::vector<bool>& atoms) const {
        std::vector<std::int32_t> out(size(), 0);
        for (std::int32_t x = 0; x < size(); ++x) {
            if (boolean_[x]) {
                out[x] = atoms[first_atom_[x]] ? 1 : 0;
                continue;
            }
            int n = 0;
            for (int v = 0; v < domain_[x]; ++v)
                if (atoms[first_atom_[x] + v]) out[x] = v, ++n;
            if (n != 1) throw usage_error("state_variables: a functional fluent has " + std::to_string(n) + " values");
        }
        return out;
    }
    /// The atoms of a state given by its variables.
    std::vector<bool> atoms(const std::vector<std::int32_t>& values, std::int32_t num_atoms) const {
        std::vector<bool> out(num_atoms, false);
        for (std::int32_t x = 0; x < size(); ++x)
            if (boolean_[x])
                out[first_atom_[x]] = values[x] == 1;
            else
                out[first_atom_[x] + values[x]] = true;
        return out;
    }

private:
    std::vector<std::int32_t> atom_var_, atom_value_, domain_, first_atom_, first_fact_;
    std::vector<char> boolean_;
    std::int32_t num_facts_ = 0;
};

} // namespace hybrid::model
