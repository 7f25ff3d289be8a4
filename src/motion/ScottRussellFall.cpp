#include "motion/ScottRussellFall.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/core.h>

namespace mps {

ScottRussellFall::ScottRussellFall(double depth, double gravity, double coefficient,
                                   double stopHeight)
    : depth_(depth), gravity_(gravity), coefficient_(coefficient), stopHeight_(stopHeight),
      k_(0.5 * coefficient * std::sqrt(gravity / depth)) {
    if (!(depth > 0 && gravity > 0 && coefficient > 0)) {
        throw Error(fmt::format("Scott Russell fall: depth {}, gravity {} and coefficient {} "
                                "must be positive",
                                depth, gravity, coefficient));
    }
    if (!(stopHeight > 0 && stopHeight < depth)) {
        throw Error(fmt::format("Scott Russell fall: stop height {} m must be above the floor and "
                                "below the depth {} m",
                                stopHeight, depth));
    }
    // Y(t_stop) = stopHeight: sech^2(k t) = stopHeight/D.
    stopTime_ = std::acosh(std::sqrt(depth / stopHeight)) / k_;
}

double ScottRussellFall::height(double t) const {
    const double tc = std::clamp(t, 0.0, stopTime_);
    const double sech = 1.0 / std::cosh(k_ * tc);
    return depth_ * sech * sech; // Y = D sech^2(k t), closed form of eq (33)
}

double ScottRussellFall::speed(double t) const {
    if (t <= 0.0 || t >= stopTime_) {
        return 0.0;
    }
    return speedAtHeight(height(t));
}

double ScottRussellFall::speedAtHeight(double y) const {
    const double r = std::clamp(y / depth_, 0.0, 1.0);
    return coefficient_ * std::sqrt(gravity_ * depth_) * r * std::sqrt(1.0 - r); // eq (33)
}

} // namespace mps
