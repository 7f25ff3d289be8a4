#pragma once

#include "linearSolvers/CsrMatrix.hpp"

#include <cstdint>
#include <vector>

namespace mps {

//- The coarsening of smoothed-aggregation multigrid (Vanek, Mandel & Brezina 1996, "Algebraic
//  multigrid by smoothed aggregation for second and fourth order elliptic problems", Computing
//  56): strong connections, aggregates and the smoothed prolongator of one level.
//
//  A_ij (i != j) is strong when |A_ij| >= threshold sqrt(A_ii A_jj) (their eq 3.1). The
//  aggregates are built by their three passes, in row order (so deterministic): (1) a row whose
//  strong neighbours are all free forms an aggregate with them; (2) a free row joins the first-
//  pass aggregate of its strongest neighbour; (3) what is left forms aggregates with its free
//  strong neighbours (a row without strong neighbours is an aggregate of its own).
//
//  Prolongator: P = (I - omega D_F^-1 A_F) P_tent (their eq 3.4 with the filtered matrix of their
//  section 4), P_tent the aggregates' indicator (the constant, the near null space of the
//  pressure Laplacian), A_F the strong part of A with the weak connections added to the diagonal
//  (so its row sums are A's), omega = 4 / (3 lambda_max(D_F^-1 A_F)).
struct Aggregation {
    std::vector<int> aggregateOf; // per row of A
    int aggregates = 0;

    //- Aggregates of A at this strength threshold; filtered receives A_F.
    void build(const CsrView& A, const std::vector<double>& diagonal, double threshold,
               CsrMatrix& filtered);

    //- P (A's rows x aggregates) from A_F of build() (which it overwrites); work and scratch are
    //  the caller's buffers, reused between calls.
    void prolongator(CsrMatrix& filtered, CsrMatrix& tentative, CsrMatrix& P,
                     std::vector<double>& work, ProductScratch& scratch) const;

private:
    std::vector<double> rootDiagonal_; // sqrt(A_ii)
    std::vector<std::uint8_t> strong_; // per entry of A
};

} // namespace mps
