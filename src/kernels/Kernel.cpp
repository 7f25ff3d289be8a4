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

std::unique_ptr<Kernel> Kernel::NewOrDefault(const Dictionary& dict,
                                             const std::string& defaultName) {
    if (dict.found("kernel")) {
        return New(dict);
    }
    return dict.selectOrDefault<Registry>("kernel", defaultName)
        .factory(dict.modelCoeffs("kernel"));
}

} // namespace mps
