#include "generation/FluidRegion.hpp"

#include <fmt/core.h>

namespace mps {

namespace {

//- An axis-aligned box [min, max].
template <int Dim>
class BoxRegion final : public FluidRegion<Dim> {
public:
    explicit BoxRegion(const Dictionary& dict)
        : min_(dict.get<Vector<Dim>>("min")), max_(dict.get<Vector<Dim>>("max")) {
        for (int d = 0; d < Dim; ++d) {
            if (!(max_[d] > min_[d])) {
                dict.failPair("max", "min",
                              fmt::format("box is empty: max[{}] = {} is not above min[{}] = {}", d,
                                          max_[d], d, min_[d]));
            }
        }
    }

    bool contains(const Vector<Dim>& x) const override {
        return (x.array() >= min_.array()).all() && (x.array() <= max_.array()).all();
    }
    Vector<Dim> lowerBound() const override { return min_; }
    Vector<Dim> upperBound() const override { return max_; }

private:
    Vector<Dim> min_;
    Vector<Dim> max_;
};

template <int Dim>
std::unique_ptr<FluidRegion<Dim>> makeBox(const Dictionary& dict) {
    return std::make_unique<BoxRegion<Dim>>(dict);
}

RegisterModel<FluidRegion<2>::Registry> box2{
    {"box", {}, "axis-aligned box given by min and max corners", makeBox<2>}};
RegisterModel<FluidRegion<3>::Registry> box3{
    {"box", {}, "axis-aligned box given by min and max corners", makeBox<3>}};

} // namespace

} // namespace mps
