#include "io/VtpPolylines.hpp"

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"
#include "io/VtkErrorCollector.hpp"

#include <fmt/core.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

namespace mps {

void writeVtpPolylines(const std::filesystem::path& file, const std::vector<VtpPolyline>& lines,
                       double time) {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    vtkNew<vtkCellArray> cells;
    vtkNew<vtkUnsignedCharArray> closed;
    closed->SetName("closed");
    for (const auto& line : lines) {
        const vtkIdType first = points->GetNumberOfPoints();
        for (const auto& p : line.points) {
            points->InsertNextPoint(p.x(), p.y(), p.z());
        }
        const auto count = static_cast<vtkIdType>(line.points.size());
        cells->InsertNextCell(count + (line.closed && count > 0 ? 1 : 0));
        for (vtkIdType k = 0; k < count; ++k) {
            cells->InsertCellPoint(first + k);
        }
        if (line.closed && count > 0) {
            cells->InsertCellPoint(first);
        }
        closed->InsertNextValue(line.closed ? 1 : 0);
    }
    vtkNew<vtkPolyData> data;
    data->SetPoints(points);
    data->SetLines(cells);
    data->GetCellData()->AddArray(closed);
    vtkNew<vtkDoubleArray> timeValue;
    timeValue->SetName("TimeValue");
    timeValue->InsertNextValue(time);
    data->GetFieldData()->AddArray(timeValue);

    writeFileAtomically(file, [&](const std::filesystem::path& tmp) {
        VtkErrorCollector errors;
        vtkNew<vtkXMLPolyDataWriter> writer;
        errors.watch(writer);
        errors.watch(writer->GetExecutive());
        writer->SetInputData(data);
        writer->SetFileName(tmp.c_str());
        writer->SetDataModeToAppended();
        writer->EncodeAppendedDataOff();
        writer->SetCompressorTypeToNone();
        writer->SetHeaderTypeToUInt64();
        if (writer->Write() != 1 || errors.failed()) {
            throw Error(errors.failed() ? errors.errorText() : "VTK poly data writer failed");
        }
    });
}

std::vector<VtpPolyline> readVtpPolylines(const std::filesystem::path& file, double* time) {
    if (!std::filesystem::is_regular_file(file)) {
        throw Error(fmt::format("cannot read '{}': no such file", file.string()));
    }
    VtkErrorCollector errors;
    vtkNew<vtkXMLPolyDataReader> reader;
    errors.watch(reader);
    errors.watch(reader->GetExecutive());
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkPolyData* data = reader->GetOutput();
    if (errors.failed() || data == nullptr) {
        throw Error(fmt::format("cannot read '{}': {}", file.string(),
                                errors.failed() ? errors.errorText() : "VTK reader failed"));
    }
    auto* closed = data->GetCellData()->GetArray("closed");
    std::vector<VtpPolyline> lines;
    vtkCellArray* cells = data->GetLines();
    vtkNew<vtkIdList> ids;
    cells->InitTraversal();
    for (vtkIdType c = 0; cells->GetNextCell(ids); ++c) {
        VtpPolyline line;
        line.closed = closed != nullptr && closed->GetTuple1(c) != 0.0;
        const vtkIdType count = ids->GetNumberOfIds() - (line.closed ? 1 : 0);
        for (vtkIdType k = 0; k < count; ++k) {
            double p[3];
            data->GetPoint(ids->GetId(k), p);
            line.points.emplace_back(p[0], p[1], p[2]);
        }
        lines.push_back(std::move(line));
    }
    if (time != nullptr) {
        auto* value = data->GetFieldData()->GetArray("TimeValue");
        *time = value != nullptr && value->GetNumberOfTuples() > 0 ? value->GetTuple1(0) : 0.0;
    }
    return lines;
}

} // namespace mps
