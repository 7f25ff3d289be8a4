#pragma once

#include "core/Error.hpp"
#include "core/Types.hpp"
#include "particles/ParticleKind.hpp"

#include <atomic>
#include <cstdint>
#include <fmt/core.h>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace mps {

//- All particles of a run as a structure of arrays.
//
//  Always present: position x, velocity u, pressure p, number density n and kind. Every other
//  field (eddy viscosity, k, epsilon, ...) is optional: it exists only when a model asks for it
//  with addScalarField/addVectorField, so a disabled model costs no memory.
//
//  The set is the one home of every per-particle value that outlives a step: the solver re-sorts
//  the particles every few steps (reorder(), controlDict reorderInterval), and reorder() permutes
//  each field it holds, optional ones included, without a list to keep up to date. A model or a
//  function object that kept per-particle values or particle indices elsewhere from one step to
//  the next would find them scrambled; arrays outside the set are work arrays, rebuilt before
//  each use (docs/design-notes.md, "Particle order").
template <int Dim>
class ParticleSet {
public:
    static constexpr int dim = Dim;
    using VectorType = Vector<Dim>;

    std::size_t size() const { return x_.size(); }
    bool empty() const { return x_.empty(); }

    //- Changes whenever particle indices are renumbered (reorder, keep) and differs between sets:
    //  equal versions and sizes mean particle i is the same particle (appending keeps it).
    std::uint64_t layoutVersion() const { return layout_; }

    //- Append one particle; optional fields get their fill value.
    void add(ParticleKind kind, const VectorType& position,
             const VectorType& velocity = VectorType::Zero(), double pressure = 0.0) {
        x_.push_back(position);
        u_.push_back(velocity);
        p_.push_back(pressure);
        n_.push_back(0.0);
        kind_.push_back(kind);
        for (auto& [name, field] : scalarFields_) {
            field.values.push_back(field.fill);
        }
        for (auto& [name, field] : vectorFields_) {
            field.values.push_back(field.fill);
        }
    }

    void reserve(std::size_t n) {
        x_.reserve(n);
        u_.reserve(n);
        p_.reserve(n);
        n_.reserve(n);
        kind_.reserve(n);
    }

    std::vector<VectorType>& positions() { return x_; }
    const std::vector<VectorType>& positions() const { return x_; }
    std::vector<VectorType>& velocities() { return u_; }
    const std::vector<VectorType>& velocities() const { return u_; }
    std::vector<double>& pressure() { return p_; }
    const std::vector<double>& pressure() const { return p_; }
    std::vector<double>& numberDensity() { return n_; }
    const std::vector<double>& numberDensity() const { return n_; }
    std::vector<ParticleKind>& kinds() { return kind_; }
    const std::vector<ParticleKind>& kinds() const { return kind_; }

    std::size_t count(ParticleKind kind) const {
        std::size_t c = 0;
        for (auto k : kind_) {
            c += (k == kind);
        }
        return c;
    }

    // ---- optional fields -------------------------------------------------------------------

    //- Allocate a named scalar field (or return the existing one).
    std::vector<double>& addScalarField(const std::string& name, double fill = 0.0) {
        auto [it, inserted] = scalarFields_.try_emplace(name);
        if (inserted) {
            it->second.fill = fill;
            it->second.values.assign(size(), fill);
        }
        return it->second.values;
    }
    std::vector<VectorType>& addVectorField(const std::string& name,
                                            const VectorType& fill = VectorType::Zero()) {
        auto [it, inserted] = vectorFields_.try_emplace(name);
        if (inserted) {
            it->second.fill = fill;
            it->second.values.assign(size(), fill);
        }
        return it->second.values;
    }
    bool hasScalarField(const std::string& name) const { return scalarFields_.contains(name); }
    bool hasVectorField(const std::string& name) const { return vectorFields_.contains(name); }

    std::vector<double>& scalarField(const std::string& name) {
        return findField(scalarFields_, name).values;
    }
    const std::vector<double>& scalarField(const std::string& name) const {
        return findField(scalarFields_, name).values;
    }
    std::vector<VectorType>& vectorField(const std::string& name) {
        return findField(vectorFields_, name).values;
    }
    const std::vector<VectorType>& vectorField(const std::string& name) const {
        return findField(vectorFields_, name).values;
    }
    void removeScalarField(const std::string& name) { scalarFields_.erase(name); }
    void removeVectorField(const std::string& name) { vectorFields_.erase(name); }

    //- Names of the optional fields, sorted (deterministic output order).
    std::vector<std::string> scalarFieldNames() const { return keysOf(scalarFields_); }
    std::vector<std::string> vectorFieldNames() const { return keysOf(vectorFields_); }

    //- Permute every field: new[i] = old[order[i]]. order must be a permutation of 0..size-1
    //  (used to keep particles sorted by cell for memory locality).
    void reorder(std::span<const Index> order) {
        if (order.size() != size()) {
            throw Error(fmt::format("ParticleSet::reorder: permutation of size {} for {} particles",
                                    order.size(), size()));
        }
        gather(order);
    }

    //- Keep only the particles kept[0], kept[1], ... in that order (increasing indices), every
    //  field with them: the others leave the set (fluid that left the domain, controlDict
    //  blowUp.outsideDomain: remove).
    void keep(std::span<const Index> kept) {
        for (std::size_t k = 0; k < kept.size(); ++k) {
            if (kept[k] < 0 || static_cast<std::size_t>(kept[k]) >= size() ||
                (k > 0 && kept[k] <= kept[k - 1])) {
                throw Error(fmt::format("ParticleSet::keep: index {} at {} is not an increasing "
                                        "index of the {} particles",
                                        kept[k], k, size()));
            }
        }
        gather(kept);
    }

private:
    template <class T>
    struct Field {
        std::vector<T> values;
        T fill{};
    };

    template <class Map>
    static auto& findField(Map& fields, const std::string& name) {
        auto it = fields.find(name);
        if (it == fields.end()) {
            throw Error(fmt::format("particle field '{}' was never allocated (no enabled model "
                                    "asked for it)",
                                    name));
        }
        return it->second;
    }

    template <class Map>
    static std::vector<std::string> keysOf(const Map& fields) {
        std::vector<std::string> names;
        for (const auto& [name, field] : fields) {
            names.push_back(name);
        }
        return names;
    }

    //- Every field: new[i] = old[order[i]], i < order.size().
    void gather(std::span<const Index> order) {
        layout_ = nextLayout();
        permute(x_, order);
        permute(u_, order);
        permute(p_, order);
        permute(n_, order);
        permute(kind_, order);
        for (auto& [name, field] : scalarFields_) {
            permute(field.values, order);
        }
        for (auto& [name, field] : vectorFields_) {
            permute(field.values, order);
        }
    }

    template <class T>
    static void permute(std::vector<T>& values, std::span<const Index> order) {
        std::vector<T> out;
        out.reserve(order.size());
        for (Index k : order) {
            out.push_back(values[static_cast<std::size_t>(k)]);
        }
        values.swap(out);
    }

    static std::uint64_t nextLayout() {
        static std::atomic<std::uint64_t> counter{0};
        return ++counter;
    }

    std::uint64_t layout_ = nextLayout();
    std::vector<VectorType> x_;
    std::vector<VectorType> u_;
    std::vector<double> p_;
    std::vector<double> n_;
    std::vector<ParticleKind> kind_;
    std::map<std::string, Field<double>> scalarFields_;
    std::map<std::string, Field<VectorType>> vectorFields_;
};

} // namespace mps
