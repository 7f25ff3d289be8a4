#pragma once

#include "core/Types.hpp"

#include <filesystem>
#include <vector>

namespace mps {

//- Polylines as a VTK XML poly data file (.vtp), for ParaView to draw over the particles (e.g.
//  the free-surface profile). Each polyline is one VTK_POLY_LINE cell; a closed one repeats its
//  first point at the end. Cell data: `closed` (UInt8). Field data: TimeValue. Points are 3D
//  (z = 0 for 2D input). Written atomically (writeFileAtomically), raw appended Float64 as the
//  .vtu files; throws mps::Error naming the file on failure.
struct VtpPolyline {
    std::vector<Vector<3>> points;
    bool closed = false;
};

void writeVtpPolylines(const std::filesystem::path& file, const std::vector<VtpPolyline>& lines,
                       double time);

//- The polylines of a .vtp file written by writeVtpPolylines (a closed line's repeated first
//  point removed again), and its TimeValue in `time` if given. Throws mps::Error naming the
//  file when VTK cannot read it.
std::vector<VtpPolyline> readVtpPolylines(const std::filesystem::path& file,
                                          double* time = nullptr);

} // namespace mps
