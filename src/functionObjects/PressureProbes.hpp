#pragma once

#include "functionObjects/CsvFile.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "kernels/Kernel.hpp"

#include <memory>

namespace mps {

//- Pressure at fixed points, columns time [s] and one per probe [Pa], named as in the
//  dictionary. Each value is the Shepard (kernel-normalised) average of the pressures of the
//  fluid, wall and moving-body particles closer than `radius` (dummies carry no solved
//  pressure and are left out): p(x) = sum_j w(|x_j - x|) p_j / sum_j w(|x_j - x|); NaN when no
//  such particle is in range. Cost: one linear scan over the particles per probe and execution
//  (fine for a few probes; a cell list would be the next step).
template <int Dim>
class PressureProbes : public FunctionObject<Dim> {
public:
    PressureProbes(const std::string& name, const Dictionary& dict,
                   const FunctionObjectContext& context);

    void execute(const ParticleSet<Dim>& set, double time) override;
    void flush() override { csv_.flush(); }

    //- The Shepard average at `point` (NaN when no particle is in range).
    double sample(const ParticleSet<Dim>& set, const Vector<Dim>& point) const;

    double radius() const { return radius_; }

private:
    static std::vector<CsvColumn> columnsOf(const std::vector<std::string>& names);
    std::vector<std::string> comments() const;

    // Declared (so constructed) before probeNames_, which is read together with it.
    std::vector<Vector<Dim>> probes_;
    std::vector<std::string> probeNames_;
    double radius_; // [m]
    std::unique_ptr<Kernel> kernel_;
    CsvFile csv_;
};

} // namespace mps
