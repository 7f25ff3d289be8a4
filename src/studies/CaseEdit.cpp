#include "studies/CaseEdit.hpp"

#include "core/Error.hpp"
#include "io/TimeName.hpp"

#include <fmt/core.h>
#include <fstream>
#include <sstream>
#include <vector>
#include <yaml-cpp/yaml.h>

namespace fs = std::filesystem;

namespace mps {

namespace {

std::vector<std::string> split(const std::string& path) {
    std::vector<std::string> parts;
    std::stringstream in(path);
    for (std::string part; std::getline(in, part, '.');) {
        parts.push_back(part);
    }
    return parts;
}

std::string keysOf(const YAML::Node& map) {
    std::string out;
    for (const auto& kv : map) {
        out += (out.empty() ? "" : ", ") + kv.first.Scalar();
    }
    return out.empty() ? "none" : out;
}

YAML::Node load(const fs::path& caseDir, const CaseKey& key) {
    try {
        return YAML::LoadFile((caseDir / key.file).string());
    } catch (const YAML::Exception& e) {
        throw Error(fmt::format("{}: {}", key.file.string(), e.what()));
    }
}

// The map that holds the last part of the key's path; an error where the path breaks off.
// (yaml-cpp: assigning a Node to a Node writes into the tree, so the walk rebinds with reset().)
YAML::Node parentOf(const YAML::Node& root, const CaseKey& key, const std::string& fullKey) {
    YAML::Node node;
    node.reset(root);
    YAML::Node parent;
    std::string walked;
    for (const auto& part : split(key.path)) {
        const YAML::Node& lookup = node; // const operator[]: never inserts the key
        if (!lookup.IsMap() || !lookup[part]) {
            throw Error(fmt::format("case key '{}': {} has no key '{}'; keys there: {}", fullKey,
                                    key.file.string(), walked.empty() ? part : walked + "." + part,
                                    node.IsMap() ? keysOf(node) : "none (not a dictionary)"));
        }
        walked += (walked.empty() ? "" : ".") + part;
        parent.reset(node);
        node.reset(lookup[part]);
    }
    return parent;
}

std::string lastPart(const CaseKey& key) {
    return key.path.substr(key.path.rfind('.') == std::string::npos ? 0 : key.path.rfind('.') + 1);
}

} // namespace

CaseKey CaseKey::resolve(const fs::path& caseDir, const std::string& key) {
    const auto dot = key.find('.');
    if (key.empty() || dot == 0 || (dot != std::string::npos && dot + 1 == key.size())) {
        throw Error(fmt::format("case key '{}': expected '<dictionary>.<key>' (e.g. "
                                "'mpsSchemes.kernel') or a whole '<dictionary>'",
                                key));
    }
    const std::string dictionary = key.substr(0, dot);
    for (const char* folder : {"system", "constant"}) {
        const fs::path file = fs::path(folder) / (dictionary + ".yaml");
        if (fs::is_regular_file(caseDir / file)) {
            return {file, dot == std::string::npos ? "" : key.substr(dot + 1)};
        }
    }
    std::string known;
    for (const char* folder : {"system", "constant"}) {
        if (fs::is_directory(caseDir / folder)) {
            for (const auto& entry : fs::directory_iterator(caseDir / folder)) {
                if (entry.path().extension() == ".yaml") {
                    known += (known.empty() ? "" : ", ") + entry.path().stem().string();
                }
            }
        }
    }
    throw Error(fmt::format("case key '{}': the case has no system/{}.yaml nor constant/{}.yaml; "
                            "its dictionaries: {}",
                            key, dictionary, dictionary, known.empty() ? "none" : known));
}

void checkCaseKey(const fs::path& caseDir, const std::string& key) {
    const CaseKey k = CaseKey::resolve(caseDir, key);
    parentOf(load(caseDir, k), k, key);
}

void setCaseValue(const fs::path& caseDir, const std::string& key, const std::string& value) {
    const CaseKey k = CaseKey::resolve(caseDir, key);
    YAML::Node root = load(caseDir, k);
    YAML::Node parent = parentOf(root, k, key);
    try {
        if (k.path.empty()) {
            // The whole dictionary: a map replaces the file's contents.
            root.reset(YAML::Load(value));
            if (!root.IsMap()) {
                throw Error(fmt::format("case key '{}': a whole dictionary takes a map, not '{}'",
                                        key, value));
            }
        } else {
            parent[lastPart(k)] = YAML::Load(value);
        }
    } catch (const YAML::Exception& e) {
        throw Error(fmt::format("case key '{}': value '{}' is not YAML: {}", key, value, e.what()));
    }
    YAML::Emitter out;
    out << root;
    std::ofstream file(caseDir / k.file, std::ios::trunc);
    file << "# written by mpsStudy: " << key << " = " << value << "\n" << out.c_str() << "\n";
    if (!file) {
        throw Error(fmt::format("cannot write {}", (caseDir / k.file).string()));
    }
}

void copyCaseForRun(const fs::path& source, const fs::path& target, const fs::path& exclude) {
    if (fs::exists(target)) {
        throw Error(fmt::format("{} exists already", target.string()));
    }
    const auto times = listTimeDirectories(source, "");
    const fs::path earliest = times.empty() ? fs::path() : times.front().second;
    const fs::path excluded = fs::weakly_canonical(exclude);
    fs::create_directories(target);
    for (const auto& entry : fs::directory_iterator(source)) {
        const std::string name = entry.path().filename().string();
        const bool isTime = parseTimeName(name).has_value() && entry.is_directory();
        if (name.starts_with(".") || name.starts_with("log.") || name == "postProcessing" ||
            entry.path().extension() == ".pvd" || (isTime && entry.path() != earliest) ||
            fs::weakly_canonical(entry.path()) == excluded) {
            continue;
        }
        fs::copy(entry.path(), target / name, fs::copy_options::recursive);
    }
}

} // namespace mps
