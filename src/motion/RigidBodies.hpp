#pragma once

#include "motion/MotionLaw.hpp"
#include "particles/ParticleSet.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace mps {

//- The prescribed moving bodies of a case (constant/dynamicMotion.yaml): each body of the
//  generator (system/generateParticlesDict.yaml `bodies`, particle field "body") with its motion
//  law. Only cases with a dynamicMotion.yaml construct one, so a case without bodies pays
//  nothing.
template <int Dim>
class RigidBodies {
public:
    //- Reads and checks the dictionary against the generator's body names and the particles:
    //  every body has a motion, every motion a body, every body particles.
    RigidBodies(const Dictionary& motionDict, const std::vector<std::string>& generatedNames,
                const MotionContext& context, const ParticleSet<Dim>& set);

    //- The names in system/generateParticlesDict.yaml's `bodies`, in order (body 1, 2, ...);
    //  empty when the file has none.
    static std::vector<std::string> generatedNames(const std::filesystem::path& caseDir);

    //- Move every body particle from time t to t + dt along its law; its velocity becomes the
    //  step's mean velocity (displacement / dt), which the viscous term and the pressure
    //  equation's divergence see, consistent with the displacement the number density sees.
    void move(ParticleSet<Dim>& set, double t, double dt) const;

    std::size_t size() const { return laws_.size(); }
    const std::string& name(std::size_t body) const { return names_[body]; }
    const MotionLaw<Dim>& law(std::size_t body) const { return *laws_[body]; }
    //- Particles of each body (wall and dummy).
    std::size_t particles(std::size_t body) const { return counts_[body]; }

    void logSummary() const;

private:
    std::vector<std::string> names_;
    std::vector<std::unique_ptr<MotionLaw<Dim>>> laws_;
    std::vector<std::size_t> counts_;
};

} // namespace mps
