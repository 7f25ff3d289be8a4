#include "io/PvdCollection.hpp"

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"
#include "io/TimeName.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <fmt/core.h>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string_view>
#include <system_error>

namespace mps {

namespace {

std::string escapeXml(const std::string& text) {
    std::string out;
    for (char c : text) {
        switch (c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        case '\'':
            out += "&apos;";
            break;
        default:
            out += c;
        }
    }
    return out;
}

std::string unescapeXml(std::string_view text) {
    static const std::pair<std::string_view, char> entities[] = {
        {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
    std::string out;
    for (std::size_t i = 0; i < text.size();) {
        bool replaced = false;
        if (text[i] == '&') {
            for (const auto& [entity, c] : entities) {
                if (text.substr(i, entity.size()) == entity) {
                    out += c;
                    i += entity.size();
                    replaced = true;
                    break;
                }
            }
        }
        if (!replaced) {
            out += text[i++];
        }
    }
    return out;
}

bool isSpace(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

//- Attributes of one start tag's inside, e.g. ` timestep="0.5" file='a.vtu'/`. Returns
//  nothing if the attribute syntax is broken.
std::optional<std::map<std::string, std::string>> parseAttributes(std::string_view tag) {
    std::map<std::string, std::string> attributes;
    std::size_t i = 0;
    while (true) {
        while (i < tag.size() && isSpace(tag[i])) {
            ++i;
        }
        if (i >= tag.size() || tag[i] == '/' || tag[i] == '?') {
            return attributes;
        }
        const auto nameStart = i;
        while (i < tag.size() && tag[i] != '=' && !isSpace(tag[i])) {
            ++i;
        }
        const auto name = std::string(tag.substr(nameStart, i - nameStart));
        while (i < tag.size() && isSpace(tag[i])) {
            ++i;
        }
        if (i >= tag.size() || tag[i] != '=') {
            return std::nullopt;
        }
        ++i;
        while (i < tag.size() && isSpace(tag[i])) {
            ++i;
        }
        if (i >= tag.size() || (tag[i] != '"' && tag[i] != '\'')) {
            return std::nullopt;
        }
        const char quote = tag[i++];
        const auto close = tag.find(quote, i);
        if (close == std::string_view::npos) {
            return std::nullopt;
        }
        attributes[name] = unescapeXml(tag.substr(i, close - i));
        i = close + 1;
    }
}

std::optional<double> parseDouble(std::string_view text) {
    while (!text.empty() && isSpace(text.front())) {
        text.remove_prefix(1);
    }
    while (!text.empty() && isSpace(text.back())) {
        text.remove_suffix(1);
    }
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() ||
        !std::isfinite(value)) {
        return std::nullopt;
    }
    return value;
}

std::string withoutComments(std::string text) {
    for (auto start = text.find("<!--"); start != std::string::npos; start = text.find("<!--")) {
        const auto end = text.find("-->", start + 4);
        text.erase(start, end == std::string::npos ? std::string::npos : end + 3 - start);
    }
    return text;
}

//- The inside of the first start tag `<name ...>` from `from`, and the position after it.
std::optional<std::pair<std::string_view, std::size_t>>
findTag(std::string_view text, std::string_view name, std::size_t from) {
    const std::string open = "<" + std::string(name);
    for (auto start = text.find(open, from); start != std::string_view::npos;
         start = text.find(open, start + 1)) {
        const auto after = start + open.size();
        if (after < text.size() && !isSpace(text[after]) && text[after] != '>' &&
            text[after] != '/') {
            continue; // a longer tag name such as <DataSetX
        }
        const auto end = text.find('>', after);
        if (end == std::string_view::npos) {
            return std::nullopt;
        }
        return std::pair{text.substr(after, end - after), end + 1};
    }
    return std::nullopt;
}

} // namespace

PvdCollection::PvdCollection(std::filesystem::path pvdFile, int timePrecision)
    : file_(std::move(pvdFile)), precision_(timePrecision) {
    timeName(0.0, precision_); // rejects a bad precision now, not at the first add()
}

void PvdCollection::load() {
    auto bad = [&](const std::string& why) {
        return Error(fmt::format("cannot read ParaView collection '{}': {}", file_.string(), why));
    };
    std::ifstream in(file_, std::ios::binary);
    if (!in) {
        throw bad("cannot open the file");
    }
    std::ostringstream buffer;
    buffer << in.rdbuf();
    const std::string text = withoutComments(buffer.str());

    const auto vtkFile = findTag(text, "VTKFile", 0);
    const auto vtkFileAttributes = vtkFile ? parseAttributes(vtkFile->first) : std::nullopt;
    if (!vtkFileAttributes || vtkFileAttributes->count("type") == 0 ||
        vtkFileAttributes->at("type") != "Collection") {
        throw bad("not a VTKFile of type \"Collection\"");
    }
    const auto collection = findTag(text, "Collection", vtkFile->second);
    if (!collection || text.find("</Collection>", collection->second) == std::string::npos ||
        text.find("</VTKFile>", collection->second) == std::string::npos) {
        throw bad("no complete <Collection> element (truncated file?)");
    }

    std::vector<Entry> loaded;
    entries_.swap(loaded);
    try {
        const auto end = text.find("</Collection>", collection->second);
        for (auto tag = findTag(text, "DataSet", collection->second); tag && tag->second <= end;
             tag = findTag(text, "DataSet", tag->second)) {
            const auto attributes = parseAttributes(tag->first);
            if (!attributes || attributes->count("timestep") == 0 ||
                attributes->count("file") == 0) {
                throw bad(fmt::format("DataSet element '<DataSet{}>' needs timestep and file "
                                      "attributes",
                                      tag->first));
            }
            const auto time = parseDouble(attributes->at("timestep"));
            if (!time) {
                throw bad(
                    fmt::format("timestep \"{}\" is not a number", attributes->at("timestep")));
            }
            add(*time, attributes->at("file"));
        }
    } catch (...) {
        entries_.swap(loaded); // keep the collection as it was
        throw;
    }
}

bool PvdCollection::loadIfExists() {
    std::error_code ec;
    if (!std::filesystem::exists(file_, ec)) {
        return false;
    }
    load();
    return true;
}

void PvdCollection::add(double time, const std::filesystem::path& relPath) {
    const auto name = timeName(time, precision_);
    std::erase_if(entries_, [&](const Entry& e) { return timeName(e.time, precision_) == name; });
    const auto position = std::upper_bound(entries_.begin(), entries_.end(), time,
                                           [](double t, const Entry& e) { return t < e.time; });
    entries_.insert(position, Entry{time, std::filesystem::path(relPath.generic_string())});
}

void PvdCollection::removeAfter(double time) {
    const auto name = timeName(time, precision_);
    std::erase_if(entries_, [&](const Entry& e) {
        return e.time > time && timeName(e.time, precision_) != name;
    });
}

void PvdCollection::write() const {
    std::string text =
        fmt::format("<?xml version=\"1.0\"?>\n"
                    "<VTKFile type=\"Collection\" version=\"0.1\" "
                    "byte_order=\"{}\">\n"
                    "  <Collection>\n",
                    std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian");
    for (const auto& e : entries_) {
        // fmt's "{}" is the shortest text that reads back to the same double.
        text += fmt::format("    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n",
                            e.time, escapeXml(e.file.generic_string()));
    }
    text += "  </Collection>\n</VTKFile>\n";

    writeFileAtomically(file_, [&](const std::filesystem::path& tmp) {
        std::ofstream out(tmp, std::ios::binary);
        out << text;
        out.close();
        if (!out) {
            throw Error(fmt::format("write to '{}' failed", tmp.string()));
        }
    });
}

} // namespace mps
