#include "io/vtu_reader.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "core/error.hpp"

namespace ecc {

static_assert(std::endian::native == std::endian::little,
              "the .vtu reader copies little-endian values as they are in the file");

namespace {

// The message on one printable line, whatever bytes of the file it quotes: control and
// non-ASCII bytes as \xHH, and at most 160 characters.
std::string printable(std::string_view what) {
    std::string out;
    for (const char c : what.substr(0, 160)) {
        const auto byte = static_cast<unsigned char>(c);
        out += byte >= 0x20 && byte < 0x7f ? std::string(1, c) : fmt::format("\\x{:02x}", byte);
    }
    return what.size() > 160 ? out + "..." : out;
}

class Failure {
public:
    explicit Failure(std::string_view source) : source_(source) {}
    [[noreturn]] void operator()(std::string_view what) const {
        throw InputError(fmt::format("{}: {}", source_, printable(what)));
    }

private:
    std::string_view source_;
};

bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

std::string xml_unescaped(std::string_view text) {
    static constexpr std::pair<std::string_view, char> entities[] = {
        {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const auto entity = std::find_if(std::begin(entities), std::end(entities), [&](auto& e) {
            return text.substr(i, e.first.size()) == e.first;
        });
        if (text[i] == '&' && entity != std::end(entities)) {
            out += entity->second;
            i += entity->first.size() - 1;
        } else {
            out += text[i];
        }
    }
    return out;
}

struct Tag {
    std::string name; // "/Name" for a closing tag
    std::map<std::string, std::string, std::less<>> attributes;

    std::optional<std::string_view> attribute(std::string_view key) const {
        const auto it = attributes.find(key);
        if (it == attributes.end()) {
            return std::nullopt;
        }
        return it->second;
    }
};

// The text between '<' and '>' of one element tag: name, then name="value" attributes.
Tag parse_tag(std::string_view text, const Failure& fail) {
    if (!text.empty() && text.back() == '/') {
        text.remove_suffix(1);
    }
    Tag tag;
    std::size_t i = 0;
    while (i < text.size() && !is_space(text[i])) {
        ++i;
    }
    tag.name = std::string(text.substr(0, i));
    while (true) {
        while (i < text.size() && is_space(text[i])) {
            ++i;
        }
        if (i == text.size()) {
            return tag;
        }
        const std::size_t equals = text.find('=', i);
        if (equals == std::string_view::npos || equals + 1 >= text.size() ||
            text[equals + 1] != '"') {
            fail(fmt::format("malformed XML tag <{}>", text));
        }
        const std::size_t close = text.find('"', equals + 2);
        if (close == std::string_view::npos) {
            fail(fmt::format("malformed XML tag <{}>", text));
        }
        tag.attributes[std::string(text.substr(i, equals - i))] =
            xml_unescaped(text.substr(equals + 2, close - equals - 2));
        i = close + 1;
    }
}

template <class T>
T parse_number(std::optional<std::string_view> text, std::string_view what, const Failure& fail) {
    T value{};
    if (!text) {
        fail(fmt::format("missing {}", what));
    }
    const auto [end, error] = std::from_chars(text->data(), text->data() + text->size(), value);
    if (text->empty() || error != std::errc{} || end != text->data() + text->size()) {
        fail(fmt::format("{} '{}' is not a number", what, *text));
    }
    return value;
}

struct ArrayDecl {
    std::string section; // "PointData", "Points" or "Cells"
    std::string name;
    std::string type;
    int components = 1;
    std::uint64_t offset = 0;
};

struct Header {
    std::uint64_t points = 0;
    std::uint64_t cells = 0;
    std::vector<ArrayDecl> arrays;
    std::size_t data_begin = 0; // first byte after the '_' marker
};

void check_root(const Tag& tag, const Failure& fail) {
    if (tag.attribute("type") != "UnstructuredGrid") {
        fail("not a VTKFile of type UnstructuredGrid");
    }
    if (tag.attribute("byte_order") != "LittleEndian" || tag.attribute("header_type") != "UInt64") {
        fail("expected byte_order LittleEndian and header_type UInt64");
    }
}

// Reads the XML tags up to <AppendedData encoding="raw"> and the '_' marker after it.
Header parse_header(std::string_view bytes, const Failure& fail) {
    Header header;
    std::string section;
    int pieces = 0;
    bool root = false;
    std::size_t pos = 0;
    while (true) {
        const std::size_t open = bytes.find('<', pos);
        if (open == std::string_view::npos) {
            fail("no <AppendedData> element (not a snapshot of this engine, or truncated)");
        }
        const std::size_t close = bytes.find('>', open);
        if (close == std::string_view::npos) {
            fail("unterminated XML tag (truncated)");
        }
        pos = close + 1;
        const std::string_view text = bytes.substr(open + 1, close - open - 1);
        if (text.starts_with('?') || text.starts_with('!')) {
            continue;
        }
        const Tag tag = parse_tag(text, fail);
        if (!root) {
            if (tag.name != "VTKFile") {
                fail("the root element is not <VTKFile>");
            }
            check_root(tag, fail);
            root = true;
        } else if (tag.name == "Piece") {
            ++pieces;
            header.points = parse_number<std::uint64_t>(tag.attribute("NumberOfPoints"),
                                                        "NumberOfPoints", fail);
            header.cells =
                parse_number<std::uint64_t>(tag.attribute("NumberOfCells"), "NumberOfCells", fail);
        } else if (tag.name == "PointData" || tag.name == "Points" || tag.name == "Cells") {
            section = tag.name;
        } else if (tag.name == "/PointData" || tag.name == "/Points" || tag.name == "/Cells") {
            section.clear();
        } else if (tag.name == "DataArray") {
            if (section.empty() || tag.attribute("format") != "appended") {
                fail("a DataArray outside PointData, Points and Cells, or not appended");
            }
            header.arrays.push_back(
                {section, std::string(tag.attribute("Name").value_or("")),
                 std::string(tag.attribute("type").value_or("")),
                 parse_number<int>(tag.attribute("NumberOfComponents"), "NumberOfComponents", fail),
                 parse_number<std::uint64_t>(tag.attribute("offset"), "offset", fail)});
        } else if (tag.name == "AppendedData") {
            if (tag.attribute("encoding") != "raw") {
                fail("expected <AppendedData encoding=\"raw\">");
            }
            break;
        }
    }
    if (pieces != 1) {
        fail(fmt::format("expected one Piece, found {}", pieces));
    }
    while (pos < bytes.size() && is_space(bytes[pos])) {
        ++pos;
    }
    if (pos == bytes.size() || bytes[pos] != '_') {
        fail("no '_' marker at the start of the appended data (truncated)");
    }
    header.data_begin = pos + 1;
    return header;
}

std::size_t type_size(std::string_view type) {
    if (type == "Float64" || type == "Int64") {
        return 8;
    }
    if (type == "Int32") {
        return 4;
    }
    if (type == "UInt8") {
        return 1;
    }
    return 0;
}

// The appended block of one array: its UInt64 byte count, then the bytes.
class AppendedBlock {
public:
    AppendedBlock(std::string_view bytes, std::size_t data_begin, const Failure& fail)
        : bytes_(bytes), begin_(data_begin), fail_(fail) {}

    // The byte count in the array's UInt64 header, after checking that the header and the
    // bytes it announces are in the file.
    std::uint64_t byte_count(const ArrayDecl& array) const {
        const std::uint64_t available = bytes_.size() - begin_;
        if (array.offset > available || available - array.offset < sizeof(std::uint64_t)) {
            fail_(fmt::format("array '{}' is truncated", array.name));
        }
        std::uint64_t size = 0;
        std::memcpy(&size, bytes_.data() + begin_ + array.offset, sizeof size);
        if (size > available - array.offset - sizeof size) {
            fail_(fmt::format("array '{}' is truncated", array.name));
        }
        return size;
    }

    template <class T>
    std::vector<T> values(const ArrayDecl& array, std::uint64_t expected_values) {
        if (type_size(array.type) != sizeof(T)) {
            fail_(fmt::format("array '{}' has unexpected type '{}'", array.name, array.type));
        }
        const std::uint64_t size = byte_count(array);
        if (size != expected_values * sizeof(T)) {
            fail_(fmt::format("array '{}' holds {} bytes, expected {} values of {} bytes",
                              array.name, size, expected_values, sizeof(T)));
        }
        const std::size_t first = begin_ + array.offset + sizeof size;
        end_ = std::max<std::size_t>(end_, first + size);
        std::vector<T> out(expected_values);
        if (size > 0) {
            std::memcpy(out.data(), bytes_.data() + first, size);
        }
        return out;
    }

    // An array whose length only its own header gives (the connectivity).
    template <class T>
    std::vector<T> all_values(const ArrayDecl& array) {
        return values<T>(array, byte_count(array) / sizeof(T));
    }

    // The file must go on with </AppendedData> after the last array: else it was cut short.
    void check_complete() const {
        std::size_t pos = end_;
        while (pos < bytes_.size() && is_space(bytes_[pos])) {
            ++pos;
        }
        if (!bytes_.substr(pos).starts_with("</AppendedData>")) {
            fail_("no </AppendedData> after the data (truncated)");
        }
    }

private:
    std::string_view bytes_;
    std::size_t begin_;
    const Failure& fail_;
    std::size_t end_ = 0;
};

const ArrayDecl& the_array(const Header& header, std::string_view section, std::string_view name,
                           const Failure& fail) {
    const ArrayDecl* found = nullptr;
    for (const ArrayDecl& a : header.arrays) {
        if (a.section == section && (name.empty() || a.name == name)) {
            if (found != nullptr) {
                fail(fmt::format("more than one {} array {}", section, name));
            }
            found = &a;
        }
    }
    if (found == nullptr) {
        fail(fmt::format("no {} array {}", section, name));
    }
    return *found;
}

void check_cells(const VtuCells& cells, std::size_t points, const Failure& fail) {
    std::int64_t previous = 0;
    for (const std::int64_t end : cells.offsets) {
        if (end <= previous || end > static_cast<std::int64_t>(cells.connectivity.size())) {
            fail("cell offsets are not increasing within the connectivity");
        }
        previous = end;
    }
    if (previous != static_cast<std::int64_t>(cells.connectivity.size())) {
        fail("the last cell offset is not the connectivity's length");
    }
    for (const std::int64_t i : cells.connectivity) {
        if (i < 0 || i >= static_cast<std::int64_t>(points)) {
            fail(fmt::format("cell connectivity names point {} of {}", i, points));
        }
    }
}

VtuPointArray read_point_array(AppendedBlock& block, const ArrayDecl& array, std::uint64_t points,
                               const Failure& fail) {
    if (array.name.empty() || array.components < 1) {
        fail("a point array without a name or components");
    }
    VtuPointArray out{array.name, array.components, {}};
    const std::uint64_t count = points * static_cast<std::uint64_t>(array.components);
    if (array.type == "Float64") {
        out.values = block.values<double>(array, count);
    } else if (array.type == "Int32") {
        out.values = block.values<std::int32_t>(array, count);
    } else if (array.type == "UInt8") {
        out.values = block.values<std::uint8_t>(array, count);
    } else {
        fail(fmt::format("point array '{}' has unsupported type '{}'", array.name, array.type));
    }
    return out;
}

} // namespace

const VtuPointArray* VtuContents::find(std::string_view name) const {
    const auto it = std::find_if(point_data.begin(), point_data.end(),
                                 [name](const VtuPointArray& a) { return a.name == name; });
    return it == point_data.end() ? nullptr : &*it;
}

VtuContents parse_vtu(std::string_view bytes, std::string_view source) {
    const Failure fail(source);
    const Header header = parse_header(bytes, fail);
    AppendedBlock block(bytes, header.data_begin, fail);
    VtuContents out;
    const ArrayDecl& points = the_array(header, "Points", "", fail);
    if (points.components != 3) {
        fail("points do not have 3 components");
    }
    out.points = block.values<double>(points, 3 * header.points);
    for (const ArrayDecl& a : header.arrays) {
        if (a.section == "PointData") {
            if (out.find(a.name) != nullptr) {
                fail(fmt::format("duplicate point array '{}'", a.name));
            }
            out.point_data.push_back(read_point_array(block, a, header.points, fail));
        }
    }
    out.cells.connectivity =
        block.all_values<std::int64_t>(the_array(header, "Cells", "connectivity", fail));
    out.cells.offsets =
        block.values<std::int64_t>(the_array(header, "Cells", "offsets", fail), header.cells);
    out.cells.types =
        block.values<std::uint8_t>(the_array(header, "Cells", "types", fail), header.cells);
    block.check_complete();
    check_cells(out.cells, out.point_count(), fail);
    return out;
}

VtuContents read_vtu(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        throw InputError(fmt::format("{}: cannot open the snapshot", file.string()));
    }
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return parse_vtu(bytes.str(), file.string());
}

std::filesystem::path last_pvd_snapshot(const std::filesystem::path& pvd_file) {
    const std::string source = pvd_file.string();
    const Failure fail(source);
    std::ifstream in(pvd_file, std::ios::binary);
    if (!in) {
        fail("cannot open the snapshot index");
    }
    std::ostringstream read;
    read << in.rdbuf();
    const std::string text = read.str();
    std::optional<std::pair<double, std::string>> last;
    for (std::size_t pos = text.find("<DataSet"); pos != std::string::npos;
         pos = text.find("<DataSet", pos + 1)) {
        const std::size_t close = text.find('>', pos);
        if (close == std::string::npos) {
            fail("unterminated <DataSet> tag (truncated)");
        }
        const Tag tag = parse_tag(std::string_view(text).substr(pos + 1, close - pos - 1), fail);
        const double time = parse_number<double>(tag.attribute("timestep"), "timestep", fail);
        const std::optional<std::string_view> file = tag.attribute("file");
        if (!file || file->empty()) {
            fail("a <DataSet> without a file");
        }
        if (!last || time >= last->first) {
            last = {time, std::string(*file)};
        }
    }
    if (!last) {
        fail("lists no snapshot");
    }
    return pvd_file.parent_path() / last->second;
}

} // namespace ecc
