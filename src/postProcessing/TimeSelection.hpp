#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace mps {

//- Which written times a post-processing run visits (OpenFOAM's -time / -latestTime):
//    ""            every written time
//    "0.5"         that time
//    "0.1,0.3,1"   those times
//    "0.2:1.0"     every written time t with 0.2 <= t <= 1.0 (either end may be left out:
//                  "0.5:" from 0.5 on, ":0.5" up to 0.5)
//  Items of a list may be ranges ("0:0.1,0.5"). A single time must be a written time; a range
//  may match none of them, but the whole selection must match at least one (an error names the
//  written times otherwise). Times compare with a tolerance of 1e-9 relative (names are rounded).
class TimeSelection {
public:
    //- Throws mps::Error naming the bad item when `text` does not parse.
    explicit TimeSelection(const std::string& text = "", bool latestOnly = false);

    //- The selected entries of `written` (as listTimeDirectories gives them), in time order.
    std::vector<std::pair<double, std::filesystem::path>>
    select(const std::vector<std::pair<double, std::filesystem::path>>& written) const;

    const std::string& text() const { return text_; }

private:
    struct Item {
        double low;
        double high;
        bool single;
    };
    std::string text_;
    bool latestOnly_ = false;
    std::vector<Item> items_;
};

} // namespace mps
