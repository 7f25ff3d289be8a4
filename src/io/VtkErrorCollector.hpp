#pragma once

#include <memory>
#include <string>
#include <vector>

// Forward declarations only: this header stays free of VTK includes.
class vtkCommand;
class vtkObject;

namespace mps {

//- Collects the error and warning messages VTK objects report, instead of letting VTK print
//  them to its output window. VTK algorithms signal most failures only this way (Update()
//  returns normally, Write() returns 0), so the io code checks failed() and turns the
//  messages into an mps::Error.
class VtkErrorCollector {
public:
    VtkErrorCollector();
    ~VtkErrorCollector();
    VtkErrorCollector(const VtkErrorCollector&) = delete;
    VtkErrorCollector& operator=(const VtkErrorCollector&) = delete;

    //- Observe ErrorEvent and WarningEvent of `object`.
    void watch(vtkObject* object);

    //- The command to hand to VTK setters such as vtkXMLReader::SetParserErrorObserver.
    vtkCommand* command();

    bool failed() const { return !errors_.empty(); }
    const std::vector<std::string>& errors() const { return errors_; }
    const std::vector<std::string>& warnings() const { return warnings_; }

    //- The distinct errors joined by "; ", without VTK's source location and "ClassName
    //  (0x...): " prefixes, and without the executive's echo of an algorithm's failure.
    std::string errorText() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    std::vector<std::string> errors_;
    std::vector<std::string> warnings_;
};

} // namespace mps
