#pragma once

#include "kernels/Kernel.hpp"
#include "operators/Discretisation.hpp"
#include "operators/Gradient.hpp"
#include "operators/ReferenceDensity.hpp"
#include "particles/Lattice.hpp"
#include "pressure/FreeSurfaceCriterion.hpp"
#include "shifting/ParticleShifting.hpp"
#include "step/Collision.hpp"

#include <filesystem>
#include <memory>
#include <string>

namespace mps {

class Dictionary;

//- system/mpsSchemes.yaml: kernel, particle spacing, effective radii and discretisation choices.
//  Read whole by every application that needs any of it (generator, solver, post-processor), so
//  the unknown-key check always sees every key; every model it names is built here.
template <int Dim>
struct MpsSchemes {
    double particleSpacing = 0.0;  // l0 [m], the nearest-neighbour distance of the lattice
    std::string particleSpacingAt; // where it is written (file:line:col), for messages
    Lattice lattice = Lattice::square;
    std::unique_ptr<Kernel> kernel;
    //- eq (8)'s pair weight when it is not the kernel's (`laplacian: higherOrder`), or null.
    std::unique_ptr<Kernel> laplacianWeight;
    EffectiveRadii radiiInSpacings;
    //- The kernel, radii, n0 and lambda of every operator (of *kernel, which it refers to).
    std::unique_ptr<const Discretisation<Dim>> discretisation;
    std::unique_ptr<GradientScheme<Dim>> gradient;          // pressure gradient (eqs 6-7)
    std::unique_ptr<FreeSurfaceCriterion<Dim>> freeSurface; // surface particles: p = 0
    CollisionSettings collision;
    std::unique_ptr<ParticleShifting<Dim>> shifting; // after the correction (none by default)

    //- Effective radii in metres.
    double reNumberDensity() const { return radiiInSpacings.numberDensity * particleSpacing; }
    double reGradient() const { return radiiInSpacings.gradient * particleSpacing; }
    double reLaplacian() const { return radiiInSpacings.laplacian * particleSpacing; }
    double reLargest() const { return radiiInSpacings.largest() * particleSpacing; }

    //- n0 and lambda (eqs 4-5) of the case's kernel and lattice at radius re [m].
    ReferenceDensity<Dim> reference(double re) const {
        return referenceDensity<Dim>(*kernel, re, particleSpacing, lattice);
    }

    static MpsSchemes read(const Dictionary& dict);
    static MpsSchemes read(const std::filesystem::path& caseDir);
};

} // namespace mps
