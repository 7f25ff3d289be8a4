// mpsGenerateParticles: builds the initial particles of a case (fluid blocks, tank walls and
// dummy layers) from system/generateParticlesDict.yaml and writes 0/particles.vtu and
// particles.pvd.

#include "core/Application.hpp"
#include "generation/GenerateCase.hpp"

int main(int argc, char** argv) {
    mps::Application app("mpsGenerateParticles",
                         "Generate the initial particles of an MPS case from "
                         "system/generateParticlesDict.yaml");
    return app.run(argc, argv, mps::generateCase);
}
