// Parallel loops are deterministic: the same run on 1 and on 2 threads gives the same bits.

#include "ScratchCase.hpp"
#include "core/Parallel.hpp"

#include <string>

using namespace mps;
using mps::test::ScratchCase;

namespace {

// The dam break at l0 = L/40 (3200 fluid particles, above the loops' parallel threshold) to
// 0.05 s on `threads` threads with this preconditioner, and with the variational projection at
// 3.1 l0 if asked; the particles at the end.
ParticleSet<2> runOn(int threads, const std::string& preconditioner = "IC0",
                     bool variational = false) {
    const int before = threadCount();
    setThreadCount(threads);
    ScratchCase c(test::sourceDir() / "tutorials/damBreak");
    c.edit("system/mpsSchemes.yaml", "particleSpacing: 0.0073", "particleSpacing: 0.00365");
    c.edit("system/controlDict.yaml", "endTime: 1.0 ", "endTime: 0.05 ");
    c.edit("system/mpsSolution.yaml", "preconditioner: IC0 ",
           "preconditioner: " + preconditioner + " ");
    if (variational) {
        c.edit("system/mpsSchemes.yaml", "numberDensity: 2.1 ", "numberDensity: 3.1 ");
        c.edit("system/mpsSchemes.yaml", "gradient: 2.1 ", "gradient: 3.1 ");
        c.edit("system/mpsSolution.yaml", "clampNegative: true ",
               "projection: variational\n  clampNegative: false ");
    }
    c.generate();
    EXPECT_EQ(c.solve(), 0);
    auto set = c.at(0.05);
    setThreadCount(before);
    return set;
}

void expectSameBits(const ParticleSet<2>& one, const ParticleSet<2>& two) {
    ASSERT_EQ(one.size(), two.size());
    ASSERT_GT(one.count(ParticleKind::fluid), parallelThreshold);
    std::size_t differ = 0;
    for (std::size_t i = 0; i < one.size(); ++i) {
        differ += one.positions()[i] != two.positions()[i] ||
                  one.velocities()[i] != two.velocities()[i] ||
                  one.pressure()[i] != two.pressure()[i];
    }
    EXPECT_EQ(differ, 0u) << "particles whose position, velocity or pressure differ";
}

} // namespace

TEST(Threads, TwoThreadsGiveTheBitsOfOne) {
    expectSameBits(runOn(1), runOn(2));
}

// Our multigrid runs its cycle and its Galerkin products on the threads too (hypre's AMG is
// serial): the same bits with it.
TEST(Threads, TwoThreadsGiveTheBitsOfOneWithSmoothedAggregation) {
    expectSameBits(runOn(1, "smoothedAggregation"), runOn(2, "smoothedAggregation"));
}

// The variational projection assembles its matrix on the threads (row blocks) and builds J
// there: the same bits with it.
TEST(Threads, TwoThreadsGiveTheBitsOfOneWithTheVariationalProjection) {
    expectSameBits(runOn(1, "IC0", true), runOn(2, "IC0", true));
}
