#include "OperatorTestPairs.hpp"
#include "case/MpsSchemes.hpp"
#include "core/Dictionary.hpp"
#include "core/Error.hpp"
#include "kernels/BelytschkoQuarticKernel.hpp"
#include "kernels/CubicSplineKernel.hpp"
#include "kernels/GaussianKernel.hpp"
#include "kernels/HigherOrderLaplacianWeight.hpp"
#include "kernels/KoshizukaOkaKernel.hpp"
#include "kernels/QuarticSplineKernel.hpp"
#include "kernels/RationalKernel.hpp"
#include "neighbourSearch/NeighbourList.hpp"
#include "operators/Gradient.hpp"
#include "operators/Laplacian.hpp"
#include "operators/NumberDensity.hpp"
#include "operators/ReferenceDensity.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <gtest/gtest.h>
#include <memory>
#include <random>
#include <string>
#include <vector>

using namespace mps;

namespace {

constexpr double l0 = 0.016; // the paper's dr

std::vector<std::shared_ptr<const Kernel>> allKernels() {
    return {std::make_shared<GaussianKernel>(),          std::make_shared<QuarticSplineKernel>(),
            std::make_shared<BelytschkoQuarticKernel>(), std::make_shared<KoshizukaOkaKernel>(),
            std::make_shared<RationalKernel>(),          std::make_shared<CubicSplineKernel>()};
}

//- A block of count[0] x count[1] (x count[2]) lattice sites, x fastest, and its neighbour list
//  built by brute force (every pair tested, rows in increasing index order).
template <int Dim>
struct Lattice {
    std::array<int, Dim> count;
    std::vector<Vector<Dim>> x;
    NeighbourList list;

    std::size_t index(const std::array<int, Dim>& site) const {
        std::size_t i = 0;
        for (int d = Dim - 1; d >= 0; --d) {
            i = i * count[d] + site[d];
        }
        return i;
    }
    std::array<int, Dim> site(std::size_t i) const {
        std::array<int, Dim> s;
        for (int d = 0; d < Dim; ++d) {
            s[d] = static_cast<int>(i % count[d]);
            i /= count[d];
        }
        return s;
    }
    //- At least `depth` sites from every edge.
    bool interior(std::size_t i, int depth) const {
        const auto s = site(i);
        for (int d = 0; d < Dim; ++d) {
            if (s[d] < depth || s[d] > count[d] - 1 - depth) {
                return false;
            }
        }
        return true;
    }
};

//- Sites at origin + l0 * k; jitter > 0 displaces each by up to jitter * l0 per component.
template <int Dim>
Lattice<Dim> makeLattice(std::array<int, Dim> count, double radius, double jitter = 0.0) {
    Lattice<Dim> lattice;
    lattice.count = count;
    std::size_t n = 1;
    for (int c : count) {
        n *= c;
    }
    std::mt19937 rng(12345);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
        const auto s = lattice.site(i);
        Vector<Dim> p;
        for (int d = 0; d < Dim; ++d) {
            // Off-origin coordinates, so fields like x^2 are not symmetric about the particle.
            p[d] = 0.31 + 0.17 * d + l0 * s[d] + jitter * l0 * uniform(rng);
        }
        lattice.x.push_back(p);
    }
    lattice.list = test::bruteForceList<Dim>(lattice.x, radius);
    return lattice;
}

template <int Dim>
std::vector<double> field(const std::vector<Vector<Dim>>& x, double (*f)(const Vector<Dim>&)) {
    std::vector<double> values;
    for (const auto& p : x) {
        values.push_back(f(p));
    }
    return values;
}

} // namespace

// ---- number density, eq (3) ---------------------------------------------------------------------

TEST(NumberDensity, InteriorParticleHasN0) {
    const double re = 2.1 * l0;
    // List built for a larger radius, as in a run (Laplacian radius), so the r < re filter is used.
    const auto lattice = makeLattice<2>({13, 13}, 3.1 * l0);
    for (const auto& kernel : allKernels()) {
        std::vector<double> n(lattice.x.size());
        numberDensity(test::TestPairs<2>(lattice.list, *kernel, re, l0).pairs, n);
        const double n0 = referenceDensity<2>(*kernel, re, l0).n0;
        for (std::size_t i = 0; i < n.size(); ++i) {
            if (lattice.interior(i, 3)) {
                // Same terms as the lattice sum; distances carry a rounding of the positions.
                EXPECT_NEAR(n[i], n0, 1e-12 * n0) << kernel->name() << " particle " << i;
            }
        }
    }
    const auto cube = makeLattice<3>({7, 7, 7}, 2.1 * l0);
    std::vector<double> n(cube.x.size());
    const RationalKernel kf5;
    numberDensity(test::TestPairs<3>(cube.list, kf5, re, l0).pairs, n);
    const double n0 = referenceDensity<3>(kf5, re, l0).n0;
    EXPECT_NEAR(n[cube.index({3, 3, 3})], n0, 1e-12 * n0);
}

TEST(NumberDensity, FreeSurfaceRowsOfAHalfPlane) {
    // 15 columns x 8 rows, top row j = 7. At re = 2.1 l0:
    // - top row: the upper half of the stencil is missing, n = (n0 + w(l0)*2 + w(2 l0)*2) / 2,
    //   below the free-surface threshold 0.97 n0 for every kernel;
    // - second row: only the site 2 l0 above is missing (sqrt(5) l0 > 2.1 l0), n = n0 - w(2 l0),
    //   above the threshold, so beta = 0.97 flags the top row only.
    const double re = 2.1 * l0;
    const auto lattice = makeLattice<2>({15, 8}, re);
    for (const auto& kernel : allKernels()) {
        std::vector<double> n(lattice.x.size());
        numberDensity(test::TestPairs<2>(lattice.list, *kernel, re, l0).pairs, n);
        const double n0 = referenceDensity<2>(*kernel, re, l0).n0;
        const double w1 = kernel->weight(l0, re);
        const double w2 = kernel->weight(2.0 * l0, re);
        const double top = n[lattice.index({7, 7})];
        const double second = n[lattice.index({7, 6})];
        EXPECT_NEAR(top, 0.5 * (n0 + 2.0 * w1 + 2.0 * w2), 1e-12 * n0) << kernel->name();
        EXPECT_LT(top, 0.97 * n0) << kernel->name();
        EXPECT_NEAR(second, n0 - w2, 1e-12 * n0) << kernel->name();
        EXPECT_GT(second, 0.97 * n0) << kernel->name();
    }
}

TEST(NumberDensity, RejectsShortListAndWrongSize) {
    const auto lattice = makeLattice<2>({5, 5}, 2.0 * l0);
    const RationalKernel kf5;
    std::vector<double> n(lattice.x.size());
    EXPECT_THROW(numberDensity(test::TestPairs<2>(lattice.list, kf5, 2.1 * l0, l0).pairs, n),
                 Error);
    std::vector<double> shortField(3);
    EXPECT_THROW(
        numberDensity(test::TestPairs<2>(lattice.list, kf5, 2.0 * l0, l0).pairs, shortField),
        Error);
}

// ---- Laplacian, eq (8)
// ---------------------------------------------------------------------------

TEST(Laplacian, QuadraticFieldsExactOnLattice) {
    // Why exact (not just second-order accurate): for phi = |x|^2,
    //   phi_j - phi_i = 2 x_i . r_ij + |r_ij|^2,
    // the first term sums to zero over a point-symmetric stencil, and the second sums to
    // sum w r^2 = lambda n0 by the very definition of lambda (eq 5) on the same lattice, so
    // (2d/(lambda n0)) lambda n0 = 2d. For phi = x^2 the x <-> y symmetry of the square lattice
    // gives sum w r_x^2 = lambda n0 / d, hence 2; xy gives sum w r_x r_y = 0. Only rounding is
    // left: phi ~ 0.5 is differenced to ~1e-2 and divided by lambda n0 ~ l0^2 = 2.6e-4, so
    // absolute errors are ~1e-16 * 0.5 / l0^2 * sqrt(terms) ~ 1e-12 (observed 1.3e-12);
    // 1e-10 leaves margin and is still far below any real defect.
    // The printed sign of eq (8), (phi_i - phi_j), would give -4 here.
    const double re = 3.1 * l0;
    const auto lattice = makeLattice<2>({15, 15}, re);
    const auto r2 = field<2>(lattice.x, [](const Vector<2>& p) { return p.squaredNorm(); });
    const auto x2 = field<2>(lattice.x, [](const Vector<2>& p) { return p.x() * p.x(); });
    std::vector<Vector<2>> u;
    for (const auto& p : lattice.x) {
        u.emplace_back(p.squaredNorm(), p.x() * p.y());
    }
    for (const auto& kernel : allKernels()) {
        std::vector<double> lapR2(r2.size()), lapX2(r2.size());
        std::vector<Vector<2>> lapU(u.size());
        laplacian<2>(test::TestPairs<2>(lattice.list, *kernel, re, l0).pairs, r2, lapR2);
        laplacian<2>(test::TestPairs<2>(lattice.list, *kernel, re, l0).pairs, x2, lapX2);
        laplacian<2>(test::TestPairs<2>(lattice.list, *kernel, re, l0).pairs, u, lapU);
        int checked = 0;
        for (std::size_t i = 0; i < r2.size(); ++i) {
            if (!lattice.interior(i, 4)) {
                continue;
            }
            ++checked;
            EXPECT_NEAR(lapR2[i], 4.0, 1e-10) << kernel->name() << " particle " << i;
            EXPECT_NEAR(lapX2[i], 2.0, 1e-10) << kernel->name() << " particle " << i;
            EXPECT_NEAR(lapU[i].x(), 4.0, 1e-10) << kernel->name() << " particle " << i;
            EXPECT_NEAR(lapU[i].y(), 0.0, 1e-10) << kernel->name() << " particle " << i;
        }
        EXPECT_EQ(checked, 49);
    }
}

TEST(Laplacian, QuadraticFieldExactIn3D) {
    const double re = 3.1 * l0;
    const auto cube = makeLattice<3>({9, 9, 9}, re);
    const auto r2 = field<3>(cube.x, [](const Vector<3>& p) { return p.squaredNorm(); });
    const RationalKernel kf5;
    std::vector<double> lap(r2.size());
    laplacian<3>(test::TestPairs<3>(cube.list, kf5, re, l0).pairs, r2, lap);
    EXPECT_NEAR(lap[cube.index({4, 4, 4})], 6.0, 1e-10); // 2d, d = 3; tolerance as in 2D
}

TEST(Laplacian, HigherOrderWeightIsThreeReOverRCubedAndExactForQuadraticsOnTheLattice) {
    // Khayyer & Gotoh 2010's pair weight for KF5 in 2D, w'' - w'/r = 3 re / r^3, clamped as KF5.
    const double re = 3.1 * l0;
    const HigherOrderLaplacianWeight hl(RationalKernel::defaultMinDistanceRatio);
    EXPECT_DOUBLE_EQ(hl.weight(l0, re), 3.0 * re / (l0 * l0 * l0));
    EXPECT_DOUBLE_EQ(hl.weight(1e-9 * l0, re), hl.weight(0.01 * re, re)); // the clamp
    EXPECT_EQ(hl.weight(re, re), 0.0);
    const double h = 1e-6 * l0;
    EXPECT_NEAR(hl.derivative(l0, re), (hl.weight(l0 + h, re) - hl.weight(l0 - h, re)) / (2 * h),
                1e-6 * std::abs(hl.derivative(l0, re)));
    // With its own lattice n0 and lambda, the sum is exact for |x|^2 and x^2 on the lattice (the
    // argument of the test above, with K for w), and at 3.1 l0 it weighs the nearest pairs more:
    // a smaller lambda than KF5's.
    const RationalKernel kf5;
    const auto lattice = makeLattice<2>({15, 15}, re);
    const auto r2 = field<2>(lattice.x, [](const Vector<2>& p) { return p.squaredNorm(); });
    const auto x2 = field<2>(lattice.x, [](const Vector<2>& p) { return p.x() * p.x(); });
    const auto x1 = field<2>(lattice.x, [](const Vector<2>& p) { return 3.0 * p.x() - p.y(); });
    const test::TestPairs<2> withHL(lattice.list, kf5, re, l0, mps::Lattice::square, &hl);
    const test::TestPairs<2> standard(lattice.list, kf5, re, l0);
    EXPECT_LT(withHL.discretisation.laplacian().lambda, standard.discretisation.laplacian().lambda);
    EXPECT_EQ(withHL.discretisation.numberDensity().n0, standard.discretisation.numberDensity().n0);
    std::vector<double> lapR2(r2.size()), lapX2(r2.size()), lapX1(r2.size());
    laplacian<2>(withHL.pairs, r2, lapR2);
    laplacian<2>(withHL.pairs, x2, lapX2);
    laplacian<2>(withHL.pairs, x1, lapX1);
    int checked = 0;
    for (std::size_t i = 0; i < r2.size(); ++i) {
        if (lattice.interior(i, 4)) {
            ++checked;
            EXPECT_NEAR(lapR2[i], 4.0, 1e-9) << "particle " << i;
            EXPECT_NEAR(lapX2[i], 2.0, 1e-9) << "particle " << i;
            EXPECT_NEAR(lapX1[i], 0.0, 1e-9) << "particle " << i;
        }
    }
    EXPECT_EQ(checked, 49);
    // On a jittered set the two Laplacians differ: HL is a different operator, not a rescaling.
    const auto jittered = makeLattice<2>({15, 15}, re, 0.1);
    const auto r2j = field<2>(jittered.x, [](const Vector<2>& p) { return p.squaredNorm(); });
    const test::TestPairs<2> hlJ(jittered.list, kf5, re, l0, mps::Lattice::square, &hl);
    const test::TestPairs<2> stJ(jittered.list, kf5, re, l0);
    std::vector<double> a(r2j.size()), b(r2j.size());
    laplacian<2>(hlJ.pairs, r2j, a);
    laplacian<2>(stJ.pairs, r2j, b);
    const std::size_t centre = jittered.index({7, 7});
    EXPECT_GT(std::abs(a[centre] - b[centre]), 1e-3);
}

TEST(Laplacian, RejectsShortList) {
    const auto lattice = makeLattice<2>({5, 5}, 2.1 * l0);
    const RationalKernel kf5;
    std::vector<double> phi(lattice.x.size()), out(lattice.x.size());
    EXPECT_THROW(laplacian<2>(test::TestPairs<2>(lattice.list, kf5, 3.1 * l0, l0).pairs, phi, out),
                 Error);
}

// ---- gradients, eqs (6), (7) and Koshizuka, Nobe & Oka 1998
// --------------------------------------

namespace {

enum class Scheme { standard, minimumPressure, cmps };

const char* schemeName(Scheme s) {
    return s == Scheme::standard ? "standard" : s == Scheme::cmps ? "CMPS" : "minimumPressure";
}

template <int Dim>
std::unique_ptr<GradientScheme<Dim>> makeScheme(Scheme s) {
    return GradientScheme<Dim>::Registry::instance().create(schemeName(s));
}

template <int Dim>
std::vector<Vector<Dim>> applyScheme(Scheme s, const Lattice<Dim>& lattice, const Kernel& kernel,
                                     double re, double n0, const std::vector<double>& phi,
                                     const std::vector<std::uint8_t>& participates) {
    std::vector<Vector<Dim>> grad(phi.size(), Vector<Dim>::Constant(-1.0));
    const test::TestPairs<Dim> pairs(lattice.list, kernel, re, l0);
    EXPECT_DOUBLE_EQ(pairs.discretisation.gradient().n0, n0); // the brute force's
    makeScheme<Dim>(s)->apply(lattice.x, pairs.pairs, phi, participates, grad);
    return grad;
}

//- Independent O(N^2) evaluation from the positions alone (no neighbour list).
template <int Dim>
std::vector<Vector<Dim>> bruteForceGradient(Scheme s, const std::vector<Vector<Dim>>& x,
                                            const Kernel& kernel, double re, double n0,
                                            const std::vector<double>& phi,
                                            const std::vector<std::uint8_t>& participates) {
    const std::size_t n = x.size();
    std::vector<double> phiMin(phi);
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = 0; j < n; ++j) {
            if (participates[j] && (x[j] - x[i]).norm() < re) {
                phiMin[i] = std::min(phiMin[i], phi[j]);
            }
        }
    }
    std::vector<Vector<Dim>> grad(n, Vector<Dim>::Zero());
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = 0; j < n; ++j) {
            const Vector<Dim> rij = x[j] - x[i];
            const double r = rij.norm();
            if (!participates[i] || !participates[j] || j == i || r >= re) {
                continue;
            }
            double c = phi[j] - phi[i];
            if (s == Scheme::minimumPressure) {
                c = phi[j] - phiMin[i];
            } else if (s == Scheme::cmps) {
                c = phi[i] + phi[j] - phiMin[i] - phiMin[j];
            }
            grad[i] += (Dim / n0) * c * kernel.weight(r, re) / (r * r) * rij;
        }
    }
    return grad;
}

double linear2(const Vector<2>& p) {
    return 3.0 + 2.0 * p.x() - 5.0 * p.y();
}
double linear3(const Vector<3>& p) {
    return 3.0 + 2.0 * p.x() - 5.0 * p.y() + 0.5 * p.z();
}

} // namespace

TEST(Gradient, StandardAndMinimumPressureExactForLinearField) {
    // eq (6) on a full lattice stencil: (d/n0) sum w (b . r) r / r^2 = (d/n0) [sum w r^ r^] b, and
    // sum w r^ r^ = (n0/d) I by the lattice's reflection and x <-> y symmetry: exact.
    // minimumPressure differs by -(d/n0) phiMin_i sum w r / r^2, which vanishes on a
    // point-symmetric stencil, so it is exact there too.
    // Rounding: phi ~ 3 is differenced to ~0.1 and positions ~0.5 to ~l0, each with relative
    // error ~1e-16 * 30; errors ~1e-14 of |b| = 5 (observed 2e-14), so 1e-12 has margin.
    const double re = 2.1 * l0;
    const auto lattice = makeLattice<2>({11, 11}, 3.1 * l0);
    const auto phi = field<2>(lattice.x, linear2);
    const std::vector<std::uint8_t> all(phi.size(), 1);
    for (const auto& kernel : allKernels()) {
        const double n0 = referenceDensity<2>(*kernel, re, l0).n0;
        for (Scheme s : {Scheme::standard, Scheme::minimumPressure}) {
            const auto grad = applyScheme<2>(s, lattice, *kernel, re, n0, phi, all);
            for (std::size_t i = 0; i < phi.size(); ++i) {
                if (lattice.interior(i, 3)) {
                    EXPECT_NEAR(grad[i].x(), 2.0, 1e-12) << kernel->name() << schemeName(s) << i;
                    EXPECT_NEAR(grad[i].y(), -5.0, 1e-12) << kernel->name() << schemeName(s) << i;
                }
            }
        }
    }
    const auto cube = makeLattice<3>({7, 7, 7}, re);
    const auto phi3 = field<3>(cube.x, linear3);
    const RationalKernel kf5;
    const double n03 = referenceDensity<3>(kf5, re, l0).n0;
    const auto grad3 = applyScheme<3>(Scheme::standard, cube, kf5, re, n03, phi3,
                                      std::vector<std::uint8_t>(phi3.size(), 1));
    EXPECT_LT((grad3[cube.index({3, 3, 3})] - Vector<3>(2.0, -5.0, 0.5)).norm(), 1e-12);
}

TEST(Gradient, CmpsOfLinearFieldVanishesOnLattice) {
    // CMPS is not consistent. For phi = b.x, phiMin_k = phi_k - c with the same c for every
    // particle whose stencil is complete, so c_ij = 2c: a constant coefficient, whose sum
    // against w r / r^2 vanishes on a point-symmetric stencil. The result is exactly zero
    // where i and all its neighbours have complete stencils (depth 2 * 3 sites). Nearer the
    // edge it is not. Rounding: terms of size ~|b| cancel pairwise (observed 1.5e-13), 1e-11.
    const double re = 2.1 * l0;
    const auto lattice = makeLattice<2>({15, 15}, re);
    const auto phi = field<2>(lattice.x, linear2);
    const std::vector<std::uint8_t> all(phi.size(), 1);
    for (const auto& kernel : allKernels()) {
        const double n0 = referenceDensity<2>(*kernel, re, l0).n0;
        const auto grad = applyScheme<2>(Scheme::cmps, lattice, *kernel, re, n0, phi, all);
        for (std::size_t i = 0; i < phi.size(); ++i) {
            if (lattice.interior(i, 6)) {
                EXPECT_LT(grad[i].norm(), 1e-11) << kernel->name() << " particle " << i;
            }
        }
        // At the edge the stencil is one-sided and the gradient is far from zero.
        EXPECT_GT(grad[lattice.index({7, 0})].norm(), 1.0) << kernel->name();
    }
}

TEST(Gradient, CmpsConservesMomentum) {
    // c_ij = c_ji and the pair term is along r_ij, so pair terms cancel in sum_i grad_i (linear
    // momentum) and in sum_i x_i x grad_i (angular momentum), for any field and any particle
    // arrangement, as long as both particles of a pair participate. Jittered lattice, random
    // field, bottom two rows as dummies. Tolerance: rounding of the sum of N terms of size
    // max|grad|. eq (6) has no such property: its sum is checked to be far from zero.
    const double re = 2.1 * l0;
    const auto lattice = makeLattice<2>({10, 10}, re, 0.2);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> uniform(0.0, 1000.0);
    std::vector<double> phi(lattice.x.size());
    std::vector<std::uint8_t> participates(phi.size(), 1);
    for (std::size_t i = 0; i < phi.size(); ++i) {
        phi[i] = uniform(rng);
        participates[i] = lattice.site(i)[1] >= 2 ? 1 : 0;
    }
    for (const auto& kernel : allKernels()) {
        const double n0 = referenceDensity<2>(*kernel, re, l0).n0;
        for (Scheme s : {Scheme::cmps, Scheme::standard}) {
            const auto grad = applyScheme<2>(s, lattice, *kernel, re, n0, phi, participates);
            Vector<2> force = Vector<2>::Zero();
            double torque = 0.0;
            double scale = 0.0;
            for (std::size_t i = 0; i < phi.size(); ++i) {
                force += grad[i];
                torque += lattice.x[i].x() * grad[i].y() - lattice.x[i].y() * grad[i].x();
                scale += grad[i].norm();
            }
            if (s == Scheme::cmps) {
                EXPECT_LT(force.norm(), 1e-13 * scale) << kernel->name();
                EXPECT_LT(std::abs(torque), 1e-13 * scale) << kernel->name();
            } else {
                EXPECT_GT(force.norm(), 1e-3 * scale) << kernel->name();
            }
        }
    }
}

TEST(Gradient, AllSchemesMatchBruteForceWithDummies) {
    // Jittered lattice, list for a larger radius, dummies in the bottom two rows: checks the
    // r < re filter, the exclusion of dummies from sums and minima, and zero for dummies.
    // Same terms in the same order up to the neighbour-list distance rounding: 1e-12 relative.
    const double re = 2.1 * l0;
    const auto lattice = makeLattice<2>({9, 9}, 3.1 * l0, 0.25);
    std::vector<double> phi(lattice.x.size());
    std::vector<std::uint8_t> participates(phi.size());
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> uniform(-50.0, 50.0);
    for (std::size_t i = 0; i < phi.size(); ++i) {
        phi[i] = uniform(rng);
        participates[i] = lattice.site(i)[1] >= 2 ? 1 : 0;
    }
    for (const auto& kernel : allKernels()) {
        const double n0 = referenceDensity<2>(*kernel, re, l0).n0;
        for (Scheme s : {Scheme::standard, Scheme::minimumPressure, Scheme::cmps}) {
            const auto grad = applyScheme<2>(s, lattice, *kernel, re, n0, phi, participates);
            const auto oracle =
                bruteForceGradient<2>(s, lattice.x, *kernel, re, n0, phi, participates);
            for (std::size_t i = 0; i < phi.size(); ++i) {
                if (!participates[i]) {
                    EXPECT_EQ(grad[i], Vector<2>::Zero()) << kernel->name() << schemeName(s);
                    continue;
                }
                EXPECT_LT((grad[i] - oracle[i]).norm(), 1e-12 * (1.0 + oracle[i].norm()))
                    << kernel->name() << " " << schemeName(s) << " particle " << i;
            }
        }
    }
}

TEST(Gradient, MinimumBasedSchemesNeverAttract) {
    // With c_ij >= 0 every pair term points from i to j, so -grad (the pressure force) never
    // pulls i towards a neighbour. Two particles at p = 100 and 300, pair term factor
    // (d/n0) w(l0) / l0:
    // - eq (6): c_01 = 200 pushes 0 away, c_10 = -200 pulls 1 towards 0;
    // - minimumPressure: c_01 = 300 - 100, c_10 = 100 - 100 = 0 (no pull);
    // - CMPS: c_01 = c_10 = (100 + 300) - (100 + 100) = 200, equal and opposite.
    NeighbourList list;
    list.radius = 2.1 * l0;
    list.offsets = {0, 1, 2};
    list.neighbours = {1, 0};
    list.distances = {l0, l0};
    const std::vector<Vector<2>> x{Vector<2>(0.0, 0.0), Vector<2>(l0, 0.0)};
    const std::vector<double> p{100.0, 300.0};
    const std::vector<std::uint8_t> all{1, 1};
    const RationalKernel kf5;
    const test::TestPairs<2> pairs(list, kf5, 2.1 * l0, l0);
    const double n0 = pairs.discretisation.gradient().n0;
    const double unit = 2.0 * kf5.weight(l0, 2.1 * l0) / (n0 * l0); // (d/n0) w / r^2 * |r_ij|
    const struct {
        Scheme scheme;
        double c01, c10;
    } cases[] = {{Scheme::standard, 200.0, -200.0},
                 {Scheme::minimumPressure, 200.0, 0.0},
                 {Scheme::cmps, 200.0, 200.0}};
    for (const auto& c : cases) {
        std::vector<Vector<2>> grad(2);
        makeScheme<2>(c.scheme)->apply(x, pairs.pairs, p, all, grad);
        // grad_0 = c01 * unit * (+x), grad_1 = c10 * unit * (-x)
        EXPECT_NEAR(grad[0].x(), c.c01 * unit, 1e-12 * unit * 200.0) << schemeName(c.scheme);
        EXPECT_NEAR(grad[1].x(), -c.c10 * unit, 1e-12 * unit * 200.0) << schemeName(c.scheme);
        EXPECT_EQ(grad[0].y(), 0.0);
        EXPECT_EQ(grad[1].y(), 0.0);
    }
}

TEST(Gradient, RejectsBadArguments) {
    const auto lattice = makeLattice<2>({5, 5}, 2.1 * l0);
    const RationalKernel kf5;
    std::vector<double> phi(lattice.x.size());
    std::vector<std::uint8_t> all(phi.size(), 1);
    std::vector<Vector<2>> grad(phi.size());
    const auto cmps = makeScheme<2>(Scheme::cmps);
    EXPECT_THROW(cmps->apply(lattice.x, test::TestPairs<2>(lattice.list, kf5, 3.1 * l0, l0).pairs,
                             phi, all, grad),
                 Error); // the list is built for 2.1 l0
    const test::TestPairs<2> pairs(lattice.list, kf5, 2.1 * l0, l0);
    std::vector<std::uint8_t> shortMask(3, 1);
    EXPECT_THROW(cmps->apply(lattice.x, pairs.pairs, phi, shortMask, grad), Error);
}

TEST(GradientScheme, SelectedFromDictionary) {
    const auto d = [](const std::string& yaml) {
        return Dictionary::fromString(yaml, "system/mpsSchemes.yaml");
    };
    EXPECT_EQ(GradientScheme<2>::New(d("gradient: CMPS"))->name(), "CMPS");
    EXPECT_EQ(GradientScheme<2>::New(d("gradient: standard"))->name(), "standard");
    EXPECT_EQ(GradientScheme<2>::New(d("gradient: Pmin"))->name(), "minimumPressure");
    EXPECT_EQ(GradientScheme<3>::New(d("gradient: minimumPressure"))->name(), "minimumPressure");
    try {
        GradientScheme<2>::New(d("gradient: sobel"));
        FAIL() << "unknown scheme accepted";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("unknown gradient scheme 'sobel'"), std::string::npos) << message;
        for (const char* name : {"standard", "minimumPressure", "CMPS"}) {
            EXPECT_NE(message.find(name), std::string::npos) << message;
        }
    }
}

TEST(Laplacian, HigherOrderIsSelectedInMpsSchemesForKF5In2DOnly) {
    const auto read2 = [](const std::string& text) {
        return MpsSchemes<2>::read(
            Dictionary::fromString("particleSpacing: 0.01\n" + text, "system/mpsSchemes.yaml"));
    };
    const auto standard = read2("kernel: KF5\n");
    EXPECT_EQ(&standard.discretisation->laplacianWeight(), standard.kernel.get());
    const auto hl = read2("kernel: KF5\nlaplacian: higherOrder\n");
    EXPECT_EQ(hl.discretisation->laplacianWeight().name(), "HL(KF5)");
    EXPECT_EQ(hl.discretisation->kernel().name(), "KF5"); // n and the gradient keep KF5
    const auto message = [](const std::function<void()>& read) {
        try {
            read();
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    const auto kf6 = message([&] { read2("kernel: KF6\nlaplacian: higherOrder\n"); });
    EXPECT_NE(kf6.find("key 'laplacian'"), std::string::npos) << kf6;
    EXPECT_NE(kf6.find("KF5 in 2D only"), std::string::npos) << kf6;
    const auto threeD = message([] {
        MpsSchemes<3>::read(
            Dictionary::fromString("particleSpacing: 0.01\nkernel: KF5\nlaplacian: higherOrder\n",
                                   "system/mpsSchemes.yaml"));
    });
    EXPECT_NE(threeD.find("in 3D"), std::string::npos) << threeD;
    EXPECT_NE(message([&] { read2("kernel: KF5\nlaplacian: HL\n"); }).find("standard"),
              std::string::npos);
}
