#include "functionObjects/TaylorGreenError.hpp"

#include <array>
#include <cmath>
#include <fmt/core.h>
#include <limits>

namespace mps {

namespace {

TaylorGreenVortex vortexFrom(const Dictionary& dict) {
    const Vector<2> origin = dict.getOrDefault<Vector<2>>("origin", Vector<2>::Zero());
    return {dict.get("velocity", Range::positive()), dict.get("wavelength", Range::positive()),
            origin[0], origin[1]};
}

} // namespace

template <int Dim>
TaylorGreenError<Dim>::TaylorGreenError(const std::string& name, const Dictionary& dict,
                                        const FunctionObjectContext& context)
    : FunctionObject<Dim>(name), vortex_(vortexFrom(dict)),
      nu_(dict.getOrDefault("nu", context.nu, Range::nonNegative())), rho_(context.rho),
      csv_(context.table(name), comments(),
           {{"time", "s"},
            {"kinetic", "m^2/s^2"},
            {"exactKinetic", "m^2/s^2"},
            {"energyError", "-"},
            {"velocityError", "-"},
            {"pressureError", "-"}}) {}

template <int Dim>
std::vector<std::string> TaylorGreenError<Dim>::comments() const {
    const auto num = [](double v) { return fmt::format("{:.10g}", v); };
    return {fmt::format("{}: the fluid against the exact Taylor-Green vortex (function object "
                        "taylorGreen, docs/functionObjects-flow.md)",
                        this->name()),
            "u* = U (-cos kx sin ky, sin kx cos ky) F, p* = -rho U^2/4 (cos 2kx + cos 2ky) F^2, "
            "k = 2 pi / L, F = exp(-2 k^2 nu t)",
            "kinetic = mean 1/2 |u|^2 over the fluid; exactKinetic = U^2 F^2 / 4; energyError = "
            "kinetic / exactKinetic - 1; velocityError = |u - u*| / |u*| (L2 over the fluid); "
            "pressureError = RMS((p - mean p) - (p* - mean p*)) / (rho U^2 F^2 / 2)",
            fmt::format("U = {} m/s, L = {} m, nu = {} m^2/s (Re = U L / nu = {}), rho = {} kg/m^3",
                        num(vortex_.velocityScale()), num(vortex_.wavelength()), num(nu_),
                        nu_ > 0.0 ? num(vortex_.velocityScale() * vortex_.wavelength() / nu_)
                                  : std::string("inf"),
                        num(rho_))};
}

template <int Dim>
typename TaylorGreenError<Dim>::Measure TaylorGreenError<Dim>::measure(const ParticleSet<Dim>& set,
                                                                       double time) const {
    const auto& x = set.positions();
    const auto& u = set.velocities();
    const auto& p = set.pressure();
    const auto& kinds = set.kinds();
    double kinetic = 0.0, error2 = 0.0, exact2 = 0.0;
    double pSum = 0.0, pExactSum = 0.0;
    std::size_t fluid = 0;
    for (std::size_t i = 0; i < set.size(); ++i) {
        if (kinds[i] != ParticleKind::fluid) {
            continue;
        }
        const Vector<Dim> exact = vortex_.template velocity<Dim>(x[i], time, nu_);
        kinetic += 0.5 * u[i].squaredNorm();
        error2 += (u[i] - exact).squaredNorm();
        exact2 += exact.squaredNorm();
        pSum += p[i];
        pExactSum += vortex_.template pressure<Dim>(x[i], time, nu_, rho_);
        ++fluid;
    }
    constexpr double undefined = std::numeric_limits<double>::quiet_NaN();
    if (fluid == 0 || !std::isfinite(kinetic + error2 + pSum)) {
        return {undefined, undefined, undefined, undefined, undefined};
    }
    const double count = static_cast<double>(fluid);
    const double pMean = pSum / count;
    const double pExactMean = pExactSum / count;
    double pressure2 = 0.0;
    for (std::size_t i = 0; i < set.size(); ++i) {
        if (kinds[i] == ParticleKind::fluid) {
            const double exact = vortex_.template pressure<Dim>(x[i], time, nu_, rho_);
            const double d = (p[i] - pMean) - (exact - pExactMean);
            pressure2 += d * d;
        }
    }
    const double f = vortex_.decay(time, nu_);
    const double scale = vortex_.velocityScale() * f;
    Measure m;
    m.kinetic = kinetic / count;
    m.exactKinetic = 0.25 * scale * scale; // mean of 1/2 |u*|^2 over whole periods
    m.energyError = m.kinetic / m.exactKinetic - 1.0;
    m.velocityError = std::sqrt(error2 / exact2);
    m.pressureError = std::sqrt(pressure2 / count) / (0.5 * rho_ * scale * scale);
    return m;
}

template <int Dim>
void TaylorGreenError<Dim>::execute(const ParticleSet<Dim>& set, double time) {
    const Measure m = measure(set, time);
    const std::array<double, 6> row{time,          m.kinetic,       m.exactKinetic,
                                    m.energyError, m.velocityError, m.pressureError};
    csv_.addRow(row);
}

namespace {

const RegisterFunctionObject<TaylorGreenError> registerTaylorGreen{
    "taylorGreen",
    {},
    "kinetic energy, velocity and pressure errors against the exact Taylor-Green vortex"};

} // namespace

template class TaylorGreenError<2>;
template class TaylorGreenError<3>;

} // namespace mps
