// mpsGenerateParticles: builds the initial particles of a case (fluid blocks, tank walls and
// dummy layers) from system/generateParticlesDict.yaml and writes 0/particles.vtu and
// particles.pvd.

#include "case/MpsSchemes.hpp"
#include "case/TransportProperties.hpp"
#include "core/Application.hpp"
#include "core/Dictionary.hpp"
#include "core/Log.hpp"
#include "generation/NumberDensityReport.hpp"
#include "generation/ParticleGenerator.hpp"
#include "io/TimeWriter.hpp"

int main(int argc, char** argv) {
    mps::Application app("mpsGenerateParticles",
                         "Generate the initial particles of an MPS case from "
                         "system/generateParticlesDict.yaml");
    return app.run(argc, argv, [](const mps::CaseOptions& options) {
        constexpr int dim = 2;
        const auto& caseDir = options.caseDir;

        // Read and check every dictionary before anything is written.
        const auto schemesDict =
            mps::Dictionary::fromFile(caseDir / "system/mpsSchemes.yaml", "system/mpsSchemes.yaml");
        const auto schemes = mps::MpsSchemes<dim>::read(schemesDict);
        const auto transportDict = mps::Dictionary::fromFile(
            caseDir / "constant/transportProperties.yaml", "constant/transportProperties.yaml");
        const auto transport = mps::TransportProperties<dim>::read(transportDict);
        const auto generateDict = mps::Dictionary::fromFile(
            caseDir / "system/generateParticlesDict.yaml", "system/generateParticlesDict.yaml");
        const mps::ParticleGenerator<dim> generator(generateDict, schemes, transport);
        generateDict.checkUnknownKeys();

        schemesDict.logSettings();
        transportDict.logSettings();
        generateDict.logSettings();

        auto particles = generator.generate();
        mps::Log::info("{} particles: {} fluid, {} wall, {} dummy", particles.size(),
                       particles.count(mps::ParticleKind::fluid),
                       particles.count(mps::ParticleKind::wall),
                       particles.count(mps::ParticleKind::dummy));

        // beta = 0.97 (Koshizuka & Oka 1996) is the free-surface threshold: a wall particle
        // below it would be taken for a surface particle by the solver.
        constexpr double beta = 0.97;
        const auto walls = mps::checkWallCompleteness(generator, schemes, beta);
        mps::Log::info("walls with the tank full: min n/n0 = {:.6f} (n0 = {:.6g})", walls.minRatio,
                       walls.n0);
        if (walls.belowBeta > 0) {
            mps::Log::warning("{} wall particles have n/n0 < {} even with the tank full: add dummy "
                              "layers (tank.dummyLayers)",
                              walls.belowBeta, beta);
        }
        mps::fillNumberDensity(particles, schemes);

        if (options.dryRun) {
            mps::Log::info("dry run: nothing written");
            return;
        }
        mps::TimeWriter<dim> writer(caseDir, true);
        const auto file = writer.write(particles, 0.0);
        mps::Log::info("wrote {} and {}", file.string(), writer.collection().file().string());
    });
}
