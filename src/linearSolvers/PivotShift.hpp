#pragma once

#include "core/Error.hpp"
#include "core/Log.hpp"

#include <string_view>

namespace mps {

//- Breakdown guard shared by the incomplete Cholesky preconditioners (Manteuffel 1980).
//
//  An incomplete factor of an M-matrix always exists with positive pivots (Meijerink & van der
//  Vorst 1977), but other SPD matrices can give a pivot <= 0. Then the factorisation is
//  repeated for A + alpha diag(A) with alpha = 1e-3, 2e-3, 4e-3, ... until it succeeds: the
//  shifted matrix becomes an H-matrix, for which the factor exists, so this terminates (the
//  preconditioner is still SPD, only a worse approximation; PCG stays exact). A warning is
//  logged the first time per preconditioner; the shift stays readable through shift().
//
//  tryFactor(alpha) returns false on a pivot <= pivotTolerance * (1 + alpha) A_ii.
template <class TryFactor>
double factorWithShift(TryFactor&& tryFactor, std::string_view name, bool& warned) {
    if (tryFactor(0.0)) {
        return 0.0;
    }
    for (double alpha = 1e-3; alpha <= 1e3; alpha *= 2.0) {
        if (tryFactor(alpha)) {
            if (!warned) {
                Log::warning("preconditioner {}: non-positive pivot (the matrix is not an "
                             "M-matrix); factored A + {:g} diag(A) instead",
                             name, alpha);
                warned = true;
            }
            return alpha;
        }
    }
    throw Error(fmt::format("preconditioner {}: incomplete factorisation fails even for "
                            "A + 1000 diag(A); the matrix is far from positive definite",
                            name));
}

//- Relative pivot size below which the factorisation is treated as broken down. For the PPE the
//  smallest pivot is above the smallest eigenvalue, about 4e-6 A_ii at 10^6 particles.
inline constexpr double pivotTolerance = 1e-12;

} // namespace mps
