// PvdIndex: the .pvd time index.
#include <stdexcept>

#include <gtest/gtest.h>

#include "io/pvd_index.hpp"
#include "io_test_support.hpp"

namespace ecc {
namespace {

TEST(PvdIndex, ListsTheFilesAndTimesInOrder) {
    PvdIndex index;
    index.add(0.0, "snapshots/step_000000.vtu");
    index.add(0.1, "snapshots/step_000100.vtu");
    index.add(2.5e-5, "snapshots/step_000200.vtu");
    EXPECT_EQ(index.size(), 3u);

    const test::TempDir dir;
    index.write(dir / "run.pvd");
    EXPECT_EQ(test::read_text(dir / "run.pvd"),
              "<?xml version=\"1.0\"?>\n"
              "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
              "  <Collection>\n"
              "    <DataSet timestep=\"0\" group=\"\" part=\"0\" "
              "file=\"snapshots/step_000000.vtu\"/>\n"
              "    <DataSet timestep=\"0.1\" group=\"\" part=\"0\" "
              "file=\"snapshots/step_000100.vtu\"/>\n"
              "    <DataSet timestep=\"2.5e-05\" group=\"\" part=\"0\" "
              "file=\"snapshots/step_000200.vtu\"/>\n"
              "  </Collection>\n"
              "</VTKFile>\n");
}

TEST(PvdIndex, RewritingAddsTheNewSnapshot) {
    PvdIndex index;
    const test::TempDir dir;
    index.add(0.0, "a.vtu");
    index.write(dir / "run.pvd");
    index.add(1.0, "b.vtu");
    index.write(dir / "run.pvd");
    const std::string text = test::read_text(dir / "run.pvd");
    EXPECT_NE(text.find("file=\"a.vtu\""), std::string::npos);
    EXPECT_NE(text.find("timestep=\"1\" group=\"\" part=\"0\" file=\"b.vtu\""), std::string::npos);
}

TEST(PvdIndex, RejectsAbsoluteOrEmptyFileNames) {
    PvdIndex index;
    EXPECT_THROW(index.add(0.0, "/tmp/a.vtu"), std::invalid_argument);
    EXPECT_THROW(index.add(0.0, ""), std::invalid_argument);
    EXPECT_THROW(index.add(0.0, "a&b.vtu"), std::invalid_argument);
}

} // namespace
} // namespace ecc
