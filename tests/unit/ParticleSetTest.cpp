#include "particles/ParticleSet.hpp"

#include <array>
#include <gtest/gtest.h>

using namespace mps;

TEST(ParticleSet, CoreFieldsOnlyUntilAModelAsks) {
    ParticleSet<2> set;
    set.add(ParticleKind::fluid, {0.0, 1.0}, {2.0, 3.0}, 4.0);
    set.add(ParticleKind::wall, {1.0, 1.0});
    EXPECT_EQ(set.size(), 2u);
    EXPECT_TRUE(set.scalarFieldNames().empty());
    EXPECT_TRUE(set.vectorFieldNames().empty());
    EXPECT_FALSE(set.hasScalarField("nut"));
    EXPECT_THROW(set.scalarField("nut"), Error);
    EXPECT_EQ(set.pressure()[0], 4.0);
    EXPECT_EQ(set.velocities()[1], Vector<2>::Zero());
}

TEST(ParticleSet, OptionalFieldsFollowAddAndKeepTheirValues) {
    ParticleSet<2> set;
    set.add(ParticleKind::fluid, {0.0, 0.0});
    auto& nut = set.addScalarField("nut", 1e-6);
    ASSERT_EQ(nut.size(), 1u);
    nut[0] = 5.0;
    // A second request returns the same field, untouched.
    EXPECT_EQ(set.addScalarField("nut", 0.0)[0], 5.0);
    set.add(ParticleKind::fluid, {1.0, 0.0});
    EXPECT_EQ(set.scalarField("nut").size(), 2u);
    EXPECT_EQ(set.scalarField("nut")[1], 1e-6); // fill value for new particles
    set.addVectorField("gradP", Vector<2>(1.0, 2.0));
    EXPECT_EQ(set.vectorField("gradP")[1], Vector<2>(1.0, 2.0));
    set.removeScalarField("nut");
    EXPECT_FALSE(set.hasScalarField("nut"));
}

namespace {

//- Particle k at x = (k, k, k), u = 10 + k, p = 20 + k, n = 30 + k, fields k = 40 + k and
//  g = 50 + k; odd ones are walls.
ParticleSet<3> numberedSet(int count) {
    ParticleSet<3> set;
    for (int k = 0; k < count; ++k) {
        set.add(k % 2 ? ParticleKind::wall : ParticleKind::fluid, Vector<3>::Constant(k),
                Vector<3>::Constant(10 + k), 20.0 + k);
        set.numberDensity().back() = 30.0 + k;
    }
    auto& k = set.addScalarField("k");
    auto& g = set.addVectorField("g");
    for (int i = 0; i < count; ++i) {
        k[i] = 40.0 + i;
        g[i] = Vector<3>::Constant(50 + i);
    }
    return set;
}

//- Every field of particle i holds what numberedSet gave particle old.
void expectParticle(const ParticleSet<3>& set, std::size_t i, int old) {
    EXPECT_EQ(set.positions()[i], Vector<3>::Constant(old));
    EXPECT_EQ(set.velocities()[i], Vector<3>::Constant(10 + old));
    EXPECT_EQ(set.pressure()[i], 20.0 + old);
    EXPECT_EQ(set.numberDensity()[i], 30.0 + old);
    EXPECT_EQ(set.kinds()[i], old % 2 ? ParticleKind::wall : ParticleKind::fluid);
    EXPECT_EQ(set.scalarField("k")[i], 40.0 + old);
    EXPECT_EQ(set.vectorField("g")[i], Vector<3>::Constant(50 + old));
}

} // namespace

TEST(ParticleSet, ReorderPermutesEveryField) {
    auto set = numberedSet(4);
    const std::array<Index, 4> order{2, 0, 3, 1};
    set.reorder(order);
    for (std::size_t i = 0; i < order.size(); ++i) {
        expectParticle(set, i, order[i]);
    }
    const std::array<Index, 3> wrongSize{0, 1, 2};
    EXPECT_THROW(set.reorder(wrongSize), Error);
}

TEST(ParticleSet, KeepTakesTheOthersOutOfEveryField) {
    auto set = numberedSet(5);
    const std::array<Index, 3> kept{0, 3, 4};
    set.keep(kept);
    ASSERT_EQ(set.size(), 3u);
    ASSERT_EQ(set.scalarField("k").size(), 3u);
    ASSERT_EQ(set.vectorField("g").size(), 3u);
    for (std::size_t i = 0; i < kept.size(); ++i) {
        expectParticle(set, i, kept[i]);
    }
    const std::array<Index, 2> notIncreasing{1, 0};
    EXPECT_THROW(set.keep(notIncreasing), Error);
    const std::array<Index, 1> outside{3};
    EXPECT_THROW(set.keep(outside), Error);
    set.keep(std::span<const Index>{});
    EXPECT_EQ(set.size(), 0u);
}

// The layout version tells a preconditioner whether index i is still the same particle: it
// stays through appends and field changes and changes with every renumbering; sets differ.
TEST(ParticleSet, LayoutVersionChangesWithEveryRenumbering) {
    auto set = numberedSet(4);
    EXPECT_NE(set.layoutVersion(), numberedSet(4).layoutVersion());
    const auto initial = set.layoutVersion();
    set.add(ParticleKind::fluid, Vector<3>::Zero());
    set.pressure()[0] = 5.0;
    EXPECT_EQ(set.layoutVersion(), initial);
    const std::array<Index, 5> order{0, 1, 2, 3, 4};
    set.reorder(order);
    const auto reordered = set.layoutVersion();
    EXPECT_NE(reordered, initial);
    const std::array<Index, 3> wrongSize{0, 1, 2};
    EXPECT_THROW(set.reorder(wrongSize), Error);
    EXPECT_EQ(set.layoutVersion(), reordered);
    const std::array<Index, 2> kept{1, 3};
    set.keep(kept);
    EXPECT_NE(set.layoutVersion(), reordered);
}

TEST(ParticleKind, StoredValuesAreStable) {
    // The values are written to VTU files: changing them would misread old output.
    EXPECT_EQ(static_cast<int>(ParticleKind::fluid), 0);
    EXPECT_EQ(static_cast<int>(ParticleKind::wall), 1);
    EXPECT_EQ(static_cast<int>(ParticleKind::dummy), 2);
    EXPECT_EQ(static_cast<int>(ParticleKind::movingBody), 3);
    EXPECT_EQ(particleKindFromValue(2), ParticleKind::dummy);
    EXPECT_FALSE(particleKindFromValue(7).has_value());
    EXPECT_TRUE(isWallLike(ParticleKind::movingBody));
    EXPECT_FALSE(isWallLike(ParticleKind::dummy));
}
