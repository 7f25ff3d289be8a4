#include "kernels/Kernel.hpp"

namespace mps {

std::unique_ptr<Kernel> Kernel::New(const Dictionary& schemes) {
    // Both forms read their coefficients through the file's own record, so defaults are echoed
    // with the rest of the file and a misspelt coefficient fails the unknown-key check.
    const Dictionary coeffs = schemes.modelCoeffs("kernel");
    const auto& entry = schemes.isDict("kernel") ? coeffs.select<Registry>("type")
                                                 : schemes.select<Registry>("kernel");
    return entry.factory(coeffs);
}

} // namespace mps
