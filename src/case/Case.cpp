#include "case/Case.hpp"

#include "case/TankPeriodicity.hpp"
#include "core/Error.hpp"

#include <algorithm>
#include <fmt/core.h>

namespace mps {

template <int Dim>
Case<Dim>::Case(std::filesystem::path dir) : dir_(std::move(dir)) {}

template <int Dim>
void Case<Dim>::replace(const std::string& name, std::string text) {
    replaced_[name] = std::move(text);
}

template <int Dim>
Dictionary Case<Dim>::read(const std::string& name) {
    const auto text = replaced_.find(name);
    auto dict = text == replaced_.end() ? Dictionary::fromFile(dir_ / name, name)
                                        : Dictionary::fromString(text->second, name);
    dictionaries_.push_back(dict);
    return dict;
}

template <int Dim>
const Dictionary& Case<Dim>::controlDictionary() {
    if (!controlDict_) {
        controlDict_ = read("system/controlDict.yaml");
        control_ = ControlDict::read(*controlDict_);
        controlDict_->checkUnknownKeys();
    }
    return *controlDict_;
}

template <int Dim>
const ControlDict& Case<Dim>::control() {
    controlDictionary();
    return *control_;
}

template <int Dim>
const Dictionary& Case<Dim>::schemesDictionary() {
    if (!schemesDict_) {
        schemesDict_ = read("system/mpsSchemes.yaml");
        schemes_.emplace(MpsSchemes<Dim>::read(*schemesDict_)); // checks its unknown keys
    }
    return *schemesDict_;
}

template <int Dim>
const MpsSchemes<Dim>& Case<Dim>::schemes() {
    schemesDictionary();
    return *schemes_;
}

template <int Dim>
const TransportProperties<Dim>& Case<Dim>::transport() {
    if (!transport_) {
        transport_ = TransportProperties<Dim>::read(read("constant/transportProperties.yaml"));
    }
    return *transport_;
}

template <int Dim>
const Periodicity& Case<Dim>::periodicity() {
    if (!periodicity_) {
        const auto& s = schemes();
        periodicity_ =
            readCasePeriodicity<Dim>(dir_, s.particleSpacing, s.reLargest(), s.particleSpacingAt);
    }
    return *periodicity_;
}

template <int Dim>
MomentumTransportModel<Dim>& Case<Dim>::closure() {
    if (!closure_) {
        const MomentumTransportContext<Dim> context{discretisation(), transport()};
        const auto dict = read("constant/momentumTransport.yaml");
        closure_ = MomentumTransportModel<Dim>::New(dict, context);
        dict.checkUnknownKeys();
    }
    return *closure_;
}

template <int Dim>
PressureEquation<Dim>& Case<Dim>::pressure() {
    if (!pressure_) {
        const auto& s = schemes();
        const auto& fluid = transport();
        const auto dict = read("system/mpsSolution.yaml");
        pressure_ = std::make_unique<PressureEquation<Dim>>(
            dict.subDict("pressure"), *s.discretisation, *s.gradient, fluid, *s.freeSurface);
        dict.checkUnknownKeys();
    }
    return *pressure_;
}

template <int Dim>
RigidBodies<Dim>* Case<Dim>::bodies(const ParticleSet<Dim>& particles) {
    if (bodiesRead_) {
        return bodies_.get();
    }
    bodiesRead_ = true;
    const std::string name = "constant/dynamicMotion.yaml";
    if (!Dictionary::exists(dir_ / name, name)) {
        if (particles.hasScalarField(bodyFieldName)) {
            const auto& ids = particles.scalarField(bodyFieldName);
            if (std::any_of(ids.begin(), ids.end(), [](double id) { return id != 0.0; })) {
                throw Error(fmt::format("the particles hold moving bodies (field '{}') but the "
                                        "case has no {} to move them",
                                        bodyFieldName, name));
            }
        }
        return nullptr;
    }
    const auto dict = read(name);
    const MotionContext context{dir_, transport().g.norm(), schemes().particleSpacing};
    bodies_ = std::make_unique<RigidBodies<Dim>>(dict, RigidBodies<Dim>::generatedNames(dir_),
                                                 context, particles);
    dict.checkUnknownKeys();
    return bodies_.get();
}

template <int Dim>
ProjectionStep<Dim>& Case<Dim>::step() {
    if (!step_) {
        // read in this order (a function's arguments are evaluated in any order)
        const auto& s = schemes();
        const auto& fluid = transport();
        auto& viscous = closure();
        auto& projection = pressure();
        const auto& periodic = periodicity();
        step_ = std::make_unique<ProjectionStep<Dim>>(*s.discretisation, s.collision, fluid,
                                                      viscous, projection, periodic);
        step_->setShifting(s.shifting.get());
        step_->setBodies(bodies_.get());
    }
    return *step_;
}

template <int Dim>
FunctionObjectContext Case<Dim>::functionObjectContext(double startTime) {
    const auto& s = schemes();
    const auto& fluid = transport();
    FunctionObjectContext context{dir_,      startTime,      s.particleSpacing,
                                  fluid.rho, fluid.g.norm(), s.lattice};
    context.timePrecision = control().writePrecision;
    context.nu = fluid.nu;
    return context;
}

template <int Dim>
void Case<Dim>::logSettings() const {
    for (const auto& d : dictionaries_) {
        d.logSettings();
    }
}

template class Case<2>;
template class Case<3>;

} // namespace mps
