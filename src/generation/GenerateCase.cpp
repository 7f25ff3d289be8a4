#include "generation/GenerateCase.hpp"

#include "case/MpsSchemes.hpp"
#include "case/TransportProperties.hpp"
#include "core/Dictionary.hpp"
#include "core/Log.hpp"
#include "generation/NumberDensityReport.hpp"
#include "generation/ParticleGenerator.hpp"
#include "io/TimeWriter.hpp"

namespace mps {

void generateCase(const CaseOptions& options) {
    constexpr int dim = 2;
    const auto& caseDir = options.caseDir;

    // Read and check every dictionary before anything is written.
    const auto schemesDict =
        Dictionary::fromFile(caseDir / "system/mpsSchemes.yaml", "system/mpsSchemes.yaml");
    const auto schemes = MpsSchemes<dim>::read(schemesDict);
    const auto transportDict = Dictionary::fromFile(caseDir / "constant/transportProperties.yaml",
                                                    "constant/transportProperties.yaml");
    const auto transport = TransportProperties<dim>::read(transportDict);
    const auto generateDict = Dictionary::fromFile(caseDir / "system/generateParticlesDict.yaml",
                                                   "system/generateParticlesDict.yaml");
    const ParticleGenerator<dim> generator(generateDict, schemes, transport);
    generateDict.checkUnknownKeys();

    schemesDict.logSettings();
    transportDict.logSettings();
    generateDict.logSettings();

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
    Log::info("walls with the tank full: min n/n0 = {:.6f} (n0 = {:.6g})", walls.minRatio,
              walls.n0);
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
    TimeWriter<dim> writer(caseDir, true);
    const auto file = writer.write(particles, 0.0);
    Log::info("wrote {} and {}", file.string(), writer.collection().file().string());
}

} // namespace mps
