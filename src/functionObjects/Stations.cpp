#include "functionObjects/Stations.hpp"

#include <cmath>
#include <fmt/core.h>

namespace mps {

std::vector<double> evenStations(double start, double end, double step, const Dictionary& dict,
                                 const std::string& key, const std::string& otherKey) {
    const double steps = std::floor((end - start) / step + 1e-9);
    if (steps > maxStations) {
        dict.failPair(key, otherKey,
                      fmt::format("the window from {} m to {} m is {:.3g} spacings of {} m long: "
                                  "it must be at most {:g} spacings",
                                  start, end, steps, step, maxStations));
    }
    std::vector<double> stations;
    for (long k = 0; k <= static_cast<long>(steps); ++k) {
        stations.push_back(start + static_cast<double>(k) * step);
    }
    return stations;
}

} // namespace mps
