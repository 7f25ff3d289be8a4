#include "functionObjects/SurfacePolylines.hpp"

#include "core/Error.hpp"
#include "neighbourSearch/NeighbourSearch.hpp"

#include <algorithm>
#include <fmt/core.h>
#include <limits>

namespace mps {

SurfacePolylines SurfacePolylines::order(std::span<const Vector<2>> points, double linkDistance,
                                         std::size_t minPoints) {
    if (!(linkDistance > 0.0)) {
        throw Error(fmt::format("surface polylines: link distance {} must be > 0", linkDistance));
    }
    SurfacePolylines result;
    const std::size_t n = points.size();
    if (n == 0) {
        return result;
    }
    std::vector<Vector<2>> x(points.begin(), points.end());
    NeighbourList links;
    NeighbourSearch<2> search(linkDistance);
    search.expectSpreadPoints(); // a curve fills few cells of its bounding grid
    search.build(x, links);

    // Connected sets, in order of their smallest index.
    std::vector<int> set(n, -1);
    std::vector<std::vector<std::size_t>> sets;
    for (std::size_t seed = 0; seed < n; ++seed) {
        if (set[seed] >= 0) {
            continue;
        }
        const int id = static_cast<int>(sets.size());
        sets.emplace_back();
        std::vector<std::size_t> stack{seed};
        set[seed] = id;
        while (!stack.empty()) {
            const std::size_t i = stack.back();
            stack.pop_back();
            sets.back().push_back(i);
            for (const Index j : links.of(i)) {
                if (set[j] < 0) {
                    set[j] = id;
                    stack.push_back(static_cast<std::size_t>(j));
                }
            }
        }
    }

    std::vector<bool> visited(n, false);
    const auto unvisitedLinks = [&](std::size_t i) {
        std::size_t count = 0;
        for (const Index j : links.of(i)) {
            count += visited[j] ? 0 : 1;
        }
        return count;
    };
    const auto before = [&](std::size_t a, std::size_t b) { // start tie-break: x, then y
        return x[a].x() != x[b].x()   ? x[a].x() < x[b].x()
               : x[a].y() != x[b].y() ? x[a].y() < x[b].y()
                                      : a < b;
    };
    for (auto& members : sets) {
        if (members.size() < minPoints) {
            ++result.droplets;
            result.dropletPoints += members.size();
            continue;
        }
        const bool hasEnd = std::any_of(members.begin(), members.end(),
                                        [&](std::size_t i) { return links.of(i).size() < 2; });
        std::size_t left = members.size();
        while (left > 0) {
            std::size_t start = n;
            std::size_t fewest = std::numeric_limits<std::size_t>::max();
            for (const std::size_t i : members) {
                if (visited[i]) {
                    continue;
                }
                const std::size_t degree = unvisitedLinks(i);
                if (degree < fewest || (degree == fewest && before(i, start))) {
                    fewest = degree;
                    start = i;
                }
            }
            Polyline line;
            line.points.push_back(start);
            visited[start] = true;
            --left;
            for (;;) {
                const std::size_t current = line.points.back();
                std::size_t next = n;
                double best = std::numeric_limits<double>::infinity();
                for (const Index j : links.of(current)) {
                    if (visited[j]) {
                        continue;
                    }
                    const Vector<2> step = x[j] - x[current];
                    const double r = step.norm();
                    double score = r;
                    if (line.points.size() >= 2 && r > 0.0) {
                        const Vector<2> previous =
                            x[current] - x[line.points[line.points.size() - 2]];
                        const double p = previous.norm();
                        const double cosTurn = p > 0.0 ? previous.dot(step) / (p * r) : 1.0;
                        score = r * (2.0 - cosTurn);
                    }
                    if (score < best || (score == best && static_cast<std::size_t>(j) < next)) {
                        best = score;
                        next = static_cast<std::size_t>(j);
                    }
                }
                if (next == n) {
                    break;
                }
                line.points.push_back(next);
                visited[next] = true;
                --left;
            }
            if (line.points.size() == 1) {
                ++result.strays;
                continue;
            }
            const auto lastLinks = links.of(line.points.back());
            line.closed = !hasEnd && line.points.size() == members.size() &&
                          line.points.size() >= 3 &&
                          std::find(lastLinks.begin(), lastLinks.end(),
                                    static_cast<Index>(line.points.front())) != lastLinks.end();
            result.lines.push_back(std::move(line));
        }
    }
    return result;
}

double SurfacePolylines::length(std::span<const Vector<2>> points) const {
    double total = 0.0;
    for (const auto& line : lines) {
        for (std::size_t k = 1; k < line.points.size(); ++k) {
            total += (points[line.points[k]] - points[line.points[k - 1]]).norm();
        }
        if (line.closed) {
            total += (points[line.points.front()] - points[line.points.back()]).norm();
        }
    }
    return total;
}

} // namespace mps
