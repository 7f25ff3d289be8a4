#include "pressure/PressureEquation.hpp"

#include "core/Error.hpp"
#include "core/Log.hpp"
#include "core/Parallel.hpp"
#include "core/StageClock.hpp"
#include "operators/ReferenceDensity.hpp"

#include <algorithm>
#include <array>
#include <fmt/core.h>
#include <string>

namespace mps {

namespace {

const std::array<std::string, 2> dummyRules{"nearestWall", "hydrostatic"};

template <int Dim>
typename DummyPressure<Dim>::Rule readDummyRule(const Dictionary& dict) {
    const std::string rule = dict.getChoiceOrDefault("dummyPressure", dummyRules, "nearestWall");
    return rule == "hydrostatic" ? DummyPressure<Dim>::Rule::hydrostatic
                                 : DummyPressure<Dim>::Rule::nearestWall;
}

} // namespace

template <int Dim>
PressureEquation<Dim>::PressureEquation(const Dictionary& pressureDict,
                                        const Discretisation<Dim>& discretisation,
                                        const GradientScheme<Dim>& gradient,
                                        const TransportProperties<Dim>& transport,
                                        const FreeSurfaceCriterion<Dim>& freeSurface,
                                        std::unique_ptr<LinearSolver> solver)
    : discretisation_(discretisation), freeSurface_(freeSurface),
      source_(PressureSource<Dim>::New(pressureDict)),
      compressibility_(pressureDict.getOrDefault("compressibility", 0.0, Range::nonNegative())),
      enclosedCompressibility_(
          pressureDict.getOrDefault("enclosedCompressibility", 0.45e-9, Range::positive())),
      clampNegative_(pressureDict.getOrDefault("clampNegative", false)),
      dummy_(readDummyRule<Dim>(pressureDict), transport.rho, transport.g) {
    solver_ = solver ? std::move(solver) : LinearSolver::New(pressureDict.subDict("solver"));
    projection_ = Projection<Dim>::New(pressureDict, {discretisation, gradient, transport.rho});
    if (!projection_->solvesTheLaplacian() && compressibility_ > 0.0) {
        // the shift sits in the Laplacian's diagonal, which another projection's matrix weighs
        // otherwise (the variational one by mu / (1 + mu)): it would be changed silently
        pressureDict.failPair(
            "projection", "compressibility",
            fmt::format("projection: {} takes no compressibility (use 0)", projection_->name()));
    }
    if (!projection_->solvesTheLaplacian() && freeSurface.name() == "none") {
        // the variational matrix has no enclosed-cluster treatment (docs/numerics-pressure.md):
        // without a Dirichlet particle it is singular
        pressureDict.fail("projection",
                          fmt::format("projection: {} needs a free surface, and system/"
                                      "mpsSchemes.yaml sets freeSurface: none; use projection: "
                                      "standard",
                                      projection_->name()));
    }
    pressureDict.checkUnknownKeys();

    const auto& d = discretisation;
    // eq (8): a = 2d/(lambda0 n0_lap), divided by rho for -(1/rho) <lap P>
    laplacianCoefficient_ = 2.0 * Dim / (d.laplacian().lambda * d.laplacian().n0 * transport.rho);
}

template <int Dim>
typename PressureEquation<Dim>::Result
PressureEquation<Dim>::solve(ParticleSet<Dim>& set, const Neighbourhood<Dim>& pairs, double dt,
                             std::span<const double> nPrevious, std::span<std::uint8_t> surface) {
    const auto& list = pairs.list();
    const std::size_t n = set.size();
    if (list.size() != n || surface.size() != n) {
        throw Error(fmt::format("pressure equation: {} particles, a neighbour list of {} rows "
                                "and {} surface flags",
                                n, list.size(), surface.size()));
    }
    if (!(dt > 0.0)) {
        throw Error(fmt::format("pressure equation: time step {} must be positive", dt));
    }
    if (needsPreviousNumberDensity() && nPrevious.size() != n) {
        throw Error(fmt::format("pressure equation: source {} needs the number density at the "
                                "start of the step ({} values for {} particles)",
                                source_->name(), nPrevious.size(), n));
    }
    Result result;
    StageClock clock;

    freeSurface_.mark(set, pairs, surface);
    result.surfaceParticles = static_cast<std::size_t>(
        std::count_if(surface.begin(), surface.end(), [](std::uint8_t s) { return s != 0; }));

    b_.resize(n);
    source_->compute({set, pairs, nPrevious, dt}, b_);

    matrix_.assemble(set.kinds(), surface, pairs, laplacianCoefficient_,
                     compressibility_ / (dt * dt));
    const std::size_t m = matrix_.unknowns();
    result.unknowns = m;
    const auto particleOf = matrix_.particleOf();
    const auto& p = set.pressure();
    rhs_.resize(static_cast<Eigen::Index>(m));
    x_.resize(static_cast<Eigen::Index>(m));
    parallelFor(m, [&](std::size_t k) {
        const auto i = static_cast<std::size_t>(particleOf[k]);
        rhs_[static_cast<Eigen::Index>(k)] = b_[i];
        x_[static_cast<Eigen::Index>(k)] = p[i]; // warm start from the previous pressure
    });

    if (projection_->solvesTheLaplacian() && compressibility_ == 0.0 && m > 0) {
        result.singularClusters = treatEnclosedClusters(dt);
    }
    system_ = &projection_->system(set, pairs, matrix_, rhs_);

    result.assemblySeconds = clock.lap();
    if (m > 0) {
        solver_->identifyUnknowns({particleOf, set.layoutVersion(), n});
        result.performance = solver_->solve(solvedMatrix(), rhs_, x_);
    } else {
        result.performance.solver = "none (no unknowns)";
        result.performance.converged = true;
    }

    result.solveSeconds = clock.lap();

    auto& pressure = set.pressure();
    const auto unknownOf = matrix_.unknownOf();
    const auto& kinds = set.kinds();
    parallelFor(n, [&](std::size_t i) {
        if (kinds[i] == ParticleKind::dummy) {
            return;
        }
        const Index k = unknownOf[i];
        double value = k >= 0 ? x_[k] : 0.0; // free surface: Dirichlet p = 0
        if (clampNegative_) {
            value = std::max(value, 0.0);
        }
        pressure[i] = value;
    });
    dummy_.apply(set.positions(), kinds, surface, list, pressure);

    if (result.singularClusters != loggedClusters_) {
        Log::info("pressure: {} enclosed cluster(s) of unknowns without a free-surface particle "
                  "({} unknowns): mean source removed, regularised with "
                  "enclosedCompressibility {} 1/Pa",
                  result.singularClusters, clusters_.members(), enclosedCompressibility_);
        loggedClusters_ = result.singularClusters;
    }
    return result;
}

template <int Dim>
std::size_t PressureEquation<Dim>::treatEnclosedClusters(double dt) {
    const std::size_t count = clusters_.find(matrix_.matrix(), matrix_.touchesSurface());
    if (count == 0) {
        return 0;
    }
    const auto clusterOf = clusters_.clusterOf();
    clusterSum_.assign(count, 0.0);
    clusterSize_.assign(count, 0);
    for (std::size_t k = 0; k < clusterOf.size(); ++k) {
        if (clusterOf[k] >= 0) {
            clusterSum_[static_cast<std::size_t>(clusterOf[k])] +=
                rhs_[static_cast<Eigen::Index>(k)];
            ++clusterSize_[static_cast<std::size_t>(clusterOf[k])];
        }
    }
    // The cluster's rows sum to zero, so only a source with zero cluster sum is solvable: remove
    // the mean (a uniform compression no pressure gradient inside a closed cluster can undo),
    // then add eps (P_k - P_k^previous), eps = alpha/dt^2, which makes the block positive
    // definite and, summed over the cluster, keeps its mean pressure at the previous mean.
    const double eps = enclosedCompressibility_ / (dt * dt);
    for (std::size_t k = 0; k < clusterOf.size(); ++k) {
        const Index c = clusterOf[k];
        if (c < 0) {
            continue;
        }
        const auto row = static_cast<Eigen::Index>(k);
        const auto cu = static_cast<std::size_t>(c);
        rhs_[row] += -clusterSum_[cu] / static_cast<double>(clusterSize_[cu]) + eps * x_[row];
        matrix_.addToDiagonal(static_cast<Index>(k), eps);
    }
    return count;
}

template class PressureEquation<2>;
template class PressureEquation<3>;

} // namespace mps
