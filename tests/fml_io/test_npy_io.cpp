// .npy reading and writing (eikon/fml_io/npy_io.hpp).

#include "eikon/fml_io/npy_io.hpp"

#include "../test_support.hpp"

#include "eikon/error.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>

using namespace eikon;
using Catch::Matchers::Contains;

namespace {

std::filesystem::path scratchDir() { return test::scratchDir("npy-tests"); }

// A .npy written byte by byte, as NumPy does, independent of the code under test.
void writeRawNpy(const std::filesystem::path& path, const std::string& descr, bool fortran,
                 const std::string& shape, const void* data, std::size_t bytes) {
  std::string header = "{'descr': '" + descr + "', 'fortran_order': " + (fortran ? "True" : "False") +
                       ", 'shape': " + shape + ", }";
  while ((10 + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  std::ofstream out(path, std::ios::binary);
  out.write("\x93NUMPY\x01\x00", 8);
  const std::uint16_t len = static_cast<std::uint16_t>(header.size());
  out.put(static_cast<char>(len & 0xff));
  out.put(static_cast<char>(len >> 8));
  out << header;
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
}

}  // namespace

TEST_CASE(".npy files round-trip and float32 or Fortran-order files read as C-order doubles", "[fml_io][npy]") {
  const auto dir = scratchDir();
  const std::vector<double> values{1, 2, 3, 4, 5, 6};
  fml_io::writeNpy((dir / "a.npy").string(), {2, 3}, values.data());
  const auto back = fml_io::readNpy((dir / "a.npy").string());
  CHECK(back.shape == std::vector<std::int64_t>{2, 3});
  CHECK(back.values == values);
  // The bytes NumPy expects: magic, version 1.0, a dict naming float64, C order, the shape.
  std::ifstream raw(dir / "a.npy", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(raw)), std::istreambuf_iterator<char>());
  CHECK(bytes.substr(0, 8) == std::string("\x93NUMPY\x01\x00", 8));
  const std::size_t headerLength = static_cast<unsigned char>(bytes[8]) + 256u * static_cast<unsigned char>(bytes[9]);
  const std::string header = bytes.substr(10, headerLength);
  CHECK_THAT(header, Contains("'descr': '<f8'") && Contains("'fortran_order': False") && Contains("'shape': (2, 3)"));
  CHECK((10 + headerLength) % 16 == 0);
  CHECK(bytes.size() == 10 + headerLength + 6 * sizeof(double));

  const float f32[6] = {1.5f, 2, 3, 4, 5, 6};
  writeRawNpy(dir / "f.npy", "<f4", false, "(3, 2)", f32, sizeof f32);
  const auto f = fml_io::readNpy((dir / "f.npy").string());
  CHECK(f.shape == std::vector<std::int64_t>{3, 2});
  CHECK(f.values[0] == 1.5);
  // Fortran order: memory holds column 0 first; element (0, 1) is memory[2].
  const double fortran[6] = {1, 2, 3, 4, 5, 6};
  writeRawNpy(dir / "fo.npy", "<f8", true, "(2, 3)", fortran, sizeof fortran);
  const auto fo = fml_io::readNpy((dir / "fo.npy").string());
  CHECK(fo.values == std::vector<double>{1, 3, 5, 2, 4, 6});

  const std::int32_t ints[2] = {1, 2};
  writeRawNpy(dir / "i.npy", "<i4", false, "(2,)", ints, sizeof ints);
  CHECK_THROWS_WITH(fml_io::readNpy((dir / "i.npy").string()), Contains("dtype <i4; expected float32 or float64"));
  writeRawNpy(dir / "short.npy", "<f8", false, "(100,)", fortran, sizeof fortran);
  CHECK_THROWS_WITH(fml_io::readNpy((dir / "short.npy").string()), Contains("truncated"));
  std::ofstream(dir / "junk.npy") << "not numpy";
  CHECK_THROWS_AS(fml_io::readNpy((dir / "junk.npy").string()), IoError);
  CHECK_THROWS_WITH(fml_io::readNpy((dir / "missing.npy").string()), Contains("cannot open"));
  CHECK_THROWS_AS(fml_io::writeNpy((dir / "no/such/dir/x.npy").string(), {2, 3}, values.data()), IoError);
  std::filesystem::remove_all(dir);
}

TEST_CASE(".npy headers claiming more than the file holds are rejected before anything is allocated", "[fml_io][npy][errors]") {
  // Inputs found by tests/fuzz/fuzz_npy (xtensor's reader trusted the header).
  const auto dir = scratchDir();
  const double two[2] = {1, 2};
  // Version 2.0 with a 4-byte header length of 829 MB in a 200-byte file: xnpy allocated and copied it.
  {
    std::ofstream out(dir / "long_header.npy", std::ios::binary);
    out.write("\x93NUMPY\x02\x00\x74\x53\x74\x31", 12);
    out << "{'descr': '<f8', 'fortran_order': False, 'shape': (2,), }\n";
    out.write(reinterpret_cast<const char*>(two), sizeof two);
  }
  CHECK_THROWS_WITH(fml_io::readNpy((dir / "long_header.npy").string()),
                    Contains("long_header.npy") && Contains("header claims 829707124 bytes, more than the file holds"));
  // 2^62 x 4 float64 is 2^67 bytes, 0 modulo 2^64: xnpy allocated nothing and then read the shape's worth.
  writeRawNpy(dir / "wrap.npy", "<f8", false, "(4611686018427387904, 4)", two, sizeof two);
  CHECK_THROWS_WITH(fml_io::readNpy((dir / "wrap.npy").string()), Contains("truncated") && Contains("4611686018427387904x4"));
  writeRawNpy(dir / "huge.npy", "<f4", false, "(100000, 100000)", two, sizeof two);
  CHECK_THROWS_WITH(fml_io::readNpy((dir / "huge.npy").string()), Contains("truncated"));
  // A negative extent wrapped to 2^64 - 1.
  writeRawNpy(dir / "negative.npy", "<f8", false, "(-1,)", two, sizeof two);
  CHECK_THROWS_WITH(fml_io::readNpy((dir / "negative.npy").string()), Contains("non-negative integers"));
  // An empty header: xnpy read header.back() of an empty string.
  {
    std::ofstream out(dir / "empty_header.npy", std::ios::binary);
    out.write("\x93NUMPY\x01\x00\x00\x00", 10);
  }
  CHECK_THROWS_AS(fml_io::readNpy((dir / "empty_header.npy").string()), IoError);
  // Still read: keys in any order, version 3.0, a 0-d array, an empty one.
  writeRawNpy(dir / "scalar.npy", "<f8", false, "()", two, sizeof(double));
  CHECK(fml_io::readNpy((dir / "scalar.npy").string()).values == std::vector<double>{1});
  writeRawNpy(dir / "empty.npy", "<f8", false, "(0, 3)", two, 0);
  CHECK(fml_io::readNpy((dir / "empty.npy").string()).shape == std::vector<std::int64_t>{0, 3});
  {
    std::ofstream out(dir / "v3.npy", std::ios::binary);
    const std::string header = "{'shape': (2,), 'fortran_order': False, 'descr': '<f8'}    \n";
    out.write("\x93NUMPY\x03\x00", 8);
    const char len[4] = {static_cast<char>(header.size()), 0, 0, 0};
    out.write(len, 4);
    out << header;
    out.write(reinterpret_cast<const char*>(two), sizeof two);
  }
  CHECK(fml_io::readNpy((dir / "v3.npy").string()).values == std::vector<double>{1, 2});
  // Fortran order in three dimensions: element (i, j, k) is memory[i + 2 j + 6 k].
  std::vector<double> f3(24);
  for (std::size_t k = 0; k < f3.size(); ++k) f3[k] = static_cast<double>(k);
  writeRawNpy(dir / "f3.npy", "<f8", true, "(2, 3, 4)", f3.data(), f3.size() * sizeof(double));
  const auto c3 = fml_io::readNpy((dir / "f3.npy").string());
  CHECK(c3.values[1] == 6);   // (0, 0, 1)
  CHECK(c3.values[4] == 2);   // (0, 1, 0)
  CHECK(c3.values[12] == 1);  // (1, 0, 0)
  CHECK(c3.values[23] == 23);
  std::filesystem::remove_all(dir);
}
