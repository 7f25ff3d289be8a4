#include "motion/MotionLaw.hpp"

#include <algorithm>
#include <fmt/core.h>
#include <limits>

namespace mps {

namespace {

//- Constant velocity between a start and an end time, at rest outside.
template <int Dim>
class ConstantMotion final : public MotionLaw<Dim> {
public:
    ConstantMotion(const Dictionary& dict, const MotionContext&)
        : velocity_(dict.get<Vector<Dim>>("velocity")),
          start_(dict.getOrDefault("start", 0.0, Range::nonNegative())),
          end_(dict.getOrDefault("end", std::numeric_limits<double>::infinity(),
                                 Range::nonNegative())) {
        if (!(end_ > start_)) {
            dict.fail("end", fmt::format("end {} s is not after start {} s", end_, start_));
        }
    }

    Vector<Dim> displacement(double t) const override {
        return velocity_ * (std::clamp(t, start_, end_) - start_);
    }
    Vector<Dim> velocity(double t) const override {
        return t >= start_ && t < end_ ? velocity_ : Vector<Dim>::Zero();
    }
    std::string describe() const override {
        std::string v;
        for (int d = 0; d < Dim; ++d) {
            v += fmt::format("{}{}", d ? ", " : "", velocity_[d]);
        }
        return fmt::format("constant: velocity ({}) m/s from t = {} s to {} s", v, start_, end_);
    }

private:
    Vector<Dim> velocity_;
    double start_;
    double end_;
};

template <int Dim>
std::unique_ptr<MotionLaw<Dim>> make(const Dictionary& dict, const MotionContext& context) {
    return std::make_unique<ConstantMotion<Dim>>(dict, context);
}

constexpr const char* description = "constant velocity (velocity, start, end)";
RegisterModel<MotionLaw<2>::Registry> constant2{{"constant", {}, description, make<2>}};
RegisterModel<MotionLaw<3>::Registry> constant3{{"constant", {}, description, make<3>}};

} // namespace

} // namespace mps
