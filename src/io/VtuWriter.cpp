#include "io/VtuWriter.hpp"

#include "io/AtomicFile.hpp"
#include "io/VtkErrorCollector.hpp"
#include "io/VtuArrayNames.hpp"

#include <set>
#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

namespace mps {

namespace {

//- Copy Dim-component vectors into a 3-component array, z = 0 in 2D (VTK vectors are 3D).
template <int Dim>
void fillVectors(vtkDoubleArray* array, const std::vector<Vector<Dim>>& values) {
    array->SetNumberOfComponents(3);
    array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
    double* out = array->GetPointer(0);
    for (const auto& v : values) {
        for (int d = 0; d < 3; ++d) {
            *out++ = d < Dim ? v[d] : 0.0;
        }
    }
}

void addVectorArray(vtkPointData* data, const std::string& name, auto const& values) {
    vtkNew<vtkDoubleArray> array;
    array->SetName(name.c_str());
    fillVectors(array.GetPointer(), values);
    data->AddArray(array);
}

void addScalarArray(vtkPointData* data, const std::string& name,
                    const std::vector<double>& values) {
    vtkNew<vtkDoubleArray> array;
    array->SetName(name.c_str());
    array->SetNumberOfComponents(1);
    array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
    std::copy(values.begin(), values.end(), array->GetPointer(0));
    data->AddArray(array);
}

//- The reader must be able to tell every array apart, and a set whose arrays were resized
//  by hand to different lengths would give a file VTK cannot read back.
template <int Dim>
void checkSet(const std::filesystem::path& file, const ParticleSet<Dim>& set) {
    auto bad = [&](const std::string& why) {
        return Error(fmt::format("cannot write '{}': {}", file.string(), why));
    };
    const auto n = set.size();
    auto checkLength = [&](const std::string& name, std::size_t length) {
        if (length != n) {
            throw bad(
                fmt::format("particle field '{}' has {} values for {} particles", name, length, n));
        }
    };
    checkLength(vtuVelocityName, set.velocities().size());
    checkLength(vtuPressureName, set.pressure().size());
    checkLength(vtuNumberDensityName, set.numberDensity().size());
    checkLength(vtuKindName, set.kinds().size());

    std::set<std::string> used(vtuRequiredArrays.begin(), vtuRequiredArrays.end());
    auto claim = [&](const std::string& name, std::size_t length) {
        if (name.empty() || !used.insert(name).second) {
            throw bad(fmt::format("particle field name '{}' is empty or clashes with another "
                                  "array",
                                  name));
        }
        checkLength(name, length);
    };
    for (const auto& name : set.scalarFieldNames()) {
        claim(name, set.scalarField(name).size());
    }
    for (const auto& name : set.vectorFieldNames()) {
        claim(name, set.vectorField(name).size());
    }
}

template <int Dim>
vtkSmartPointer<vtkUnstructuredGrid> makeGrid(const ParticleSet<Dim>& set, double time) {
    const auto n = static_cast<vtkIdType>(set.size());
    auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();

    vtkNew<vtkDoubleArray> coordinates;
    fillVectors(coordinates.GetPointer(), set.positions());
    vtkNew<vtkPoints> points;
    points->SetData(coordinates);
    grid->SetPoints(points);

    // One vertex cell per particle: without cells ParaView shows nothing in the default
    // Surface representation.
    vtkNew<vtkIdTypeArray> offsets;
    vtkNew<vtkIdTypeArray> connectivity;
    offsets->SetNumberOfTuples(n + 1);
    connectivity->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i) {
        offsets->SetValue(i, i);
        connectivity->SetValue(i, i);
    }
    offsets->SetValue(n, n);
    vtkNew<vtkCellArray> cells;
    cells->SetData(offsets, connectivity);
    grid->SetCells(VTK_VERTEX, cells);

    auto* pointData = grid->GetPointData();
    addVectorArray(pointData, vtuVelocityName, set.velocities());
    addScalarArray(pointData, vtuPressureName, set.pressure());
    addScalarArray(pointData, vtuNumberDensityName, set.numberDensity());
    vtkNew<vtkUnsignedCharArray> kind;
    kind->SetName(vtuKindName);
    kind->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i) {
        kind->SetValue(i, static_cast<unsigned char>(set.kinds()[static_cast<std::size_t>(i)]));
    }
    pointData->AddArray(kind);
    for (const auto& name : set.scalarFieldNames()) {
        addScalarArray(pointData, name, set.scalarField(name));
    }
    for (const auto& name : set.vectorFieldNames()) {
        addVectorArray(pointData, name, set.vectorField(name));
    }

    vtkNew<vtkDoubleArray> timeValue;
    timeValue->SetName(vtuTimeValueName);
    timeValue->SetNumberOfTuples(1);
    timeValue->SetValue(0, time);
    vtkNew<vtkIntArray> dimension;
    dimension->SetName(vtuDimensionName);
    dimension->SetNumberOfTuples(1);
    dimension->SetValue(0, Dim);
    grid->GetFieldData()->AddArray(timeValue);
    grid->GetFieldData()->AddArray(dimension);
    return grid;
}

} // namespace

template <int Dim>
void writeVtu(const std::filesystem::path& file, const ParticleSet<Dim>& set, double time) {
    checkSet(file, set);
    auto grid = makeGrid(set, time);
    writeFileAtomically(file, [&](const std::filesystem::path& tmp) {
        VtkErrorCollector errors;
        vtkNew<vtkXMLUnstructuredGridWriter> writer;
        errors.watch(writer);
        errors.watch(writer->GetExecutive());
        writer->SetInputData(grid);
        writer->SetFileName(tmp.c_str());
        // Raw appended binary without compression: the fastest write, and doubles of a
        // flow field hardly compress anyway. 64-bit headers lift the 4 GiB-per-array limit.
        writer->SetDataModeToAppended();
        writer->EncodeAppendedDataOff();
        writer->SetCompressorTypeToNone();
        writer->SetHeaderTypeToUInt64();
        const int ok = writer->Write();
        if (ok != 1 || errors.failed()) {
            throw Error(errors.failed() ? errors.errorText() : "VTK writer failed");
        }
    });
}

template void writeVtu<2>(const std::filesystem::path&, const ParticleSet<2>&, double);
template void writeVtu<3>(const std::filesystem::path&, const ParticleSet<3>&, double);

} // namespace mps
