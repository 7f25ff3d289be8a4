#pragma once

#include "core/Dictionary.hpp"
#include "core/Error.hpp"
#include "core/Registry.hpp"
#include "functionObjects/CsvFile.hpp"
#include "io/TimeName.hpp"
#include "particles/Lattice.hpp"
#include "particles/ParticleSet.hpp"

#include <cmath>
#include <filesystem>
#include <fmt/core.h>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mps {

//- What a function object may know about the run besides the particles.
struct FunctionObjectContext {
    std::filesystem::path caseDir;
    double startTime = 0.0;       // time the run (or restart) started
    double particleSpacing = 0.0; // l0 [m]
    double rho = 1000.0;
    double gravity = 9.81;             // |g|
    Lattice lattice = Lattice::square; // what the generated particles sit on
    double nu = 0.0;                   // the fluid's kinematic viscosity [m^2/s]
    //- The folder of the tables, postProcessing/<name>/<tablesName>/ ("" = timeName(startTime)):
    //  a continued run writes into the folder of the run it continues (RunTime::tablesName)...
    std::string tablesName{};
    //- ... keeping that run's rows before this time (the start, which the run writes again).
    std::optional<double> continueBefore{};

    //- Digits of the names of times (the case's writePrecision): the folders named after a time.
    int timePrecision = 6;
    std::string timeNameOf(double time) const { return timeName(time, timePrecision); }

    //- Where the output goes ("" = <caseDir>/postProcessing; mpsPostProcess writes into a
    //  temporary folder, moved into place when the whole run succeeded).
    std::filesystem::path outputDir{};

    //- postProcessing/<name>/<tablesName>/
    std::filesystem::path folder(const std::string& name) const {
        return (outputDir.empty() ? caseDir / "postProcessing" : outputDir) / name /
               (tablesName.empty() ? timeNameOf(startTime) : tablesName);
    }
    //- The table of function object `name`: <folder>/<name>.csv, continued or new.
    CsvTarget table(const std::string& name) const {
        return {folder(name) / (name + ".csv"), continueBefore};
    }

    //- l0, checked (> 0 and finite: lengths given in spacings are scaled by it); `owner` names
    //  the function object in the error ("'probes' (pressureProbes)").
    double spacing(const std::string& owner) const {
        if (!(particleSpacing > 0.0) || !std::isfinite(particleSpacing)) {
            throw Error(fmt::format("function object {}: particle spacing {} must be > 0", owner,
                                    particleSpacing));
        }
        return particleSpacing;
    }

    //- rho |g|, checked (density > 0, finite |g| > 0: pressures are measured against rho g h);
    //  a failure names `dict`'s file and `owner`.
    double rhoG(const Dictionary& dict, const std::string& owner) const {
        const double value = rho * gravity;
        if (!(rho > 0.0) || !(gravity > 0.0) || !std::isfinite(value)) {
            dict.fail("", fmt::format("function object {}: needs density > 0 and finite |g| > 0 "
                                      "(got rho = {}, |g| = {} from "
                                      "constant/transportProperties.yaml)",
                                      owner, rho, gravity));
        }
        return value;
    }
};

//- A measurement taken while the solver runs (and, later, after the fact by mpsPostProcess),
//  listed in system/functions.yaml. Family "function object".
template <int Dim>
class FunctionObject {
public:
    static constexpr const char* familyName = "function object";
    //- Factory arguments: the entry's name (its key in functions.yaml), its dictionary, context.
    using Registry = mps::Registry<FunctionObject<Dim>, const std::string&, const Dictionary&,
                                   const FunctionObjectContext&>;

    virtual ~FunctionObject() = default;

    //- Called after every completed step (and once at the start time) with the particles at
    //  `time`. The solver provides per-particle flags in optional fields (e.g. "freeSurface").
    virtual void execute(const ParticleSet<Dim>& set, double time) = 0;

    //- Flush buffered output to disk (called at write times and at the end of a run).
    virtual void flush() = 0;

    //- Particle fields this object reads beyond positions, velocities, pressure, number density
    //  and kinds (e.g. {"freeSurface"}). mpsFoam refuses an object that needs a field it does not
    //  compute (it keeps freeSurface in every step and written time: ParaView and mpsPostProcess
    //  read it); mpsPostProcess skips a time that lacks one, with a note.
    virtual std::vector<std::string> requiredFields() const { return {}; }

    const std::string& name() const { return name_; }

protected:
    explicit FunctionObject(std::string name) : name_(std::move(name)) {}

private:
    std::string name_;
};

//- Registers the function object class template T for both dimensions, T<2> and T<3>, under one
//  name: `const RegisterFunctionObject<Energy> registerEnergy{"energy", {}, "description"};`.
template <template <int> class T>
struct RegisterFunctionObject {
    RegisterFunctionObject(const std::string& name, const std::vector<std::string>& aliases,
                           const std::string& description) {
        FunctionObject<2>::Registry::instance().add({name, aliases, description, make<2>});
        FunctionObject<3>::Registry::instance().add({name, aliases, description, make<3>});
    }

    template <int Dim>
    static std::unique_ptr<FunctionObject<Dim>>
    make(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context) {
        return std::make_unique<T<Dim>>(name, dict, context);
    }
};

} // namespace mps
