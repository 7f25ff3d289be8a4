#include "linearSolvers/AMGPreconditioner.hpp"

#include "core/Error.hpp"
#include "linearSolvers/HypreSession.hpp"
#include "linearSolvers/SparseOps.hpp"

#include <HYPRE.h>
#include <HYPRE_parcsr_ls.h>
#include <array>
#include <fmt/core.h>
#include <mpi.h>
#include <numeric>
#include <type_traits>
#include <vector>

namespace mps {

static_assert(std::is_same_v<HYPRE_Complex, double>, "hypre must be built with double values");

namespace {

// Names in the dictionary, in the order of the enums, and hypre's codes for them (hypre
// reference manual: HYPRE_BoomerAMGSetCoarsenType, SetInterpType, SetCycleRelaxType).
const std::array<std::string, 3> coarseningNames{"HMIS", "PMIS", "Falgout"};
constexpr std::array<int, 3> coarseningCodes{10, 8, 6};
const std::array<std::string, 4> interpolationNames{"extendedI", "standard", "classical", "direct"};
constexpr std::array<int, 4> interpolationCodes{6, 8, 0, 3};
const std::array<std::string, 3> smootherNames{"symmetricGaussSeidel", "l1GaussSeidel", "l1Jacobi"};
// {down, up}: forward then backward Gauss-Seidel (hybrid 3/4, l1 13/14: the same as 3/4 on one
// process, where no row couples to another process), or l1-Jacobi both ways.
constexpr std::array<std::array<int, 2>, 3> smootherCodes{{{3, 4}, {13, 14}, {18, 18}}};
constexpr int gaussianElimination = 9; // coarsest level: exact solve

template <class Enum, std::size_t N>
Enum readChoice(const Dictionary& coeffs, const std::string& key,
                const std::array<std::string, N>& names, Enum defaultValue) {
    const std::string value =
        coeffs.getChoiceOrDefault(key, names, names[static_cast<std::size_t>(defaultValue)]);
    for (std::size_t k = 0; k < N; ++k) {
        if (names[k] == value) {
            return static_cast<Enum>(k);
        }
    }
    return defaultValue; // unreachable: getChoice accepts only the names
}

// hypre reports errors through return codes and a global flag: turn one into an Error.
void check(HYPRE_Int code, const char* call) {
    if (code == 0) {
        return;
    }
    std::array<char, 256> text{};
    HYPRE_DescribeError(code, text.data());
    HYPRE_ClearAllErrors();
    throw Error(
        fmt::format("PCG(AMG): hypre's {} failed: {} (error code {})", call, text.data(), code));
}

} // namespace

AMGPreconditioner::Settings AMGPreconditioner::Settings::read(const Dictionary& coeffs) {
    Settings s;
    s.coarsening = readChoice(coeffs, "coarsening", coarseningNames, s.coarsening);
    s.interpolation = readChoice(coeffs, "interpolation", interpolationNames, s.interpolation);
    s.smoother = readChoice(coeffs, "smoother", smootherNames, s.smoother);
    s.strongThreshold =
        coeffs.getOrDefault("strongThreshold", s.strongThreshold, Range{0.0, 1.0, true, true});
    s.sweeps = coeffs.getIntOrDefault("sweeps", s.sweeps, Range::atLeast(1));
    s.cycles = coeffs.getIntOrDefault("cycles", s.cycles, Range::atLeast(1));
    return s;
}

struct AMGPreconditioner::Hypre {
    HYPRE_IJMatrix matrix = nullptr;
    HYPRE_IJVector rhs = nullptr;
    HYPRE_IJVector solution = nullptr;
    HYPRE_Solver amg = nullptr;
    HYPRE_ParCSRMatrix parMatrix = nullptr;
    HYPRE_ParVector parRhs = nullptr;
    HYPRE_ParVector parSolution = nullptr;
    // Row lengths, row and column numbers in hypre's integer types, and 0 .. n-1 for the vectors.
    std::vector<HYPRE_Int> rowLength;
    std::vector<HYPRE_Int> zeros;
    std::vector<HYPRE_BigInt> rows;
    std::vector<HYPRE_BigInt> cols;

    void release() {
        // An object that outlives main (a static) is destroyed after HypreSession has finalised
        // MPI and hypre: then hypre can no longer free it (its destroy calls MPI_Comm_free), and
        // the process is ending anyway.
        int finalized = 0;
        MPI_Finalized(&finalized);
        if (finalized != 0) {
            amg = nullptr;
            matrix = nullptr;
            rhs = solution = nullptr;
            return;
        }
        // Destroy calls only free memory; their codes carry nothing to act on in a destructor.
        if (amg != nullptr) {
            HYPRE_BoomerAMGDestroy(amg);
        }
        if (matrix != nullptr) {
            HYPRE_IJMatrixDestroy(matrix);
        }
        if (rhs != nullptr) {
            HYPRE_IJVectorDestroy(rhs);
        }
        if (solution != nullptr) {
            HYPRE_IJVectorDestroy(solution);
        }
        amg = nullptr;
        matrix = nullptr;
        rhs = solution = nullptr;
        parMatrix = nullptr;
        parRhs = parSolution = nullptr;
        HYPRE_ClearAllErrors();
    }

    ~Hypre() { release(); }
};

AMGPreconditioner::AMGPreconditioner(const Settings& settings)
    : settings_(settings), hypre_(std::make_unique<Hypre>()) {
    if (!(settings.strongThreshold > 0.0 && settings.strongThreshold < 1.0) ||
        settings.sweeps < 1 || settings.cycles < 1) {
        throw Error(fmt::format("AMG preconditioner: strongThreshold {} must be in (0, 1), "
                                "sweeps {} and cycles {} at least 1",
                                settings.strongThreshold, settings.sweeps, settings.cycles));
    }
}

AMGPreconditioner::~AMGPreconditioner() = default;

void AMGPreconditioner::update(const SparseMatrix& A) {
    Eigen::VectorXi diagonal;
    sparseOps::diagonalPositions(A, diagonal, "PCG(AMG)");
    HypreSession::acquire();
    Hypre& h = *hypre_;
    h.release(); // the pattern changes every step: a new matrix and hierarchy each time

    const int n = static_cast<int>(A.rows());
    const int* outer = A.outerIndexPtr();
    h.rowLength.resize(n);
    h.zeros.assign(n, 0);
    h.rows.resize(n);
    std::iota(h.rows.begin(), h.rows.end(), HYPRE_BigInt{0});
    for (int i = 0; i < n; ++i) {
        h.rowLength[i] = outer[i + 1] - outer[i];
    }
    h.cols.assign(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros());

    // The whole matrix on one process: rows and columns 0 .. n-1 (hypre's bounds are inclusive).
    const HYPRE_BigInt last = n - 1;
    check(HYPRE_IJMatrixCreate(MPI_COMM_SELF, 0, last, 0, last, &h.matrix), "IJMatrixCreate");
    check(HYPRE_IJMatrixSetObjectType(h.matrix, HYPRE_PARCSR), "IJMatrixSetObjectType");
    check(HYPRE_IJMatrixSetDiagOffdSizes(h.matrix, h.rowLength.data(), h.zeros.data()),
          "IJMatrixSetDiagOffdSizes");
    check(HYPRE_IJMatrixInitialize(h.matrix), "IJMatrixInitialize");
    check(HYPRE_IJMatrixSetValues(h.matrix, n, h.rowLength.data(), h.rows.data(), h.cols.data(),
                                  A.valuePtr()),
          "IJMatrixSetValues");
    check(HYPRE_IJMatrixAssemble(h.matrix), "IJMatrixAssemble");
    void* object = nullptr;
    check(HYPRE_IJMatrixGetObject(h.matrix, &object), "IJMatrixGetObject");
    h.parMatrix = static_cast<HYPRE_ParCSRMatrix>(object);

    for (HYPRE_IJVector* v : {&h.rhs, &h.solution}) {
        check(HYPRE_IJVectorCreate(MPI_COMM_SELF, 0, last, v), "IJVectorCreate");
        check(HYPRE_IJVectorSetObjectType(*v, HYPRE_PARCSR), "IJVectorSetObjectType");
        check(HYPRE_IJVectorInitialize(*v), "IJVectorInitialize");
        check(HYPRE_IJVectorAssemble(*v), "IJVectorAssemble");
    }
    check(HYPRE_IJVectorGetObject(h.rhs, &object), "IJVectorGetObject");
    h.parRhs = static_cast<HYPRE_ParVector>(object);
    check(HYPRE_IJVectorGetObject(h.solution, &object), "IJVectorGetObject");
    h.parSolution = static_cast<HYPRE_ParVector>(object);

    const Settings& s = settings_;
    const auto smoother = smootherCodes[static_cast<std::size_t>(s.smoother)];
    check(HYPRE_BoomerAMGCreate(&h.amg), "BoomerAMGCreate");
    HYPRE_BoomerAMGSetPrintLevel(h.amg, 0);
    HYPRE_BoomerAMGSetCoarsenType(h.amg, coarseningCodes[static_cast<std::size_t>(s.coarsening)]);
    HYPRE_BoomerAMGSetInterpType(h.amg,
                                 interpolationCodes[static_cast<std::size_t>(s.interpolation)]);
    HYPRE_BoomerAMGSetPMaxElmts(h.amg, 4);
    HYPRE_BoomerAMGSetStrongThreshold(h.amg, s.strongThreshold);
    HYPRE_BoomerAMGSetRestriction(h.amg, 0); // R = P^T: Galerkin, symmetric
    HYPRE_BoomerAMGSetCycleType(h.amg, 1);   // V-cycle
    HYPRE_BoomerAMGSetRelaxOrder(h.amg, 0);  // lexicographic: the up sweep reverses the down one
    HYPRE_BoomerAMGSetCycleRelaxType(h.amg, smoother[0], 1);
    HYPRE_BoomerAMGSetCycleRelaxType(h.amg, smoother[1], 2);
    HYPRE_BoomerAMGSetCycleRelaxType(h.amg, gaussianElimination, 3);
    HYPRE_BoomerAMGSetCycleNumSweeps(h.amg, s.sweeps, 1);
    HYPRE_BoomerAMGSetCycleNumSweeps(h.amg, s.sweeps, 2);
    HYPRE_BoomerAMGSetCycleNumSweeps(h.amg, 1, 3);
    HYPRE_BoomerAMGSetMaxIter(h.amg, s.cycles); // a fixed number of cycles ...
    HYPRE_BoomerAMGSetTol(h.amg, 0.0);          // ... never a residual test: M^-1 stays linear
    check(HYPRE_GetError(), "BoomerAMGSet*");
    check(HYPRE_BoomerAMGSetup(h.amg, h.parMatrix, h.parRhs, h.parSolution), "BoomerAMGSetup");
}

void AMGPreconditioner::apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const {
    Hypre& h = *hypre_;
    if (h.amg == nullptr) {
        throw Error("PCG(AMG): apply() before update()");
    }
    const int n = static_cast<int>(r.size());
    check(HYPRE_IJVectorSetValues(h.rhs, n, h.rows.data(), r.data()), "IJVectorSetValues");
    check(HYPRE_ParVectorSetConstantValues(h.parSolution, 0.0), "ParVectorSetConstantValues");
    check(HYPRE_BoomerAMGSolve(h.amg, h.parMatrix, h.parRhs, h.parSolution), "BoomerAMGSolve");
    check(HYPRE_IJVectorGetValues(h.solution, n, h.rows.data(), z.data()), "IJVectorGetValues");
}

namespace {

RegisterModel<Preconditioner::Registry> registerAMG{
    {"AMG",
     {},
     "algebraic multigrid, one hypre BoomerAMG V-cycle per apply (HMIS, direct interpolation, "
     "symmetric Gauss-Seidel)",
     [](const Dictionary& coeffs) -> std::unique_ptr<Preconditioner> {
         return std::make_unique<AMGPreconditioner>(AMGPreconditioner::Settings::read(coeffs));
     }}};

} // namespace

} // namespace mps
