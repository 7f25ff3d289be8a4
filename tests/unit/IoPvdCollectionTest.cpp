#include "IoTestSupport.hpp"
#include "core/Error.hpp"
#include "io/PvdCollection.hpp"

#include <gtest/gtest.h>

namespace mps {
namespace {

using test::namesIn;
using test::readText;
using test::ScopedTempDir;
using test::writeText;

std::vector<double> timesOf(const PvdCollection& c) {
    std::vector<double> times;
    for (const auto& e : c.entries()) {
        times.push_back(e.time);
    }
    return times;
}

std::vector<std::string> filesOf(const PvdCollection& c) {
    std::vector<std::string> files;
    for (const auto& e : c.entries()) {
        files.push_back(e.file.generic_string());
    }
    return files;
}

TEST(IoPvdCollection, AddKeepsEntriesSortedByTime) {
    PvdCollection c("particles.pvd");
    c.add(0.2, "0.2/particles.vtu");
    c.add(0.0, "0/particles.vtu");
    c.add(10.0, "10/particles.vtu");
    c.add(0.05, "0.05/particles.vtu");
    EXPECT_EQ(timesOf(c), (std::vector<double>{0.0, 0.05, 0.2, 10.0}));
    EXPECT_EQ(filesOf(c), (std::vector<std::string>{"0/particles.vtu", "0.05/particles.vtu",
                                                    "0.2/particles.vtu", "10/particles.vtu"}));
}

TEST(IoPvdCollection, AddReplacesEntryWithSameTimeName) {
    PvdCollection c("particles.pvd");
    c.add(0.1, "0.1/particles.vtu");
    c.add(0.3, "0.3/old.vtu");
    c.add(0.1 + 0.2, "0.3/particles.vtu"); // 0.30000000000000004: the same directory "0.3"
    ASSERT_EQ(c.entries().size(), 2u);
    EXPECT_EQ(c.entries()[1].time, 0.1 + 0.2);
    EXPECT_EQ(c.entries()[1].file.generic_string(), "0.3/particles.vtu");
    c.add(0.300001, "0.300001/particles.vtu"); // a different name at 6 digits is kept
    EXPECT_EQ(c.entries().size(), 3u);
}

TEST(IoPvdCollection, RemoveAfterDropsLaterTimesOnly) {
    PvdCollection c("particles.pvd");
    for (double t : {0.0, 0.1, 0.2, 0.3, 0.4}) {
        c.add(t, "x.vtu");
    }
    c.removeAfter(0.2);
    EXPECT_EQ(timesOf(c), (std::vector<double>{0.0, 0.1, 0.2}));
    // A time that rounds to the same name as the restart time is the restart directory itself.
    c.add(0.2000000001, "y.vtu"); // replaces 0.2
    c.removeAfter(0.2);
    EXPECT_EQ(timesOf(c), (std::vector<double>{0.0, 0.1, 0.2000000001}));
    c.removeAfter(-1.0);
    EXPECT_TRUE(c.entries().empty());
}

TEST(IoPvdCollection, WrittenFileIsTheExpectedXml) {
    ScopedTempDir dir;
    PvdCollection c(dir / "particles.pvd");
    c.add(0.05, "0.05/particles.vtu");
    c.add(0.0, "0/particles.vtu");
    c.write();
    const auto text = readText(dir / "particles.pvd");
    EXPECT_EQ(text.rfind("<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\"", 0), 0u) << text;
    const auto first =
        text.find(R"(<DataSet timestep="0" group="" part="0" file="0/particles.vtu"/>)");
    const auto second =
        text.find(R"(<DataSet timestep="0.05" group="" part="0" file="0.05/particles.vtu"/>)");
    ASSERT_NE(first, std::string::npos) << text;
    ASSERT_NE(second, std::string::npos) << text;
    EXPECT_LT(first, second);
    EXPECT_NE(text.find("<Collection>"), std::string::npos);
    const std::string tail = "  </Collection>\n</VTKFile>\n";
    ASSERT_GE(text.size(), tail.size());
    EXPECT_EQ(text.substr(text.size() - tail.size()), tail);
    EXPECT_EQ(namesIn(dir.path()), std::vector<std::string>{"particles.pvd"});
}

TEST(IoPvdCollection, WriteLoadRoundTripIsExact) {
    ScopedTempDir dir;
    PvdCollection c(dir / "particles.pvd");
    const std::vector<double> times{0.0, 1e-5, 1.0 / 3.0, 0.1 + 0.2, 12.5, 100.0, 1e20};
    for (double t : times) {
        c.add(t, std::to_string(t) + "/particles.vtu");
    }
    c.add(2.0, "odd & <name>/\"q\" 'a'.vtu");
    c.write();

    PvdCollection back(dir / "particles.pvd");
    back.load();
    ASSERT_EQ(back.entries().size(), c.entries().size());
    for (std::size_t i = 0; i < c.entries().size(); ++i) {
        EXPECT_EQ(back.entries()[i].time, c.entries()[i].time); // exact: shortest round trip
        EXPECT_EQ(back.entries()[i].file, c.entries()[i].file);
    }
    // The time ParaView shows is the real one, not a rounded name.
    EXPECT_NE(readText(dir / "particles.pvd").find("timestep=\"0.30000000000000004\""),
              std::string::npos);
}

TEST(IoPvdCollection, RestartLoadsRewindsAndAppends) {
    ScopedTempDir dir;
    {
        PvdCollection run(dir / "particles.pvd");
        for (double t : {0.0, 0.1, 0.2, 0.3}) {
            run.add(t, "t.vtu");
        }
        run.write();
    }
    PvdCollection restart(dir / "particles.pvd");
    ASSERT_TRUE(restart.loadIfExists());
    restart.removeAfter(0.1);
    restart.add(0.15, "0.15/particles.vtu");
    restart.write();

    PvdCollection check(dir / "particles.pvd");
    check.load();
    EXPECT_EQ(timesOf(check), (std::vector<double>{0.0, 0.1, 0.15}));
}

TEST(IoPvdCollection, LoadsHandWrittenVariants) {
    ScopedTempDir dir;
    writeText(dir / "c.pvd", R"(<?xml version="1.0"?>
<!-- written by hand; <DataSet timestep="99" file="commented.vtu"/> -->
<VTKFile type='Collection' version="0.1">
<Collection>
  <DataSet part="0" file='b&amp;c.vtu' timestep = " 2.5 "/>
  <DataSet
      timestep="1" group="" file="a.vtu"></DataSet>
</Collection>
</VTKFile>
)");
    PvdCollection c(dir / "c.pvd");
    c.load();
    EXPECT_EQ(timesOf(c), (std::vector<double>{1.0, 2.5}));
    EXPECT_EQ(filesOf(c), (std::vector<std::string>{"a.vtu", "b&c.vtu"}));
}

TEST(IoPvdCollection, BadFilesAreErrorsAndKeepTheEntries) {
    ScopedTempDir dir;
    const auto file = dir / "particles.pvd";
    PvdCollection c(file);
    c.add(1.0, "a.vtu");
    EXPECT_FALSE(c.loadIfExists());
    EXPECT_THROW(c.load(), Error);

    const std::string good = R"(<?xml version="1.0"?>
<VTKFile type="Collection"><Collection>
<DataSet timestep="0.5" file="x.vtu"/>
</Collection></VTKFile>
)";
    for (const std::string& bad :
         {good.substr(0, good.size() / 2), good.substr(0, good.size() - 12), std::string("junk"),
          std::string(R"(<VTKFile type="UnstructuredGrid"><Collection></Collection></VTKFile>)"),
          std::string(R"(<VTKFile type="Collection"><Collection><DataSet file="x.vtu"/>)"
                      R"(</Collection></VTKFile>)"),
          std::string(R"(<VTKFile type="Collection"><Collection><DataSet timestep="abc" )"
                      R"(file="x.vtu"/></Collection></VTKFile>)")}) {
        writeText(file, bad);
        try {
            c.load();
            ADD_FAILURE() << "no exception for: " << bad;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
        }
        EXPECT_EQ(filesOf(c), std::vector<std::string>{"a.vtu"});
    }
}

TEST(IoPvdCollection, WriteIntoMissingDirectoryIsAnError) {
    ScopedTempDir dir;
    PvdCollection c(dir.path() / "missing" / "particles.pvd");
    c.add(0.0, "0/particles.vtu");
    EXPECT_THROW(c.write(), Error);
}

TEST(IoPvdCollection, BadPrecisionIsRejected) {
    EXPECT_THROW(PvdCollection("particles.pvd", 0), Error);
}

} // namespace
} // namespace mps
