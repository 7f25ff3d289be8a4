#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace mps {

class Dictionary;

//- Named columns of a CSV file read for a dictionary entry (reference profiles, motion tables).
struct CsvColumns {
    std::vector<std::vector<double>> values; // one vector per wanted column, in wanted order
    std::vector<int> lines;                  // the file's line number of each row
};

//- The columns `wanted` of a CSV file: '#' and blank lines skipped, the first other line names
//  the columns, every later line is a row of as many comma-separated fields, each a finite
//  number. Errors go through dict.fail at `key` and name the file and line; `what` names the
//  file's role in them ("reference profile").
CsvColumns readCsvColumns(const Dictionary& dict, const std::string& key,
                          const std::filesystem::path& file, const std::vector<std::string>& wanted,
                          const std::string& what);

//- Text without leading and trailing blanks and tabs.
std::string trimmed(const std::string& s);
//- "a, b, c".
std::string joined(const std::vector<std::string>& names);

} // namespace mps
