#pragma once

#include "functionObjects/CsvFile.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "motion/TaylorGreenVortex.hpp"

namespace mps {

//- The fluid against the exact Taylor-Green vortex (function object `taylorGreen`,
//  motion/TaylorGreenVortex.hpp), the accuracy test of docs/validation-taylorGreen.md. Keys:
//  velocity U and wavelength L of the vortex, origin (default 0), nu (default the fluid's,
//  constant/transportProperties.yaml). Columns, over the fluid particles at their positions:
//    kinetic        E = mean 1/2 |u_i|^2 [m^2/s^2]
//    exactKinetic   E* = U^2 F^2 / 4, the exact field's mean over whole periods
//    energyError    E / E* - 1
//    velocityError  sqrt(sum |u_i - u*(x_i, t)|^2 / sum |u*(x_i, t)|^2)
//    pressureError  RMS of (p_i - mean p) - (p*_i - mean p*), over rho U^2 F^2 / 2 (the peak
//                   of |p* - mean p*|): the pressure is fixed only up to a constant
template <int Dim>
class TaylorGreenError : public FunctionObject<Dim> {
public:
    struct Measure {
        double kinetic = 0.0;
        double exactKinetic = 0.0;
        double energyError = 0.0;
        double velocityError = 0.0;
        double pressureError = 0.0;
    };

    TaylorGreenError(const std::string& name, const Dictionary& dict,
                     const FunctionObjectContext& context);

    void execute(const ParticleSet<Dim>& set, double time) override;
    void flush() override { csv_.flush(); }

    //- The measures of `set` at `time` (NaN without fluid or with a non-finite particle).
    Measure measure(const ParticleSet<Dim>& set, double time) const;

private:
    std::vector<std::string> comments() const;

    TaylorGreenVortex vortex_;
    double nu_;
    double rho_;
    CsvFile csv_;
};

} // namespace mps
