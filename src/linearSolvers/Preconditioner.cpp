#include "linearSolvers/Preconditioner.hpp"

namespace mps {

std::unique_ptr<Preconditioner> Preconditioner::New(const Dictionary& solverDict,
                                                    const std::string& defaultName) {
    return solverDict.selectOrDefault<Registry>("preconditioner", defaultName).factory(solverDict);
}

} // namespace mps
