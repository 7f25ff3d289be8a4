#include "io/VtuReader.hpp"

#include "core/Log.hpp"
#include "io/VtkErrorCollector.hpp"
#include "io/VtuArrayNames.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <fstream>
#include <optional>
#include <string>
#include <system_error>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLUnstructuredGridReader.h>

namespace mps {

namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& message) {
    throw Error(fmt::format("cannot read '{}': {}", file.string(), message));
}

//- All values of an array, tuple by tuple, as doubles (exact for Float64 and every integer
//  type up to 32 bits).
std::vector<double> valuesOf(vtkDataArray* array) {
    const auto count =
        static_cast<std::size_t>(array->GetNumberOfTuples() * array->GetNumberOfComponents());
    std::vector<double> values(count);
    if (auto* doubles = vtkDoubleArray::FastDownCast(array); doubles && count > 0) {
        std::copy_n(doubles->GetPointer(0), count, values.begin());
        return values;
    }
    const int components = array->GetNumberOfComponents();
    for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i) {
        for (int c = 0; c < components; ++c) {
            values[static_cast<std::size_t>(i * components + c)] = array->GetComponent(i, c);
        }
    }
    return values;
}

//- 3-component values -> Dim-vectors (z dropped in 2D).
template <int Dim>
void toVectors(const std::vector<double>& values, std::vector<Vector<Dim>>& out) {
    out.resize(values.size() / 3);
    for (std::size_t i = 0; i < out.size(); ++i) {
        for (int d = 0; d < Dim; ++d) {
            out[i][d] = values[3 * i + static_cast<std::size_t>(d)];
        }
    }
}

vtkDataArray* requiredArray(const std::filesystem::path& file, vtkPointData* data, const char* name,
                            int components, vtkIdType tuples) {
    vtkDataArray* array = data->GetArray(name);
    if (array == nullptr) {
        fail(file, fmt::format("point data array '{}' is missing", name));
    }
    if (array->GetNumberOfComponents() != components || array->GetNumberOfTuples() != tuples) {
        fail(file, fmt::format("point data array '{}' has {} x {} values, expected {} x {}", name,
                               array->GetNumberOfTuples(), array->GetNumberOfComponents(), tuples,
                               components));
    }
    return array;
}

bool isRequired(const char* name) {
    return std::any_of(vtuRequiredArrays.begin(), vtuRequiredArrays.end(),
                       [&](const char* r) { return std::strcmp(r, name) == 0; });
}

template <int Dim>
void checkDimension(const std::filesystem::path& file, vtkUnstructuredGrid* grid,
                    const std::vector<double>& coordinates) {
    if (vtkDataArray* dimension = grid->GetFieldData()->GetArray(vtuDimensionName);
        dimension != nullptr && dimension->GetNumberOfTuples() > 0) {
        const double stored = dimension->GetComponent(0, 0);
        if (stored != Dim) {
            fail(file,
                 fmt::format("it holds a {}D particle set, a {}D one was expected", stored, Dim));
        }
        return;
    }
    // Not written by writeVtu: a 2D reading must not silently flatten a 3D set.
    if constexpr (Dim == 2) {
        for (std::size_t i = 2; i < coordinates.size(); i += 3) {
            if (coordinates[i] != 0.0) {
                fail(file, fmt::format("no '{}' field data and point {} has z = {}, so it is "
                                       "not a 2D particle set",
                                       vtuDimensionName, i / 3, coordinates[i]));
            }
        }
    }
}

void readKinds(const std::filesystem::path& file, vtkDataArray* array,
               std::vector<ParticleKind>& kinds) {
    const auto values = valuesOf(array);
    kinds.resize(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) {
        const double v = values[i];
        const auto kind = (v == std::floor(v) && std::abs(v) < 256)
                              ? particleKindFromValue(static_cast<int>(v))
                              : std::nullopt;
        if (!kind) {
            fail(file, fmt::format("particle {} has kind {}, which is not a particle kind (0 "
                                   "fluid, 1 wall, 2 dummy, 3 movingBody)",
                                   i, v));
        }
        kinds[i] = *kind;
    }
}

void checkPointArraySizes(const std::filesystem::path& file, vtkXMLDataParser* parser);

//- VTK 9.1's reader dereferences a null array when an entry of the FieldData element has no
//  data type it knows (vtkXMLReader::ReadXMLInformation): a segmentation fault, found by fuzzing
//  (tests/fuzz/crashes/VtuReaderFuzz/crash-0921ced6...). Parse the XML part once more beforehand
//  (it stops at the appended data, so this costs little) and reject such entries.
void checkFieldDataTypes(const std::filesystem::path& file) {
    VtkErrorCollector errors;
    vtkNew<vtkXMLDataParser> parser;
    errors.watch(parser);
    parser->SetFileName(file.c_str());
    if (parser->Parse() == 0 || parser->GetRootElement() == nullptr) {
        fail(file, errors.failed() ? errors.errorText() : "its XML part cannot be parsed");
    }
    // The reader takes the first UnstructuredGrid element and its first FieldData element.
    vtkXMLDataElement* grid =
        parser->GetRootElement()->FindNestedElementWithName("UnstructuredGrid");
    vtkXMLDataElement* fieldData = grid ? grid->FindNestedElementWithName("FieldData") : nullptr;
    for (int i = 0; fieldData != nullptr && i < fieldData->GetNumberOfNestedElements(); ++i) {
        vtkXMLDataElement* entry = fieldData->GetNestedElement(i);
        errors.watch(entry);
        int type = 0;
        if (entry->GetWordTypeAttribute("type", type) == 0) {
            const char* name = entry->GetAttribute("Name");
            fail(file, fmt::format("field data entry {} ('{}') has no valid data type", i + 1,
                                   name != nullptr ? name : ""));
        }
    }
    checkPointArraySizes(file, parser);
}

//- In a file of raw, uncompressed appended data (what writeVtu writes), the block of every
//  point array must hold NumberOfPoints x components values: VTK reads NumberOfPoints values and
//  ignores the rest, so a damaged NumberOfPoints would silently drop particles. (Other encodings
//  are left to VTK.) parser: the XML part of the file, parsed.
void checkPointArraySizes(const std::filesystem::path& file, vtkXMLDataParser* parser) {
    vtkXMLDataElement* root = parser->GetRootElement();
    vtkXMLDataElement* appended = root->FindNestedElementWithName("AppendedData");
    const char* encoding = appended != nullptr ? appended->GetAttribute("encoding") : nullptr;
    if (root->GetAttribute("compressor") != nullptr || encoding == nullptr ||
        std::string(encoding) != "raw") {
        return;
    }
    const char* headerType = root->GetAttribute("header_type");
    const int headerBytes = headerType != nullptr && std::string(headerType) == "UInt64" ? 8 : 4;
    vtkXMLDataElement* grid = root->FindNestedElementWithName("UnstructuredGrid");
    vtkXMLDataElement* piece = grid != nullptr ? grid->FindNestedElementWithName("Piece") : nullptr;
    vtkIdType points = 0;
    if (piece == nullptr || piece->GetScalarAttribute("NumberOfPoints", points) == 0) {
        return; // VTK itself reports a missing piece or count
    }
    std::ifstream in(file, std::ios::binary);
    for (const char* section : {"PointData", "Points"}) {
        vtkXMLDataElement* arrays = piece->FindNestedElementWithName(section);
        for (int i = 0; arrays != nullptr && i < arrays->GetNumberOfNestedElements(); ++i) {
            vtkXMLDataElement* array = arrays->GetNestedElement(i);
            const char* format = array->GetAttribute("format");
            vtkTypeInt64 offset = 0;
            int type = 0;
            if (format == nullptr || std::string(format) != "appended" ||
                array->GetScalarAttribute("offset", offset) == 0 ||
                array->GetWordTypeAttribute("type", type) == 0) {
                continue;
            }
            int components = 1;
            array->GetScalarAttribute("NumberOfComponents", components);
            const auto expected = static_cast<std::uint64_t>(points) *
                                  static_cast<std::uint64_t>(std::max(components, 1)) *
                                  static_cast<std::uint64_t>(vtkDataArray::GetDataTypeSize(type));
            std::uint64_t bytes = 0;
            in.seekg(parser->GetAppendedDataPosition() + offset);
            in.read(reinterpret_cast<char*>(&bytes), headerBytes); // little-endian, as written
            if (!in) {
                fail(
                    file,
                    fmt::format(
                        "the data of array '{}' lies beyond the end of the file (is it truncated?)",
                        array->GetAttribute("Name")));
            }
            if (bytes != expected) {
                fail(file,
                     fmt::format("array '{}' holds {} bytes, but NumberOfPoints = {} with {} "
                                 "component(s) makes {}: the file is damaged",
                                 array->GetAttribute("Name"), bytes, points, components, expected));
            }
        }
    }
}

} // namespace

template <int Dim>
ParticleSet<Dim> readVtu(const std::filesystem::path& file, double* time) {
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) {
        fail(file, "no such file");
    }
    if (!std::filesystem::is_regular_file(file, ec)) {
        fail(file, "not a regular file");
    }

    VtkErrorCollector errors;
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    errors.watch(reader);
    // The executive reports "Algorithm ... returned failure" itself, not through the reader.
    errors.watch(reader->GetExecutive());
    reader->SetParserErrorObserver(errors.command());
    reader->SetReaderErrorObserver(errors.command());
    if (reader->CanReadFile(file.c_str()) == 0) {
        fail(file, "not a VTK XML unstructured grid (.vtu) file");
    }
    checkFieldDataTypes(file);
    reader->SetFileName(file.c_str());
    try {
        reader->Update();
    } catch (const std::exception& e) {
        // VTK 9.1 sizes some buffers from counts in the file (compression headers, found by
        // fuzzing: tests/fuzz/crashes/VtuReaderFuzz): a corrupt count makes it throw
        // std::bad_alloc or std::length_error, which must not escape as such.
        fail(file, fmt::format("the VTK reader failed ({}); the file is corrupt or too large "
                               "for the memory available",
                               e.what()));
    }
    if (errors.failed()) {
        fail(file, errors.errorText());
    }
    for (const auto& warning : errors.warnings()) {
        Log::warning("'{}': {}", file.string(), warning);
    }

    vtkUnstructuredGrid* grid = reader->GetOutput();
    if (grid == nullptr) {
        fail(file, "the VTK reader produced no grid");
    }
    const vtkIdType n = grid->GetNumberOfPoints();
    std::vector<double> coordinates;
    if (n > 0) {
        vtkPoints* points = grid->GetPoints();
        if (points == nullptr || points->GetData()->GetNumberOfComponents() != 3) {
            fail(file, "no point coordinates");
        }
        coordinates = valuesOf(points->GetData());
    }
    checkDimension<Dim>(file, grid, coordinates);

    if (time != nullptr) {
        vtkDataArray* timeValue = grid->GetFieldData()->GetArray(vtuTimeValueName);
        if (timeValue == nullptr || timeValue->GetNumberOfTuples() < 1) {
            fail(file, fmt::format("field data '{}' is missing", vtuTimeValueName));
        }
        *time = timeValue->GetComponent(0, 0);
    }

    vtkPointData* pointData = grid->GetPointData();
    ParticleSet<Dim> set;
    toVectors<Dim>(coordinates, set.positions());
    toVectors<Dim>(valuesOf(requiredArray(file, pointData, vtuVelocityName, 3, n)),
                   set.velocities());
    set.pressure() = valuesOf(requiredArray(file, pointData, vtuPressureName, 1, n));
    set.numberDensity() = valuesOf(requiredArray(file, pointData, vtuNumberDensityName, 1, n));
    readKinds(file, requiredArray(file, pointData, vtuKindName, 1, n), set.kinds());

    for (int a = 0; a < pointData->GetNumberOfArrays(); ++a) {
        const char* name = pointData->GetArrayName(a);
        if (name != nullptr && isRequired(name)) {
            continue;
        }
        vtkDataArray* array = pointData->GetArray(a);
        const int components = array ? array->GetNumberOfComponents() : 0;
        if (name == nullptr || array == nullptr || array->GetNumberOfTuples() != n ||
            (components != 1 && components != 3)) {
            Log::warning("'{}': skipping point data array '{}' (not a numeric array of one or "
                         "three components per particle)",
                         file.string(), name ? name : "");
            continue;
        }
        if (components == 1) {
            set.addScalarField(name) = valuesOf(array);
        } else {
            toVectors<Dim>(valuesOf(array), set.addVectorField(name));
        }
    }
    return set;
}

template ParticleSet<2> readVtu<2>(const std::filesystem::path&, double*);
template ParticleSet<3> readVtu<3>(const std::filesystem::path&, double*);

} // namespace mps
