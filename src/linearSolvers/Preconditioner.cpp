#include "linearSolvers/Preconditioner.hpp"

namespace mps {

std::unique_ptr<Preconditioner> Preconditioner::New(const Dictionary& solverDict,
                                                    const std::string& defaultName) {
    // A name (`preconditioner: AMG`) or a map with the name and coefficients (`preconditioner:
    // {type: AMG, strongThreshold: 0.5}`), as for kernels: both read the coefficients through
    // the file's record, so defaults are echoed and a misspelt coefficient is an unknown key.
    const Dictionary coeffs = solverDict.modelCoeffs("preconditioner");
    const auto& entry = solverDict.isDict("preconditioner")
                            ? coeffs.select<Registry>("type")
                            : solverDict.selectOrDefault<Registry>("preconditioner", defaultName);
    return entry.factory(coeffs);
}

} // namespace mps
