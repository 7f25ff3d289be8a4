#include "postProcessing/TimeSelection.hpp"

#include "core/Error.hpp"

#include <gtest/gtest.h>

using namespace mps;

namespace {

using Times = std::vector<std::pair<double, std::filesystem::path>>;

Times written() {
    return {{0.0, "case/0"},
            {0.05, "case/0.05"},
            {0.1, "case/0.1"},
            {0.15, "case/0.15"},
            {1.0, "case/1"}};
}

std::vector<double> values(const Times& times) {
    std::vector<double> out;
    for (const auto& [t, path] : times) {
        out.push_back(t);
    }
    return out;
}

std::string errorOf(const std::string& text, bool latest = false) {
    try {
        TimeSelection(text, latest).select(written());
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST(TimeSelection, EmptySelectsAllAndLatestTheLast) {
    EXPECT_EQ(values(TimeSelection().select(written())), values(written()));
    EXPECT_EQ(values(TimeSelection("", true).select(written())), std::vector<double>{1.0});
}

TEST(TimeSelection, SingleTimesListsAndRanges) {
    EXPECT_EQ(values(TimeSelection("0.1").select(written())), std::vector<double>{0.1});
    EXPECT_EQ(values(TimeSelection("1, 0").select(written())), (std::vector<double>{0.0, 1.0}));
    // Inclusive at both ends, also when the bound is the rounded name of a binary value.
    EXPECT_EQ(values(TimeSelection("0.05:0.15").select(written())),
              (std::vector<double>{0.05, 0.1, 0.15}));
    EXPECT_EQ(values(TimeSelection("0.1:").select(written())),
              (std::vector<double>{0.1, 0.15, 1.0}));
    EXPECT_EQ(values(TimeSelection(":0.05").select(written())), (std::vector<double>{0.0, 0.05}));
    // Overlapping items select each time once, in time order.
    EXPECT_EQ(values(TimeSelection("0.1:1, 0:0.1").select(written())), values(written()));
    // A range that matches nothing is fine inside a list that matches something.
    EXPECT_EQ(values(TimeSelection("2:3,1").select(written())), std::vector<double>{1.0});
    // Tolerance: 0.1 + 0.2 written as "0.3" matches 0.3.
    const Times sums{{0.1 + 0.2, "c/0.3"}};
    EXPECT_EQ(TimeSelection("0.3").select(sums).size(), 1u);
}

TEST(TimeSelection, ErrorsNameTheItemAndTheWrittenTimes) {
    EXPECT_NE(errorOf("0.07").find("0.07 is not a written time; written times: 0, 0.05, 0.1, "
                                   "0.15, 1"),
              std::string::npos)
        << errorOf("0.07");
    EXPECT_NE(errorOf("2:3").find("matches no written time"), std::string::npos);
    EXPECT_NE(errorOf("abc").find("'abc' is not a time"), std::string::npos);
    EXPECT_NE(errorOf("0.5:0.1").find("empty (start after end)"), std::string::npos);
    EXPECT_NE(errorOf("0:1:2").find("one ':'"), std::string::npos);
    EXPECT_NE(errorOf("0.1,,0.2").find("empty item"), std::string::npos);
    EXPECT_NE(errorOf("0.1", true).find("exclude each other"), std::string::npos);
    EXPECT_THROW(TimeSelection().select({}), Error);
}
