// read_vtu / parse_vtu and last_pvd_snapshot: snapshots written by VtuSnapshot read back bit
// for bit; truncated or corrupted files refused with an InputError naming them.
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "io/particle_snapshot.hpp"
#include "io/pvd_index.hpp"
#include "io/vtu_reader.hpp"
#include "io/vtu_writer.hpp"
#include "io_test_support.hpp"

namespace ecc {
namespace {

using test::bits;

// Five points with awkward doubles, every array type, two polylines (0-1-2 and 4-0); point
// 3 is in no polyline, so it becomes a vertex cell.
struct Sample {
    std::vector<Real> x{0.1, -0.0, 1e-300, 0.3, std::numeric_limits<double>::denorm_min()};
    std::vector<Real> y{1.0 / 3.0, 2.0, -7.25, 0.0, 1e300};
    std::vector<Real> z{0.0, 0.5, std::nextafter(1.0, 2.0), -1.0, 9.0};
    std::vector<Real> pressure{101.5, -3.0, 0.0, 1e-17, 42.0};
    std::vector<std::int32_t> fibre_id{7, 7, 7, -1, 8};
    std::vector<std::uint8_t> type{1, 1, 1, 0, 1};
    std::vector<std::uint32_t> first{0, 1, 2};
    std::vector<std::uint32_t> second{4, 0};

    VtuSnapshot snapshot() const {
        VtuSnapshot s;
        s.set_points(x, y, z);
        s.add_scalar("type", std::span<const std::uint8_t>(type));
        s.add_vector("velocity", z, x, y);
        s.add_scalar("pressure", std::span<const Real>(pressure));
        s.add_scalar("fibre_id", std::span<const std::int32_t>(fibre_id));
        s.add_polyline(first);
        s.add_polyline(second);
        return s;
    }
};

template <class T>
const std::vector<T>& values_of(const VtuContents& vtu, std::string_view name) {
    const VtuPointArray* a = vtu.find(name);
    if (a == nullptr) {
        throw std::out_of_range(std::string(name));
    }
    return std::get<std::vector<T>>(a->values);
}

void expect_same_bits(const std::vector<double>& read, const std::vector<double>& expected) {
    ASSERT_EQ(read.size(), expected.size());
    for (std::size_t i = 0; i < read.size(); ++i) {
        EXPECT_EQ(bits(read[i]), bits(expected[i])) << "value " << i;
    }
}

TEST(VtuReader, ReadsBackWhatVtuSnapshotWroteBitForBit) {
    const Sample s;
    const test::TempDir dir;
    s.snapshot().write(dir / "sample.vtu");
    const VtuContents vtu = read_vtu(dir / "sample.vtu");

    ASSERT_EQ(vtu.point_count(), 5u);
    std::vector<double> xyz;
    std::vector<double> velocity;
    for (std::size_t i = 0; i < 5; ++i) {
        xyz.insert(xyz.end(), {s.x[i], s.y[i], s.z[i]});
        velocity.insert(velocity.end(), {s.z[i], s.x[i], s.y[i]});
    }
    expect_same_bits(vtu.points, xyz);
    ASSERT_EQ(vtu.point_data.size(), 4u);
    EXPECT_EQ(vtu.point_data[0].name, "type"); // in the order written
    EXPECT_EQ(values_of<std::uint8_t>(vtu, "type"), s.type);
    EXPECT_EQ(vtu.find("velocity")->components, 3);
    expect_same_bits(values_of<double>(vtu, "velocity"), velocity);
    expect_same_bits(values_of<double>(vtu, "pressure"), s.pressure);
    EXPECT_EQ(values_of<std::int32_t>(vtu, "fibre_id"), s.fibre_id);
    EXPECT_EQ(vtu.find("no_such_array"), nullptr);
    // The polylines in order, then a vertex for point 3, the one in no polyline.
    EXPECT_EQ(vtu.cells.connectivity, (std::vector<std::int64_t>{0, 1, 2, 4, 0, 3}));
    EXPECT_EQ(vtu.cells.offsets, (std::vector<std::int64_t>{3, 5, 6}));
    EXPECT_EQ(vtu.cells.types,
              (std::vector<std::uint8_t>{vtk_poly_line_cell, vtk_poly_line_cell, vtk_vertex_cell}));
}

TEST(VtuReader, ReadsAParticleSnapshot) {
    Particles particles(2);
    const std::array<Real, 2> mortar_at{0.5, 0.25};
    particles.add(Kind::mortar, mortar_at, 2100.0, 2e-6);
    for (int k = 0; k < 3; ++k) {
        const std::array<Real, 2> at{0.1 * k, 0.2};
        particles.add(Kind::fibre, at, 1500.0, 1e-6, 3);
    }
    particles.links.add(1, 2, 0.1);
    particles.links.add(2, 3, 0.1);
    const test::TempDir dir;
    write_particle_snapshot(dir / "particles.vtu", particles);
    const VtuContents vtu = read_vtu(dir / "particles.vtu");

    EXPECT_EQ(values_of<std::int32_t>(vtu, "fibre_id"), (std::vector<std::int32_t>{-1, 3, 3, 3}));
    EXPECT_EQ(values_of<std::uint8_t>(vtu, "type"), (std::vector<std::uint8_t>{0, 1, 1, 1}));
    EXPECT_EQ(vtu.points[3 * 2], 0.1);
    EXPECT_EQ(vtu.points[3 * 2 + 2], 0.0); // 2D: z = 0
    EXPECT_EQ(vtu.cells.connectivity, (std::vector<std::int64_t>{1, 2, 3, 0}));
}

void expect_refused(std::string_view bytes, std::string_view why) {
    try {
        parse_vtu(bytes, "bad.vtu");
        ADD_FAILURE() << "accepted a file with " << why;
    } catch (const InputError& e) {
        const std::string message = e.what();
        EXPECT_TRUE(message.starts_with("bad.vtu: ")) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
}

TEST(VtuReader, RefusesEveryTruncationOfTheFile) {
    const std::string file = Sample{}.snapshot().to_string();
    const std::size_t complete = file.find("</AppendedData>") + 1;
    for (std::size_t length = 0; length < complete; ++length) {
        expect_refused(std::string_view(file).substr(0, length),
                       "only " + std::to_string(length) + " bytes");
    }
}

// Replaces the first occurrence of `from` (which must be there).
std::string with(std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
}

TEST(VtuReader, RefusesCorruptedFiles) {
    const std::string file = Sample{}.snapshot().to_string();
    expect_refused("", "no content");
    expect_refused("not a vtu file at all", "no XML");
    expect_refused(with(file, "header_type=\"UInt64\"", "header_type=\"UInt32\""),
                   "UInt32 headers");
    expect_refused(with(file, "byte_order=\"LittleEndian\"", "byte_order=\"BigEndian\""),
                   "big endian");
    expect_refused(with(file, "encoding=\"raw\"", "encoding=\"base64\""), "base64");
    expect_refused(with(file, "NumberOfPoints=\"5\"", "NumberOfPoints=\"6\""), "a wrong count");
    expect_refused(with(file, "NumberOfCells=\"3\"", "NumberOfCells=\"x\""), "a bad number");
    expect_refused(with(file, "Name=\"pressure\"", "Name=\"type\""), "a duplicate array");
    expect_refused(with(file, "type=\"Int32\"", "type=\"Float32\""), "an unsupported type");
    expect_refused(with(file, "Name=\"types\"", "Name=\"kinds\""), "no cell types");
    // The first array's UInt64 size header made huge: it runs past the end of the file.
    const std::size_t data = file.find('_', file.find("<AppendedData")) + 1;
    std::string huge = file;
    huge[data + 7] = '\x7f';
    expect_refused(huge, "an array past the end");
    // A connectivity entry naming a point that does not exist.
    const Sample s;
    VtuSnapshot bad;
    bad.set_points(s.x, s.y, s.z);
    bad.add_polyline(s.first);
    std::string wrong_point = bad.to_string();
    const std::size_t connectivity_offset = std::stoul(
        wrong_point.substr(wrong_point.find("offset=\"", wrong_point.find("connectivity")) + 8));
    const std::size_t first_entry =
        wrong_point.find('_', wrong_point.find("<AppendedData")) + 1 + connectivity_offset + 8;
    wrong_point[first_entry] = '\x09';
    expect_refused(wrong_point, "a point out of range");
}

TEST(VtuReader, AMissingFileIsAnInputErrorNamingIt) {
    const test::TempDir dir;
    try {
        read_vtu(dir / "missing.vtu");
        ADD_FAILURE() << "read a missing file";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("missing.vtu"), std::string::npos) << e.what();
    }
}

TEST(PvdSnapshots, TheLastSnapshotIsTheGreatestTimestep) {
    const test::TempDir dir;
    PvdIndex index;
    index.add(0.0, "snapshots/step_000000.vtu");
    index.add(0.5, "snapshots/step_000050.vtu");
    index.add(1.25, "snapshots/step_000125.vtu");
    index.write(dir / "snapshots.pvd");
    EXPECT_EQ(last_pvd_snapshot(dir / "snapshots.pvd"), dir / "snapshots/step_000125.vtu");
}

TEST(PvdSnapshots, AnIndexWithoutSnapshotsOrFileIsRefusedNamingIt) {
    const test::TempDir dir;
    PvdIndex{}.write(dir / "empty.pvd");
    for (const char* name : {"empty.pvd", "missing.pvd"}) {
        try {
            last_pvd_snapshot(dir / name);
            ADD_FAILURE() << name << " accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
        }
    }
}

} // namespace
} // namespace ecc
