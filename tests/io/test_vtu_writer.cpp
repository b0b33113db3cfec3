// VtuSnapshot, read back by the independent reader tests/io/read_vtu.py.
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "io/vtu_writer.hpp"
#include "io_test_support.hpp"

namespace ecc {
namespace {

using test::bits;
using test::vtu_array;

std::vector<double> doubles(const nlohmann::json& array) {
    return array.at("values").get<std::vector<double>>();
}

std::vector<std::int64_t> integers(const nlohmann::json& array) {
    return array.at("values").get<std::vector<std::int64_t>>();
}

void expect_bit_equal(const std::vector<double>& actual, const std::vector<double>& expected) {
    ASSERT_EQ(actual.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_EQ(bits(actual[i]), bits(expected[i]))
            << "value " << i << ": " << actual[i] << " != " << expected[i];
    }
}

TEST(VtuSnapshot, ThreeDimensionalSnapshotReadsBackBitExact) {
    const std::vector<Real> x{0.1, -1e-300, 5e-324, 1.7976931348623157e308, -0.0};
    const std::vector<Real> y{1.0 / 3.0, 2.0, -3.5, 0.0, 3.141592653589793};
    const std::vector<Real> z{7e-9, -7e-9, 1e300, 0.3, 0.2};
    const std::vector<Real> pressure{101325.0, -0.1, 0.0, 1e-17, 2.5};
    const std::vector<std::int32_t> fibre{-1, 0, std::numeric_limits<std::int32_t>::min(), 1,
                                          std::numeric_limits<std::int32_t>::max()};
    const std::vector<std::uint8_t> type{0, 1, 2, 1, 255};
    const std::vector<std::uint32_t> polyline{3, 1, 4};

    VtuSnapshot snapshot;
    snapshot.set_points(x, y, z);
    snapshot.add_scalar("pressure", std::span<const Real>(pressure));
    snapshot.add_scalar("fibre_id", std::span<const std::int32_t>(fibre));
    snapshot.add_scalar("type", std::span<const std::uint8_t>(type));
    snapshot.add_vector("velocity", z, x, y);
    snapshot.add_polyline(polyline);
    EXPECT_EQ(snapshot.point_count(), 5u);
    EXPECT_EQ(snapshot.cell_count(), 3u); // the polyline, and vertices for points 0 and 2

    const test::TempDir dir;
    snapshot.write(dir / "snapshot.vtu");
    const nlohmann::json vtu = test::read_vtu(dir / "snapshot.vtu");

    EXPECT_EQ(vtu.at("NumberOfPoints"), 5);
    EXPECT_EQ(vtu.at("NumberOfCells"), 3);

    const nlohmann::json& points = vtu_array(vtu, "Points");
    EXPECT_EQ(points.at("section"), "Points");
    EXPECT_EQ(points.at("type"), "Float64");
    EXPECT_EQ(points.at("components"), 3);
    std::vector<double> xyz;
    for (std::size_t i = 0; i < x.size(); ++i) {
        xyz.insert(xyz.end(), {x[i], y[i], z[i]});
    }
    expect_bit_equal(doubles(points), xyz);

    const nlohmann::json& p = vtu_array(vtu, "pressure");
    EXPECT_EQ(p.at("section"), "PointData");
    EXPECT_EQ(p.at("type"), "Float64");
    EXPECT_EQ(p.at("components"), 1);
    expect_bit_equal(doubles(p), pressure);

    const nlohmann::json& f = vtu_array(vtu, "fibre_id");
    EXPECT_EQ(f.at("type"), "Int32");
    EXPECT_EQ(integers(f), std::vector<std::int64_t>(fibre.begin(), fibre.end()));

    const nlohmann::json& t = vtu_array(vtu, "type");
    EXPECT_EQ(t.at("type"), "UInt8");
    EXPECT_EQ(integers(t), (std::vector<std::int64_t>{0, 1, 2, 1, 255}));

    const nlohmann::json& v = vtu_array(vtu, "velocity");
    EXPECT_EQ(v.at("components"), 3);
    std::vector<double> velocity;
    for (std::size_t i = 0; i < x.size(); ++i) {
        velocity.insert(velocity.end(), {z[i], x[i], y[i]});
    }
    expect_bit_equal(doubles(v), velocity);

    EXPECT_EQ(vtu_array(vtu, "connectivity").at("section"), "Cells");
    EXPECT_EQ(integers(vtu_array(vtu, "connectivity")), (std::vector<std::int64_t>{3, 1, 4, 0, 2}));
    EXPECT_EQ(integers(vtu_array(vtu, "offsets")), (std::vector<std::int64_t>{3, 4, 5}));
    EXPECT_EQ(integers(vtu_array(vtu, "types")), (std::vector<std::int64_t>{4, 1, 1}));
}

TEST(VtuSnapshot, TwoDimensionalSnapshotHasZeroZAndVertexCells) {
    const std::vector<Real> x{0.0, 0.001, 0.002};
    const std::vector<Real> y{-0.25, 0.5, 1e-12};
    const std::vector<Real> vx{1.5, -2.5, 0.1};
    const std::vector<Real> vy{0.2, 0.3, -0.7};

    VtuSnapshot snapshot;
    snapshot.set_points(x, y, {});
    snapshot.add_vector("velocity", vx, vy, {});

    const test::TempDir dir;
    snapshot.write(dir / "plane.vtu");
    const nlohmann::json vtu = test::read_vtu(dir / "plane.vtu");

    EXPECT_EQ(vtu.at("NumberOfPoints"), 3);
    EXPECT_EQ(vtu.at("NumberOfCells"), 3);
    expect_bit_equal(doubles(vtu_array(vtu, "Points")),
                     {0.0, -0.25, 0.0, 0.001, 0.5, 0.0, 0.002, 1e-12, 0.0});
    expect_bit_equal(doubles(vtu_array(vtu, "velocity")),
                     {1.5, 0.2, 0.0, -2.5, 0.3, 0.0, 0.1, -0.7, 0.0});
    EXPECT_EQ(integers(vtu_array(vtu, "connectivity")), (std::vector<std::int64_t>{0, 1, 2}));
    EXPECT_EQ(integers(vtu_array(vtu, "offsets")), (std::vector<std::int64_t>{1, 2, 3}));
    EXPECT_EQ(integers(vtu_array(vtu, "types")), (std::vector<std::int64_t>{1, 1, 1}));
}

TEST(VtuSnapshot, TwoDimensionalPolylinesCoverTheirPoints) {
    const std::vector<Real> x{0.0, 1.0, 2.0, 3.0};
    const std::vector<Real> y{0.0, 0.0, 0.0, 0.0};
    const std::vector<std::uint32_t> fibre_a{0, 1};
    const std::vector<std::uint32_t> fibre_b{3, 2};

    VtuSnapshot snapshot;
    snapshot.set_points(x, y, {});
    snapshot.add_polyline(fibre_a);
    snapshot.add_polyline(fibre_b);

    const test::TempDir dir;
    snapshot.write(dir / "fibres.vtu");
    const nlohmann::json vtu = test::read_vtu(dir / "fibres.vtu");

    EXPECT_EQ(vtu.at("NumberOfCells"), 2);
    EXPECT_EQ(integers(vtu_array(vtu, "connectivity")), (std::vector<std::int64_t>{0, 1, 3, 2}));
    EXPECT_EQ(integers(vtu_array(vtu, "offsets")), (std::vector<std::int64_t>{2, 4}));
    EXPECT_EQ(integers(vtu_array(vtu, "types")), (std::vector<std::int64_t>{4, 4}));
}

TEST(VtuSnapshot, EmptySnapshotIsValid) {
    const test::TempDir dir;
    VtuSnapshot().write(dir / "empty.vtu");
    const nlohmann::json vtu = test::read_vtu(dir / "empty.vtu");
    EXPECT_EQ(vtu.at("NumberOfPoints"), 0);
    EXPECT_EQ(vtu.at("NumberOfCells"), 0);
    EXPECT_TRUE(vtu_array(vtu, "Points").at("values").empty());
}

TEST(VtuSnapshot, ArrayNamesAreEscapedInTheXml) {
    const std::vector<Real> x{1.0};
    VtuSnapshot snapshot;
    snapshot.set_points(x, x, x);
    snapshot.add_scalar("a<b & \"c\"", std::span<const Real>(x));
    const test::TempDir dir;
    snapshot.write(dir / "names.vtu");
    EXPECT_NO_THROW(vtu_array(test::read_vtu(dir / "names.vtu"), "a<b & \"c\""));
}

TEST(VtuSnapshot, RejectsInconsistentInput) {
    const std::vector<Real> two{1.0, 2.0};
    const std::vector<Real> three{1.0, 2.0, 3.0};
    const std::vector<std::uint32_t> out_of_range{0, 2};
    const std::vector<std::uint32_t> single{1};

    VtuSnapshot snapshot;
    EXPECT_THROW(snapshot.set_points(two, three, {}), std::invalid_argument);
    EXPECT_THROW(snapshot.set_points(two, two, three), std::invalid_argument);
    snapshot.set_points(two, two, {});
    EXPECT_THROW(snapshot.add_scalar("p", std::span<const Real>(three)), std::invalid_argument);
    EXPECT_THROW(snapshot.add_scalar("", std::span<const Real>(two)), std::invalid_argument);
    EXPECT_THROW(snapshot.add_vector("v", two, three, {}), std::invalid_argument);
    snapshot.add_scalar("p", std::span<const Real>(two));
    EXPECT_THROW(snapshot.add_scalar("p", std::span<const Real>(two)), std::invalid_argument);
    EXPECT_THROW(snapshot.add_polyline(out_of_range), std::invalid_argument);
    EXPECT_THROW(snapshot.add_polyline(single), std::invalid_argument);
    EXPECT_THROW(snapshot.set_points(two, two, {}), std::logic_error);
}

} // namespace
} // namespace ecc
