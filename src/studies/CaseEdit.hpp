#pragma once

#include <filesystem>
#include <string>

namespace mps {

//- The dictionary file a case key names: "<dictionary>.<key path>" -> system/<dictionary>.yaml
//  or constant/<dictionary>.yaml (whichever the case has), with the key path after the first
//  dot ("mpsSolution.pressure.solver.type" -> system/mpsSolution.yaml, pressure.solver.type).
//  A key without a dot is the whole dictionary (path empty): its value replaces the file's
//  contents ("momentumTransport: {model: kEpsilon, initialK: 1e-5, ...}"). An error names the
//  dictionaries the case has when neither file exists.
struct CaseKey {
    std::filesystem::path file; // relative to the case
    std::string path;           // dotted path inside the file
    static CaseKey resolve(const std::filesystem::path& caseDir, const std::string& key);
};

//- Throws mps::Error unless every part of the key's path exists in its dictionary (the error
//  lists the keys there are where the path breaks off). Writes nothing.
void checkCaseKey(const std::filesystem::path& caseDir, const std::string& key);

//- Set the value of an existing key (the YAML scalar, list or map `value` replaces what is
//  there). The file is rewritten by the YAML emitter, so its comments are not kept: use it on
//  copies (mpsStudy's runs), not on a user's case.
void setCaseValue(const std::filesystem::path& caseDir, const std::string& key,
                  const std::string& value);

//- Copy a case for a new run: every entry of `source` except time directories other than the
//  earliest, postProcessing/, the folder `exclude` (a study's own output), logs (log.*), the
//  .pvd collection and hidden files. `target` must not exist.
void copyCaseForRun(const std::filesystem::path& source, const std::filesystem::path& target,
                    const std::filesystem::path& exclude);

} // namespace mps
