#include "generation/FluidRegion.hpp"

#include <cmath>
#include <fmt/core.h>

namespace mps {

namespace {

//- A simple polygon in the vertical plane (2-D), given by its vertices in order: ramps,
//  beaches, steps. A point is inside by the even-odd rule (a ray to +x crosses the boundary an
//  odd number of times).
class PolygonRegion final : public FluidRegion<2> {
public:
    explicit PolygonRegion(const Dictionary& dict) : vertices_(readVertices(dict)) {
        if (vertices_.size() < 3) {
            dict.fail("vertices",
                      fmt::format("a polygon needs at least 3 vertices, got {}", vertices_.size()));
        }
        double twiceArea = 0.0; // shoelace formula
        lower_ = upper_ = vertices_.front();
        for (std::size_t k = 0; k < vertices_.size(); ++k) {
            const auto& a = vertices_[k];
            const auto& b = vertices_[(k + 1) % vertices_.size()];
            twiceArea += a.x() * b.y() - b.x() * a.y();
            lower_ = lower_.cwiseMin(a);
            upper_ = upper_.cwiseMax(a);
        }
        if (std::abs(twiceArea) < 1e-12 * (upper_ - lower_).squaredNorm()) {
            dict.fail("vertices", "the polygon has no area (its vertices are on one line)");
        }
    }

    bool contains(const Vector<2>& x) const override {
        bool inside = false;
        for (std::size_t k = 0, j = vertices_.size() - 1; k < vertices_.size(); j = k++) {
            const auto& a = vertices_[k];
            const auto& b = vertices_[j];
            if ((a.y() > x.y()) != (b.y() > x.y())) {
                const double crossing = a.x() + (x.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
                if (x.x() < crossing) {
                    inside = !inside;
                }
            }
        }
        return inside;
    }
    Vector<2> lowerBound() const override { return lower_; }
    Vector<2> upperBound() const override { return upper_; }

private:
    // `vertices: [[x0, y0], [x1, y1], ...]`: each item read as a vector of its own, so a bad
    // one is reported with the list's location and its index.
    static std::vector<Vector<2>> readVertices(const Dictionary& dict) {
        std::vector<Vector<2>> vertices;
        const auto items = dict.getYamlList("vertices");
        for (std::size_t k = 0; k < items.size(); ++k) {
            const auto item = Dictionary::fromString(
                "vertex: " + items[k], fmt::format("{} (vertex {})", dict.location("vertices"), k));
            vertices.push_back(item.get<Vector<2>>("vertex"));
        }
        return vertices;
    }

    std::vector<Vector<2>> vertices_;
    Vector<2> lower_;
    Vector<2> upper_;
};

std::unique_ptr<FluidRegion<2>> make(const Dictionary& dict) {
    return std::make_unique<PolygonRegion>(dict);
}

RegisterModel<FluidRegion<2>::Registry> polygon2{
    {"polygon", {}, "polygon given by its vertices in order (2-D)", make}};

} // namespace

} // namespace mps
