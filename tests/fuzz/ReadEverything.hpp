#pragma once

// What the fuzz targets do with one input file, shared with tests/unit/FuzzRegressionTest.cpp
// so that a saved crash input is replayed exactly as the fuzzer ran it. Header-only: the unit
// test executable compiles tests/unit/*.cpp only.
//
// Both functions let nothing but mps::Error escape when the readers are correct.

#include "core/Dictionary.hpp"
#include "core/Error.hpp"
#include "io/VtuReader.hpp"
#include "kernels/Kernel.hpp"

#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace mps::fuzz {

namespace detail {

// Bounds that keep one input fast: nesting is followed this deep, this many keys per level,
// this many keys in all (a list of a thousand dictionaries is read no further).
inline constexpr int maxDepth = 6;
inline constexpr std::size_t maxKeysPerLevel = 32;
inline constexpr std::size_t maxKeys = 500;

//- Run one reader; mps::Error is the expected way to reject bad input.
template <class F>
void tryRead(F&& read) {
    try {
        read();
    } catch (const Error&) {
    }
}

inline void readEverything(const Dictionary& dict, int depth, std::size_t& keysLeft);

//- Every typed read of one key. Most fail on any given value; each must fail cleanly.
inline void readKey(const Dictionary& dict, const std::string& key, int depth,
                    std::size_t& keysLeft) {
    static const std::array<std::string, 3> choices{"standard", "CMPS", "none"};
    tryRead([&] { (void)dict.location(key); });
    tryRead([&] { (void)dict.isDict(key); });
    tryRead([&] { (void)dict.get<double>(key); });
    tryRead([&] { (void)dict.get(key, Range::closed(0.0, 1.0)); });
    tryRead([&] { (void)dict.get<int>(key); });
    tryRead([&] { (void)dict.getInt(key, Range::atLeast(1)); });
    tryRead([&] { (void)dict.get<long>(key); });
    tryRead([&] { (void)dict.get<bool>(key); });
    tryRead([&] { (void)dict.get<std::string>(key); });
    tryRead([&] { (void)dict.get<Vector<2>>(key); });
    tryRead([&] { (void)dict.get<Vector<3>>(key); });
    tryRead([&] { (void)dict.get<std::vector<double>>(key); });
    tryRead([&] { (void)dict.get<std::vector<std::string>>(key); });
    tryRead([&] { (void)dict.getYamlList(key); });
    tryRead([&] { (void)dict.getChoice(key, choices); });
    tryRead([&] { (void)dict.select<Kernel::Registry>(key); });
    // A key one letter off: the "missing key, misspelt?" path.
    tryRead([&] { (void)dict.get<double>(key + "_"); });
    tryRead([&] { (void)dict.getOrDefault<double>(key + "_", 1.0); });
    if (depth >= maxDepth) {
        return;
    }
    // modelCoeffs gives the same map as subDict when the value is one: read it, not below it.
    tryRead([&] { (void)dict.modelCoeffs(key).keys(); });
    tryRead([&] { readEverything(dict.subDict(key), depth + 1, keysLeft); });
    tryRead([&] {
        for (const auto& item : dict.dictList(key)) {
            readEverything(item, depth + 1, keysLeft);
        }
    });
}

inline void readEverything(const Dictionary& dict, int depth, std::size_t& keysLeft) {
    tryRead([&] { (void)dict.location(); });
    const std::vector<std::string> keys = dict.keys();
    for (std::size_t k = 0; k < keys.size() && k < maxKeysPerLevel && keysLeft > 0; ++k) {
        --keysLeft;
        readKey(dict, keys[k], depth, keysLeft);
    }
    tryRead([&] { (void)dict.subDictOrEmpty("absent").get<double>("absent"); });
    tryRead([&] { (void)dict.dictListOrEmpty("absent"); });
}

} // namespace detail

//- Read a file as a dictionary the way the applications do, then every key with each of the
//  typed readers a solver uses, recursing into sub-dictionaries and lists of dictionaries.
//  Throws mps::Error when the file itself is rejected.
inline void readDictionaryEverywhere(const std::filesystem::path& file) {
    using detail::tryRead;
    const auto dict = Dictionary::fromFile(file, "fuzz.yaml");
    // Before any read every key is unknown; after reading one key the error lists it (and may
    // suggest it); after reading all of them, the whole tree is walked.
    tryRead([&] { dict.checkUnknownKeys(); });
    if (const auto keys = dict.keys(); !keys.empty()) {
        tryRead([&] { (void)dict.found(keys.front()); });
        tryRead([&] { dict.checkUnknownKeys(); });
    }
    std::size_t keysLeft = detail::maxKeys;
    detail::readEverything(dict, 0, keysLeft);
    tryRead([&] { dict.checkUnknownKeys(); });
    (void)dict.echo();
}

//- Read a file as a 2D particle set with its time. Throws mps::Error when it is rejected.
inline void readVtuParticles(const std::filesystem::path& file) {
    double time = 0.0;
    (void)readVtu<2>(file, &time).size();
}

} // namespace mps::fuzz
