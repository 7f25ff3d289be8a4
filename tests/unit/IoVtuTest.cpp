#include "IoTestSupport.hpp"
#include "core/Error.hpp"
#include "io/VtuReader.hpp"
#include "io/VtuWriter.hpp"

#include <bit>
#include <cstdint>
#include <gtest/gtest.h>
#include <limits>

namespace mps {
namespace {

using test::namesIn;
using test::readText;
using test::ScopedTempDir;
using test::writeText;

//- Values chosen to catch any loss of bits: thirds and sevenths have full mantissas, plus
//  -0, the smallest subnormal and the largest double.
double awkward(std::size_t i, int salt) {
    switch ((i + static_cast<std::size_t>(salt)) % 7) {
    case 0:
        return -0.0;
    case 1:
        return std::numeric_limits<double>::denorm_min();
    case 2:
        return std::numeric_limits<double>::max();
    default:
        return (static_cast<double>(i) + 1.0) / 3.0 - static_cast<double>(salt) / 7.0;
    }
}

template <int Dim>
ParticleSet<Dim> makeSet(std::size_t n) {
    ParticleSet<Dim> set;
    for (std::size_t i = 0; i < n; ++i) {
        Vector<Dim> x;
        Vector<Dim> u;
        for (int d = 0; d < Dim; ++d) {
            x[d] = awkward(i, d);
            u[d] = awkward(i, 10 + d);
        }
        set.add(allParticleKinds[i % allParticleKinds.size()], x, u, awkward(i, 20));
        set.numberDensity().back() = awkward(i, 21);
    }
    auto& nut = set.addScalarField("nut");
    auto& k = set.addScalarField("k");
    auto& vorticity = set.addVectorField("vorticity");
    for (std::size_t i = 0; i < n; ++i) {
        nut[i] = awkward(i, 30);
        k[i] = awkward(i, 31);
        for (int d = 0; d < Dim; ++d) {
            vorticity[i][d] = awkward(i, 32 + d);
        }
    }
    return set;
}

std::uint64_t bits(double v) {
    return std::bit_cast<std::uint64_t>(v);
}

void expectSameBits(const std::vector<double>& a, const std::vector<double>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(bits(a[i]), bits(b[i])) << "index " << i;
    }
}

template <int Dim>
void expectSameBits(const std::vector<Vector<Dim>>& a, const std::vector<Vector<Dim>>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        for (int d = 0; d < Dim; ++d) {
            EXPECT_EQ(bits(a[i][d]), bits(b[i][d])) << "index " << i << " component " << d;
        }
    }
}

template <int Dim>
void expectIdentical(const ParticleSet<Dim>& a, const ParticleSet<Dim>& b) {
    ASSERT_EQ(a.size(), b.size());
    expectSameBits<Dim>(a.positions(), b.positions());
    expectSameBits<Dim>(a.velocities(), b.velocities());
    expectSameBits(a.pressure(), b.pressure());
    expectSameBits(a.numberDensity(), b.numberDensity());
    EXPECT_EQ(a.kinds(), b.kinds());
    ASSERT_EQ(a.scalarFieldNames(), b.scalarFieldNames());
    ASSERT_EQ(a.vectorFieldNames(), b.vectorFieldNames());
    for (const auto& name : a.scalarFieldNames()) {
        expectSameBits(a.scalarField(name), b.scalarField(name));
    }
    for (const auto& name : a.vectorFieldNames()) {
        expectSameBits<Dim>(a.vectorField(name), b.vectorField(name));
    }
}

template <int Dim>
void roundTrip() {
    ScopedTempDir dir;
    const auto file = dir / "particles.vtu";
    const auto set = makeSet<Dim>(29);
    const double time = 0.1 + 0.2;
    writeVtu(file, set, time);
    double readTime = 0.0;
    const auto back = readVtu<Dim>(file, &readTime);
    EXPECT_EQ(bits(readTime), bits(time));
    expectIdentical(set, back);
    EXPECT_EQ(namesIn(dir.path()), std::vector<std::string>{"particles.vtu"});
}

TEST(IoVtu, RoundTrip2DIsBitIdentical) {
    roundTrip<2>();
}

TEST(IoVtu, RoundTrip3DIsBitIdentical) {
    roundTrip<3>();
}

TEST(IoVtu, EmptySetRoundTrips) {
    ScopedTempDir dir;
    const auto file = dir / "particles.vtu";
    writeVtu(file, ParticleSet<2>{}, 1.5);
    double time = 0.0;
    EXPECT_TRUE(readVtu<2>(file, &time).empty());
    EXPECT_EQ(time, 1.5);
}

TEST(IoVtu, FileIsRawAppendedFloat64WithVertexCellsAndFieldData) {
    ScopedTempDir dir;
    const auto file = dir / "particles.vtu";
    writeVtu(file, makeSet<2>(5), 0.25);
    const auto text = readText(file);
    for (const char* expected :
         {"type=\"UnstructuredGrid\"", "NumberOfPoints=\"5\"", "NumberOfCells=\"5\"",
          "format=\"appended\"", "encoding=\"raw\"", "Name=\"TimeValue\"", "Name=\"mpsDimension\"",
          "Name=\"velocity\"", "Name=\"kind\"", "type=\"UInt8\"", "Name=\"nut\"",
          "Name=\"vorticity\""}) {
        EXPECT_NE(text.find(expected), std::string::npos) << expected;
    }
    EXPECT_EQ(text.find("compressor="), std::string::npos);
    EXPECT_EQ(text.find("type=\"Float32\""), std::string::npos);
}

TEST(IoVtu, WritingOverAnExistingFileReadsBackTheNewOne) {
    ScopedTempDir dir;
    const auto file = dir / "particles.vtu";
    writeVtu(file, makeSet<3>(40), 1.0);
    const auto second = makeSet<3>(7);
    writeVtu(file, second, 2.0);
    double time = 0.0;
    expectIdentical(second, readVtu<3>(file, &time));
    EXPECT_EQ(time, 2.0);
    EXPECT_EQ(namesIn(dir.path()), std::vector<std::string>{"particles.vtu"});
}

TEST(IoVtu, WritingIntoMissingDirectoryNamesThePath) {
    ScopedTempDir dir;
    const auto file = dir.path() / "0.05" / "particles.vtu";
    try {
        writeVtu(file, makeSet<2>(3), 0.05);
        FAIL() << "no exception";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    }
}

TEST(IoVtu, VtkWriteFailureIsAnErrorAndKeepsTheOldFile) {
    ScopedTempDir dir;
    // The target name fits NAME_MAX (255) but the temporary ".<name>.tmp.<pid>.<n>" does not,
    // so VTK itself fails to open its output: this checks that VTK's error becomes an Error.
    const auto file = dir / (std::string(248, 'a') + ".vtu");
    writeText(file, "old");
    try {
        writeVtu(file, makeSet<2>(3), 0.0);
        FAIL() << "no exception";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    }
    EXPECT_EQ(readText(file), "old");
    EXPECT_EQ(namesIn(dir.path()), std::vector<std::string>{file.filename().string()});
}

TEST(IoVtu, InconsistentArrayLengthsAreRejected) {
    ScopedTempDir dir;
    auto set = makeSet<2>(3);
    set.pressure().push_back(1.0);
    EXPECT_THROW(writeVtu(dir / "particles.vtu", set, 0.0), Error);
    EXPECT_TRUE(namesIn(dir.path()).empty());
}

TEST(IoVtu, FieldNameClashingWithRequiredArrayIsRejected) {
    ScopedTempDir dir;
    const auto file = dir / "particles.vtu";
    writeText(file, "old");
    auto set = makeSet<2>(3);
    set.addScalarField("pressure");
    EXPECT_THROW(writeVtu(file, set, 0.0), Error);
    EXPECT_EQ(readText(file), "old");
}

TEST(IoVtu, MissingFileIsAnErrorNamingIt) {
    ScopedTempDir dir;
    const auto file = dir / "particles.vtu";
    try {
        readVtu<2>(file);
        FAIL() << "no exception";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    }
}

TEST(IoVtu, TruncatedFilesAreErrorsNotCrashes) {
    ScopedTempDir dir;
    const auto good = dir / "good.vtu";
    writeVtu(good, makeSet<2>(50), 0.5);
    const auto text = readText(good);
    // Cut in the XML header, at the start of the raw data, and inside the raw data.
    const auto dataStart = text.find("<AppendedData");
    ASSERT_NE(dataStart, std::string::npos);
    for (std::size_t length : {std::size_t{0}, std::size_t{40}, dataStart / 2, dataStart + 40,
                               text.size() / 2, text.size() - 200}) {
        const auto bad = dir / "bad.vtu";
        writeText(bad, text.substr(0, length));
        try {
            readVtu<2>(bad);
            ADD_FAILURE() << "no exception for a file cut at " << length << " of " << text.size();
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
        }
    }
}

TEST(IoVtu, GarbageFileIsAnError) {
    ScopedTempDir dir;
    const auto file = dir / "particles.vtu";
    writeText(file, "this is not a VTK file\n\x01\x02\x03");
    EXPECT_THROW(readVtu<3>(file), Error);
    writeText(file, "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\"></VTKFile>\n");
    EXPECT_THROW(readVtu<3>(file), Error);
}

TEST(IoVtu, WrongDimensionIsAnError) {
    ScopedTempDir dir;
    const auto file3 = dir / "three.vtu";
    const auto file2 = dir / "two.vtu";
    writeVtu(file3, makeSet<3>(4), 0.0);
    writeVtu(file2, makeSet<2>(4), 0.0);
    EXPECT_THROW(readVtu<2>(file3), Error);
    EXPECT_THROW(readVtu<3>(file2), Error);
}

// ---- hand-written ASCII files: what another tool might produce ----------------------------

struct AsciiVtu {
    std::string velocity =
        R"(<DataArray type="Float64" Name="velocity" NumberOfComponents="3" format="ascii">1 2 3 4 5 6</DataArray>)";
    std::string pressure =
        R"(<DataArray type="Float64" Name="pressure" format="ascii">10 20</DataArray>)";
    std::string kind = R"(<DataArray type="UInt8" Name="kind" format="ascii">0 1</DataArray>)";
    std::string extra;
    std::string points = "0.5 1.5 0  2.5 3.5 0";
    std::string fieldData;

    std::string text() const {
        return R"(<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian" header_type="UInt64">
  <UnstructuredGrid>
    )" + fieldData +
               R"(
    <Piece NumberOfPoints="2" NumberOfCells="2">
      <PointData>
        )" + velocity +
               pressure + kind + extra +
               R"(
        <DataArray type="Float64" Name="numberDensity" format="ascii">7 8</DataArray>
      </PointData>
      <Points>
        <DataArray type="Float64" NumberOfComponents="3" format="ascii">)" +
               points + R"(</DataArray>
      </Points>
      <Cells>
        <DataArray type="Int64" Name="connectivity" format="ascii">0 1</DataArray>
        <DataArray type="Int64" Name="offsets" format="ascii">1 2</DataArray>
        <DataArray type="UInt8" Name="types" format="ascii">1 1</DataArray>
      </Cells>
    </Piece>
  </UnstructuredGrid>
</VTKFile>
)";
    }
};

TEST(IoVtu, ForeignFileWithoutFieldDataReadsAs2DWhenFlat) {
    ScopedTempDir dir;
    const auto file = dir / "p.vtu";
    AsciiVtu vtu;
    vtu.extra =
        R"(<DataArray type="Int32" Name="id" format="ascii">5 6</DataArray>)"
        R"(<DataArray type="Float64" Name="uv" NumberOfComponents="2" format="ascii">1 2 3 4</DataArray>)";
    writeText(file, vtu.text());
    const auto set = readVtu<2>(file);
    ASSERT_EQ(set.size(), 2u);
    EXPECT_EQ(set.positions()[1], Vector<2>(2.5, 3.5));
    EXPECT_EQ(set.velocities()[1], Vector<2>(4, 5)); // z dropped
    EXPECT_EQ(set.pressure(), (std::vector<double>{10, 20}));
    EXPECT_EQ(set.numberDensity(), (std::vector<double>{7, 8}));
    EXPECT_EQ(set.kinds(), (std::vector{ParticleKind::fluid, ParticleKind::wall}));
    // The integer array becomes a scalar field; the 2-component one is skipped.
    EXPECT_EQ(set.scalarFieldNames(), std::vector<std::string>{"id"});
    EXPECT_EQ(set.scalarField("id"), (std::vector<double>{5, 6}));
    EXPECT_TRUE(set.vectorFieldNames().empty());
    // No TimeValue: fine unless the time is asked for.
    double time = 0.0;
    EXPECT_THROW(readVtu<2>(file, &time), Error);
}

TEST(IoVtu, ForeignFileWithDepthIsNot2D) {
    ScopedTempDir dir;
    const auto file = dir / "p.vtu";
    AsciiVtu vtu;
    vtu.points = "0 0 0  1 1 0.25";
    writeText(file, vtu.text());
    EXPECT_THROW(readVtu<2>(file), Error);
    EXPECT_EQ(readVtu<3>(file).positions()[1], Vector<3>(1, 1, 0.25));
}

TEST(IoVtu, FieldDataGivesTimeAndDimension) {
    ScopedTempDir dir;
    const auto file = dir / "p.vtu";
    AsciiVtu vtu;
    vtu.fieldData = R"(<FieldData>
      <DataArray type="Float64" Name="TimeValue" NumberOfTuples="1" format="ascii">0.75</DataArray>
      <DataArray type="Int32" Name="mpsDimension" NumberOfTuples="1" format="ascii">3</DataArray>
    </FieldData>)";
    writeText(file, vtu.text());
    double time = 0.0;
    EXPECT_EQ(readVtu<3>(file, &time).size(), 2u);
    EXPECT_EQ(time, 0.75);
    EXPECT_THROW(readVtu<2>(file), Error); // flat, but declared 3D
}

TEST(IoVtu, InvalidKindsAreErrors) {
    ScopedTempDir dir;
    const auto file = dir / "p.vtu";
    AsciiVtu vtu;
    vtu.kind = R"(<DataArray type="UInt8" Name="kind" format="ascii">0 7</DataArray>)";
    writeText(file, vtu.text());
    try {
        readVtu<3>(file);
        FAIL() << "no exception";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("kind 7"), std::string::npos) << e.what();
    }
    vtu.kind = R"(<DataArray type="Float64" Name="kind" format="ascii">0 1.5</DataArray>)";
    writeText(file, vtu.text());
    EXPECT_THROW(readVtu<3>(file), Error);
    vtu.kind = R"(<DataArray type="Float64" Name="kind" format="ascii">3 2</DataArray>)";
    writeText(file, vtu.text());
    EXPECT_EQ(readVtu<3>(file).kinds(),
              (std::vector{ParticleKind::movingBody, ParticleKind::dummy}));
}

TEST(IoVtu, MissingOrMisshapedRequiredArraysAreErrors) {
    ScopedTempDir dir;
    const auto file = dir / "p.vtu";
    {
        AsciiVtu vtu;
        vtu.pressure.clear();
        writeText(file, vtu.text());
        try {
            readVtu<3>(file);
            FAIL() << "no exception";
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find("'pressure'"), std::string::npos) << e.what();
        }
    }
    {
        AsciiVtu vtu;
        vtu.velocity =
            R"(<DataArray type="Float64" Name="velocity" NumberOfComponents="2" format="ascii">1 2 3 4</DataArray>)";
        writeText(file, vtu.text());
        EXPECT_THROW(readVtu<3>(file), Error);
    }
    {
        AsciiVtu vtu;
        vtu.kind.clear();
        writeText(file, vtu.text());
        EXPECT_THROW(readVtu<3>(file), Error);
    }
}

} // namespace
} // namespace mps
