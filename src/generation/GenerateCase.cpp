#include "generation/GenerateCase.hpp"

#include "case/Case.hpp"
#include "core/Error.hpp"
#include "core/Log.hpp"
#include "core/MachineMemory.hpp"
#include "generation/NumberDensityReport.hpp"
#include "generation/ParticleGenerator.hpp"
#include "io/CaseLock.hpp"
#include "io/TimeName.hpp"
#include "io/TimeWriter.hpp"

#include <cmath>
#include <fmt/core.h>

namespace mps {

namespace {

// Peak memory of the generator per site of the tank filled with fluid (the wall check's set,
// checkWallCompleteness, is the largest thing it holds): 279 B measured, with /usr/bin/time -v,
// on the dam break at l0 = 0.91, 0.46 and 0.23 mm (0.4e6 to 6.6e6 sites; docs/errors.md,
// "Size before allocating").
constexpr double generatorBytesPerSite = 300.0;
constexpr double processBytes = 40e6; // the libraries (VTK, hypre, MPI) before any particle
// The solver per particle: fields, the neighbour lists and the pressure matrix, which grow with
// the neighbours in the largest radius (1.34 kB measured at 3.1 l0, 30 neighbours, in 2D).
constexpr double solverBytesPerParticle = 200.0;
constexpr double solverBytesPerNeighbour = 40.0;

template <int Dim>
void reportSize(const ParticleGenerator<Dim>& generator, const MpsSchemes<Dim>& schemes) {
    const auto size = generator.estimateSize();
    const double generating = processBytes + generatorBytesPerSite * size.fullTank;
    const double re = schemes.radiiInSpacings.largest();
    const double neighbours = Dim == 2 ? M_PI * re * re : 4.0 / 3.0 * M_PI * re * re * re;
    const double solving =
        processBytes +
        (solverBytesPerParticle + solverBytesPerNeighbour * neighbours) * size.particles();
    const auto available = availableMemory();
    Log::info("size: at most {:.4g} particles ({:.4g} fluid, {:.4g} wall and dummy); memory: "
              "about {} to generate, {} for mpsFoam; {} available",
              size.particles(), size.fluid, size.solid, memoryText(generating), memoryText(solving),
              available ? memoryText(*available) : std::string("unknown"));
    if (available && generating > *available) {
        throw Error(fmt::format(
            "the case needs about {} to generate (a tank of {:.4g} lattice sites at "
            "particleSpacing {} m, with at most {:.4g} particles), more than the {} this machine "
            "has available: nothing was allocated. Use a coarser particleSpacing "
            "(system/mpsSchemes.yaml; the memory grows as 1/l0^{}), a smaller tank, or a "
            "machine with more memory",
            memoryText(generating), size.fullTank, schemes.particleSpacing, size.particles(),
            memoryText(*available), Dim));
    }
    if (available && solving > *available) {
        Log::warning("mpsFoam will need about {} for these particles, more than the {} available "
                     "here: solve the case on a larger machine",
                     memoryText(solving), memoryText(*available));
    }
}

// A solved case keeps the particles its times came from: new ones at 0 beside them would make a
// case whose times are not its own (a continued run, a study, ParaView would mix the two).
void refuseSolvedTimes(const std::filesystem::path& caseDir) {
    std::vector<std::string> solved;
    for (const auto& [time, dir] : listTimeDirectories(caseDir, "")) {
        if (time > 0.0) {
            solved.push_back(dir.filename().string());
        }
    }
    if (!solved.empty()) {
        throw Error(fmt::format("the case holds solved times ({}{}, {} in all): particles "
                                "generated now would not be those they came from. Remove them "
                                "first (./Allclean in a tutorial, or delete the time directories "
                                "and particles.pvd), or generate into a copy of the case",
                                solved.front(), solved.size() > 1 ? " to " + solved.back() : "",
                                solved.size()));
    }
}

} // namespace

void generateCase(const CaseOptions& options) {
    constexpr int dim = 2;
    const auto& caseDir = options.caseDir;

    // Read and check every dictionary before anything is written.
    Case<dim> c(caseDir);
    const auto& schemes = c.schemes();
    const auto& transport = c.transport();
    const auto generateDict = c.read("system/generateParticlesDict.yaml");
    const ParticleGenerator<dim> generator(generateDict, schemes, transport);
    generateDict.checkUnknownKeys();
    c.logSettings();

    refuseSolvedTimes(caseDir);
    reportSize(generator, schemes); // before allocating: a case too big stops here
    auto particles = generator.generate();
    if (generator.tank().periodicity.any()) {
        Log::info("periodic: {} (no walls at its ends)",
                  generator.tank().periodicity.describe(dim));
    }
    Log::info("{} particles: {} fluid, {} wall, {} dummy, {} moving wall", particles.size(),
              particles.count(ParticleKind::fluid), particles.count(ParticleKind::wall),
              particles.count(ParticleKind::dummy), particles.count(ParticleKind::movingBody));

    // beta = 0.97 (Koshizuka & Oka 1996) is the free-surface threshold: a wall particle
    // below it would be taken for a surface particle by the solver.
    constexpr double beta = 0.97;
    const auto walls = checkWallCompleteness(generator, schemes, beta);
    if (particles.count(ParticleKind::wall) == 0) {
        Log::info("no wall particles (every axis periodic)");
    } else {
        Log::info("walls with the tank full: min n/n0 = {:.6f} (n0 = {:.6g})", walls.minRatio,
                  walls.n0);
    }
    if (walls.belowBeta > 0) {
        Log::warning("{} wall particles have n/n0 < {} even with the tank full: add dummy "
                     "layers (tank.dummyLayers)",
                     walls.belowBeta, beta);
    }
    fillNumberDensity(particles, schemes, generator.tank().periodicity);

    if (options.dryRun) {
        Log::info("dry run: nothing written");
        return;
    }
    const CaseLock lock(caseDir, "mpsGenerateParticles"); // one writer per case
    TimeWriter<dim> writer(caseDir, true);
    const auto file = writer.write(particles, 0.0);
    Log::info("wrote {} and {}", file.string(), writer.collection().file().string());
}

} // namespace mps
