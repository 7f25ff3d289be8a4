#pragma once

#include "core/Types.hpp"

#include <span>
#include <vector>

namespace mps {

//- Free-surface particles (2D points) ordered into polylines: the surface profile.
//
//  Two points are linked when closer than `linkDistance`. Each connected set of linked points
//  with at least `minPoints` members is walked into chains; smaller sets are droplets (counted,
//  not drawn). A walk starts at the member with the fewest links (an end of an open surface;
//  ties: smallest x, then y), and steps each time to the unvisited linked point that best
//  continues the path: the smallest r (2 - cos theta), r the step length and theta the turn
//  from the previous step (the nearest point for the first step). A walk ends where no linked
//  point is left; members still unvisited (a branch, as where a jet leaves the surface) start
//  further chains of the same set. A chain is closed (a ring, e.g. the surface of an enclosed
//  bubble or a drop seen whole) when the set has no end (every member has two links or more),
//  it holds every member, at least 3, and its last point links to its first.
//  The result depends only on the points, not on their order beyond ties.
struct SurfacePolylines {
    struct Polyline {
        std::vector<std::size_t> points; // indices into the input, in walking order
        bool closed = false;
    };
    std::vector<Polyline> lines;
    std::size_t droplets = 0;      // linked sets smaller than minPoints
    std::size_t dropletPoints = 0; // their members
    std::size_t strays = 0;        // chains of a single point left over inside a set

    static SurfacePolylines order(std::span<const Vector<2>> points, double linkDistance,
                                  std::size_t minPoints);

    //- Total length of the polylines (closing segments included).
    double length(std::span<const Vector<2>> points) const;
};

} // namespace mps
