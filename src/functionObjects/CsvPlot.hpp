#pragma once

#include "core/Dictionary.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mps {

//- A PNG plot of a function object's table, drawn with gnuplot beside the CSV (the `plot` key of
//  any entry of system/functions.yaml, docs/functionObjects.md "Plots"):
//
//      plot:
//        x: time                 # column of the table (default: the first)
//        y: [front]              # columns (default: every other column)
//        title: Surge front      # default: the entry's name
//        references:             # data to compare with, each drawn as points with its legend
//          - file: validation/koshizuka_oka_1996_dambreak_front.csv   # relative to the case
//            x: T_t_sqrt_2g_over_L            # its columns, by header name
//            y: Z_over_L
//            scaleX: 0.08627                  # plotted x = scaleX * column (default 1)
//            scaleY: 0.146                    # (default 1)
//            title: Koshizuka & Oka (1996), experiment     # the legend: name the source
//
//  Columns are found by name in the header row (the first line that is not a '#' comment) of
//  the table and of each reference; a name that is not there is an error when the plot is
//  drawn (the table does not exist before the run), naming the file and the columns it has.
struct CsvPlot {
    struct Reference {
        std::filesystem::path file; // as given (relative to the case) and resolved
        std::string x;
        std::string y;
        double scaleX = 1.0;
        double scaleY = 1.0;
        std::string title;
    };
    std::string x;              // empty: the first column
    std::vector<std::string> y; // empty: every other column
    std::string title;
    std::vector<Reference> references;

    //- The `plot` key of an entry, if it has one (checked: unknown keys, reference files that do
    //  not exist, empty titles).
    static std::optional<CsvPlot>
    read(const Dictionary& entry, const std::filesystem::path& caseDir, const std::string& name);

    //- Write <csv stem>.gp beside the table and run gnuplot to make <csv stem>.png. Returns a
    //  reason when no plot was drawn (no gnuplot, no rows yet); throws mps::Error for a column
    //  that is not in a table.
    std::optional<std::string> draw(const std::filesystem::path& csv) const;
};

} // namespace mps
