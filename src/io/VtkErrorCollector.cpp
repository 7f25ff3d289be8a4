#include "io/VtkErrorCollector.hpp"

#include <algorithm>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkObject.h>

namespace mps {

namespace {

//- VTK 9 messages read "ERROR: In ./IO/XML/vtkXMLReader.cxx, line 521\nvtkXMLUnstructuredGridReader
//  (0x55d1c0): Error parsing input file.\n\n"; the source location, class name and address mean
//  nothing to a user, the text after "): " is the message.
std::string cleanMessage(const char* text) {
    std::string message = text ? text : "";
    if (const auto address = message.find(" (0x"); address != std::string::npos) {
        if (const auto colon = message.find("): ", address); colon != std::string::npos) {
            message.erase(0, colon + 3);
        }
    }
    for (auto& c : message) {
        if (c == '\n' || c == '\t') {
            c = ' ';
        }
    }
    while (!message.empty() && message.back() == ' ') {
        message.pop_back();
    }
    return message;
}

//- The executive adds "Algorithm vtkX(0x..) returned failure for request: <dump>" after the
//  algorithm's own error; it only says that the error above happened.
bool isPipelineEcho(const std::string& message) {
    return message.find("returned failure for request") != std::string::npos;
}

} // namespace

struct VtkErrorCollector::Impl {
    vtkNew<vtkCallbackCommand> command;
};

VtkErrorCollector::VtkErrorCollector() : impl_(std::make_unique<Impl>()) {
    impl_->command->SetClientData(this);
    impl_->command->SetCallback(
        [](vtkObject*, unsigned long event, void* clientData, void* callData) {
            auto* self = static_cast<VtkErrorCollector*>(clientData);
            if (self == nullptr) {
                return;
            }
            auto message = cleanMessage(static_cast<const char*>(callData));
            if (event == vtkCommand::ErrorEvent) {
                self->errors_.push_back(std::move(message));
            } else {
                self->warnings_.push_back(std::move(message));
            }
        });
}

// A watched object that outlives the collector keeps the command alive; it must then not
// reach back into a destroyed collector.
VtkErrorCollector::~VtkErrorCollector() {
    impl_->command->SetClientData(nullptr);
}

void VtkErrorCollector::watch(vtkObject* object) {
    object->AddObserver(vtkCommand::ErrorEvent, impl_->command);
    object->AddObserver(vtkCommand::WarningEvent, impl_->command);
}

vtkCommand* VtkErrorCollector::command() {
    return impl_->command;
}

std::string VtkErrorCollector::errorText() const {
    std::vector<std::string> shown;
    for (const auto& e : errors_) {
        if (!isPipelineEcho(e) && std::find(shown.begin(), shown.end(), e) == shown.end()) {
            shown.push_back(e);
        }
    }
    if (shown.empty() && !errors_.empty()) {
        return "the VTK pipeline reported a failure";
    }
    std::string text;
    for (const auto& e : shown) {
        if (!text.empty()) {
            text += "; ";
        }
        text += e;
    }
    return text;
}

} // namespace mps
